// SPDX-License-Identifier: BSD-3-Clause
#include "BenchAdaptiveScenes.h"

#include "ReportScene.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>

namespace benchadaptive
{
namespace
{

void AddActor(vtkRenderer* renderer, vtkPolyData* pd, const phong::report::MaterialSpec& m)
{
  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetInterpolationToPhong();
  p->SetAmbient(m.Ambient);
  p->SetDiffuse(m.Diffuse);
  p->SetSpecular(m.Specular);
  p->SetSpecularPower(m.SpecularPower);
  renderer->AddActor(actor);
}

/// The report's lights and camera on `renderer`, its material on `pd`.
void UnderReportLights(vtkRenderer* renderer, vtkPolyData* pd)
{
  const phong::report::ReportScene scene;
  AddActor(renderer, pd, scene.Material());
  for (const auto& light : scene.Lights())
  {
    renderer->AddLight(light);
  }
  scene.SetupCamera(renderer->GetActiveCamera());
}

struct Ball
{
  double Center[3];
  double Radius;
  int Theta, Phi;
};

// Not the report's sphere (unit, 2s × s) nor its torus: three sizes, three coarse levels.
const Ball CoarseBalls[] = {
  { { -0.9, 0.2, 0.0 }, 1.0, 32, 16 },
  { { 1.05, -0.35, -0.25 }, 0.65, 24, 12 },
  { { 0.3, -1.0, 0.75 }, 0.4, 40, 20 },
};

/// The two lights of the coarse scene: a warm directional key from the upper left and a cool
/// positional fill (a point light) from the right, both scene lights.
void AddCoarseLights(vtkRenderer* renderer)
{
  vtkNew<vtkLight> key, fill;
  key->SetLightTypeToSceneLight();
  key->SetPosition(-3, -4, 5);
  key->SetFocalPoint(0, 0, 0);
  key->SetDiffuseColor(1.0, 0.95, 0.88);
  key->SetIntensity(0.9);
  fill->SetLightTypeToSceneLight();
  fill->PositionalOn();
  fill->SetConeAngle(90); // a point light, not a spot
  fill->SetPosition(4.5, -3, 0.5);
  fill->SetFocalPoint(0, 0, 0);
  fill->SetDiffuseColor(0.75, 0.8, 1.0);
  fill->SetIntensity(0.5);
  fill->SetAttenuationValues(1.0, 0.05, 0.02);
  renderer->AddLight(key);
  renderer->AddLight(fill);
}

/// The camera on the balls' bounding sphere, in a 30° view from the front and above.
void FrameCoarseBalls(vtkCamera* camera)
{
  double center[3] = { 0, 0, 0 };
  for (const Ball& b : CoarseBalls)
  {
    for (int k = 0; k < 3; ++k)
    {
      center[k] += b.Center[k] / 3.0;
    }
  }
  double radius = 0;
  for (const Ball& b : CoarseBalls)
  {
    radius =
      std::max(radius, std::sqrt(vtkMath::Distance2BetweenPoints(center, b.Center)) + b.Radius);
  }
  const double distance = 1.05 * radius / std::sin(vtkMath::RadiansFromDegrees(15.0));
  double dir[3] = { 0.25, -0.9, 0.4 };
  vtkMath::Normalize(dir);
  camera->SetFocalPoint(center);
  camera->SetPosition(
    center[0] + distance * dir[0], center[1] + distance * dir[1], center[2] + distance * dir[2]);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(distance - 1.5 * radius, distance + 1.5 * radius);
}

} // namespace

BenchScene MakeReportScene(int segments)
{
  BenchScene s;
  s.What = BenchScene::REPORT;
  s.Segments = segments;
  s.Name = "report scene, " + std::to_string(segments) + " seg";
  s.Renderer = vtkSmartPointer<vtkRenderer>::New();
  const phong::report::ReportScene scene;
  UnderReportLights(s.Renderer, scene.Tessellate(segments));
  return s;
}

BenchScene MakeMillionTriangleSphere()
{
  BenchScene s;
  s.What = BenchScene::SPHERE;
  s.Name = "sphere, 1M triangles";
  s.Renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkNew<vtkSphereSource> sphere; // 1000 × 500: 998,000 triangles
  sphere->SetThetaResolution(1000);
  sphere->SetPhiResolution(501);
  sphere->SetCenter(0, 0, 0);
  sphere->SetRadius(1.6);
  sphere->Update();
  UnderReportLights(s.Renderer, sphere->GetOutput());
  return s;
}

BenchScene MakeCoarseScene()
{
  BenchScene s;
  s.What = BenchScene::COARSE;
  s.Name = "coarse spheres";
  s.Renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkNew<vtkAppendPolyData> all;
  for (const Ball& b : CoarseBalls)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(b.Center[0], b.Center[1], b.Center[2]);
    sphere->SetRadius(b.Radius);
    sphere->SetThetaResolution(b.Theta);
    sphere->SetPhiResolution(b.Phi);
    all->AddInputConnection(sphere->GetOutputPort());
  }
  all->Update();
  phong::report::MaterialSpec m;
  m.Ambient = 0.1;
  m.Diffuse = 0.7;
  m.Specular = 0.4;
  m.SpecularPower = 24;
  AddActor(s.Renderer, all->GetOutput(), m);
  AddCoarseLights(s.Renderer);
  FrameCoarseBalls(s.Renderer->GetActiveCamera());
  return s;
}

} // namespace benchadaptive
