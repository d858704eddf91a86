// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongLightShape.h"

#include "LightShapes.h"

#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationIntegerKey.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPhongLightShape);
vtkInformationKeyMacro(vtkPhongLightShape, SHAPE, Integer);
vtkInformationKeyMacro(vtkPhongLightShape, RADIUS, Double);
vtkInformationKeyRestrictedMacro(vtkPhongLightShape, AXES, DoubleVector, 6);

namespace
{
// A light made by vtkLight::New() has its vtkInformation; one given SetInformation(nullptr)
// gets a new one, so that a shape can always be stored.
vtkInformation* Info(vtkLight* light)
{
  if (!light->GetInformation())
  {
    vtkNew<vtkInformation> info;
    light->SetInformation(info);
  }
  return light->GetInformation();
}
}

void vtkPhongLightShape::SetSphere(vtkLight* light, double radius)
{
  SetRadius(light, radius);
  SetKind(light, SPHERE);
}

void vtkPhongLightShape::SetRectangle(vtkLight* light, const double u[3], const double v[3])
{
  SetAxes(light, u, v);
  SetKind(light, RECTANGLE);
}

void vtkPhongLightShape::SetPoint(vtkLight* light)
{
  if (!light || !light->GetInformation())
  {
    return;
  }
  vtkInformation* info = light->GetInformation();
  if (info->Has(SHAPE()) || info->Has(RADIUS()) || info->Has(AXES()))
  {
    info->Remove(SHAPE());
    info->Remove(RADIUS());
    info->Remove(AXES());
    light->Modified();
  }
}

void vtkPhongLightShape::SetKind(vtkLight* light, int shape)
{
  if (!light)
  {
    return;
  }
  if (shape != SPHERE && shape != RECTANGLE)
  {
    vtkInformation* info = light->GetInformation();
    if (info && info->Has(SHAPE()))
    {
      info->Remove(SHAPE());
      light->Modified();
    }
    return;
  }
  vtkInformation* info = Info(light);
  if (!info->Has(SHAPE()) || info->Get(SHAPE()) != shape)
  {
    info->Set(SHAPE(), shape);
    light->Modified();
  }
}

void vtkPhongLightShape::SetRadius(vtkLight* light, double radius)
{
  if (!light)
  {
    return;
  }
  vtkInformation* info = Info(light);
  // (NaN compares unequal to itself: it is stored, and Check() reports it.)
  if (!info->Has(RADIUS()) || !(info->Get(RADIUS()) == radius))
  {
    info->Set(RADIUS(), radius);
    light->Modified();
  }
}

void vtkPhongLightShape::SetAxes(vtkLight* light, const double u[3], const double v[3])
{
  if (!light)
  {
    return;
  }
  vtkInformation* info = Info(light);
  const double axes[6] = { u[0], u[1], u[2], v[0], v[1], v[2] };
  if (info->Has(AXES()) && std::equal(axes, axes + 6, info->Get(AXES())))
  {
    return;
  }
  info->Set(AXES(), axes, 6);
  light->Modified();
}

void vtkPhongLightShape::SetShape(vtkLight* light, int shape, double radius, const double axes[6])
{
  if (shape == SPHERE)
  {
    SetSphere(light, radius);
  }
  else if (shape == RECTANGLE)
  {
    SetRectangle(light, axes, axes + 3);
  }
  else
  {
    SetPoint(light);
  }
}

int vtkPhongLightShape::GetShape(vtkLight* light)
{
  vtkInformation* info = light ? light->GetInformation() : nullptr;
  if (!info || !info->Has(SHAPE()))
  {
    return POINT;
  }
  const int shape = info->Get(SHAPE());
  return shape == SPHERE || shape == RECTANGLE ? shape : POINT;
}

double vtkPhongLightShape::GetRadius(vtkLight* light)
{
  if (GetShape(light) != SPHERE)
  {
    return 0.0;
  }
  vtkInformation* info = light->GetInformation();
  return info->Has(RADIUS()) ? info->Get(RADIUS()) : DefaultRadius;
}

void vtkPhongLightShape::GetAxes(vtkLight* light, double u[3], double v[3])
{
  const double defaults[6] = { 0.5, 0, 0, 0, 0.5, 0 };
  const double* axes = defaults;
  if (GetShape(light) == RECTANGLE && light->GetInformation()->Has(AXES()))
  {
    axes = light->GetInformation()->Get(AXES());
  }
  for (int k = 0; k < 3; ++k)
  {
    u[k] = axes[k];
    v[k] = axes[3 + k];
  }
}

const char* vtkPhongLightShape::GetShapeName(int shape)
{
  return shape == SPHERE ? "sphere" : (shape == RECTANGLE ? "rectangle" : "point");
}

std::string vtkPhongLightShape::Check(vtkLight* light)
{
  const int shape = GetShape(light);
  if (shape == POINT)
  {
    return std::string();
  }
  if (!light->GetPositional())
  {
    return std::string("a ") + GetShapeName(shape) +
      " light must be positional (SetPositional(true)): a directional light has no place for it";
  }
  phong::LightShape<double> s;
  s.Kind = static_cast<phong::LightShapeKind>(shape);
  s.Radius = GetRadius(light);
  double u[3], v[3];
  GetAxes(light, u, v);
  s.AxisU = { u[0], u[1], u[2] };
  s.AxisV = { v[0], v[1], v[2] };
  switch (phong::checkShape(s))
  {
    case phong::ShapeStatus::Ok:
      return std::string();
    case phong::ShapeStatus::NotFinite:
      return std::string("the ") + GetShapeName(shape) + " light's " +
        (shape == SPHERE ? "radius" : "axes") + " must be finite";
    default:
      return shape == SPHERE ? "the sphere light's radius must be > 0"
                             : "the rectangle light's axes u and v must be non-zero and not "
                               "parallel (u x v = 0 leaves no area)";
  }
}

void vtkPhongLightShape::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Shapes: POINT (0), SPHERE (1), RECTANGLE (2), kept in a vtkLight's information\n";
}
