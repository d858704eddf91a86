// SPDX-License-Identifier: BSD-3-Clause
// Shades a sphere with vtkPhongIntensityFilter (Gouraud, one scene light), checks the colour of
// its pole against the equation from PhongShading::Core, and renders the sphere with
// vtkSoftwarePhongPass offscreen, printing the image as text. Exit code 1 if the pole's colour
// differs or nothing was drawn.
#include "PhongLighting.h"
#include "vtkPhongIntensityFilter.h"
#include "vtkSoftwarePhongPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <cstdlib>
#include <iostream>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(1, 1, 2); // directional, from (1,1,2) towards the origin
  light->SetFocalPoint(0, 0, 0);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 2.2);

  vtkNew<vtkPhongIntensityFilter> shade;
  shade->SetInputConnection(sphere->GetOutputPort());
  shade->SetShadingModeToGouraud();
  shade->SetAmbient(0.1);
  shade->SetDiffuse(0.7);
  shade->SetSpecular(0.2);
  shade->SetSpecularPower(32);
  shade->AddLight(light);
  shade->SetCamera(camera);
  shade->Update();
  vtkDataArray* color = shade->GetOutput()->GetPointData()->GetArray("PhongColor");
  if (!color)
  {
    std::cerr << "shade_sphere: no PhongColor\n";
    return 1;
  }
  std::cout << "PhongColor on " << color->GetNumberOfTuples() << " points, red "
            << color->GetRange(0)[0] << ".." << color->GetRange(0)[1] << "\n";

  // The same equation from PhongShading::Core at the pole (0,0,0.5), whose vertex normal is +z.
  phong::Material<double> m;
  m.Ambient = 0.1;
  m.Diffuse = 0.7;
  m.Specular = 0.2;
  m.SpecularPower = 32;
  phong::Light<double> l; // white, directional
  l.Direction = -glm::normalize(phong::Vec3<double>(1, 1, 2));
  phong::Scene<double> s;
  s.Lights = &l;
  s.NumberOfLights = 1;
  s.Eye.Position = { 0, 0, 2.2 };
  const phong::Vec3<double> I = phong::shade(m, s, { 0, 0, 0.5 }, { 0, 0, 1 });
  const int expected = phong::toByte(I.x);
  const vtkIdType pole = shade->GetOutput()->FindPoint(0, 0, 0.5);
  const int got = static_cast<int>(color->GetComponent(pole, 0));
  std::cout << "pole: the filter's PhongColor " << got << ", PhongShading::Core " << expected
            << " (I = " << I.x << ")\n";
  if (std::abs(got - expected) > 1)
  {
    return 1;
  }

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.1); // the same material and light as the filter's
  actor->GetProperty()->SetDiffuse(0.7);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetSpecularPower(32);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AutomaticLightCreationOff();
  renderer->AddLight(light);
  renderer->SetActiveCamera(camera);
  vtkNew<vtkSoftwarePhongPass> pass;
  pass->SetShadingOverride(2); // per-pixel Phong
  renderer->SetPass(pass);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(64, 32);
  window->AddRenderer(renderer);
  window->Render();

  vtkImageData* hdr = pass->GetHDRImage();
  int dims[3];
  hdr->GetDimensions(dims);
  vtkDataArray* rgb = hdr->GetPointData()->GetScalars();
  int covered = 0;
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    covered += rgb->GetComponent(i, 1) > 0;
  }
  const char* ramp = " .:-=+*#%@"; // green channel, two image rows per text line, top first
  for (int y = dims[1] - 1; y >= 0; y -= 2)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const double v = rgb->GetComponent(y * dims[0] + x, 1);
      std::cout << ramp[v <= 0 ? 0 : 1 + static_cast<int>(8.999 * (v < 1 ? v : 1))];
    }
    std::cout << "\n";
  }
  std::cout << "software pass: " << pass->GetLastNumberOfTriangles() << " triangles, " << dims[0]
            << "x" << dims[1] << " image, " << covered << " pixels covered\n";
  return covered > 0 ? 0 : 1;
}
