// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongLightingParameters.h"

#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkPhongLightShape.h"

vtkLightCollection* vtkPhongLightingParameters::Lights(vtkSmartPointer<vtkLightCollection>& lights)
{
  if (!lights)
  {
    lights = vtkSmartPointer<vtkLightCollection>::New();
  }
  return lights;
}

void vtkPhongLightingParameters::Print(std::ostream& os, vtkIndent indent,
  const double coefficients[4], const double* const colors[4], int specularModel,
  bool vtkCompatible, vtkLightCollection* lights)
{
  static const char* const coefficientNames[4] = { "Ambient", "Diffuse", "Specular",
    "SpecularPower" };
  static const char* const colorNames[4] = { "AmbientColor", "DiffuseColor", "SpecularColor",
    "AmbientLightColor" };
  for (int k = 0; k < 4; ++k)
  {
    os << indent << coefficientNames[k] << ": " << coefficients[k] << "\n";
  }
  for (int k = 0; k < 4; ++k)
  {
    const double* c = colors[k];
    os << indent << colorNames[k] << ": (" << c[0] << ", " << c[1] << ", " << c[2] << ")\n";
  }
  os << indent << "SpecularModel: " << (specularModel == 0 ? "Phong" : "BlinnPhong") << "\n";
  os << indent << "VTKCompatible: " << (vtkCompatible ? "On" : "Off") << "\n";
  os << indent << "Lights: " << lights->GetNumberOfItems() << "\n";
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  int index = 0;
  while (vtkLight* light = lights->GetNextLight(it))
  {
    const int shape = vtkPhongLightShape::GetShape(light);
    if (shape == vtkPhongLightShape::SPHERE)
    {
      os << indent << "Light " << index << ": sphere, radius "
         << vtkPhongLightShape::GetRadius(light) << "\n";
    }
    else if (shape == vtkPhongLightShape::RECTANGLE)
    {
      double u[3], v[3];
      vtkPhongLightShape::GetAxes(light, u, v);
      os << indent << "Light " << index << ": rectangle, half-edges (" << u[0] << ", " << u[1]
         << ", " << u[2] << ") and (" << v[0] << ", " << v[1] << ", " << v[2] << ")\n";
    }
    ++index;
  }
}
