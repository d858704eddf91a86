// SPDX-License-Identifier: BSD-3-Clause
#include "ReportScene.h"

#include "ReportAreaScene.h"

#include "vtkPhongScene.h"

#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace phong
{
namespace report
{
namespace
{
// The placement, written once: the tessellation and the exact surfaces both read it.
constexpr double SphereCenter[3] = { -1.3, 0, 0 };
constexpr double SphereRadius = 1.0;
constexpr double TorusRing = 0.8, TorusTube = 0.35, TorusTilt = 60.0;
constexpr double TorusCenter[3] = { 1.3, 0, 0 };
}

vtkSmartPointer<vtkPolyData> TessellateTorus(double R, double r, int nu, int nv)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  const double twoPi = 2.0 * vtkMath::Pi();
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = twoPi * i / nu, v = twoPi * j / nv;
      const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
      points->InsertNextPoint((R + r * cv) * cu, (R + r * cv) * su, r * sv);
      normals->InsertNextTuple3(cv * cu, cv * su, sv);
    }
  }
  vtkNew<vtkCellArray> tris;
  auto id = [&](int i, int j) { return static_cast<vtkIdType>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const vtkIdType a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
      tris->InsertNextCell(3, t0);
      tris->InsertNextCell(3, t1);
    }
  }
  vtkNew<vtkPolyData> torus;
  torus->SetPoints(points);
  torus->SetPolys(tris);
  torus->GetPointData()->SetNormals(normals);
  return torus;
}

ReportScene::ReportScene(SceneKind kind)
  : Which(kind)
{
  truth::Sphere sphere;
  sphere.Center = glm::dvec3(SphereCenter[0], SphereCenter[1], SphereCenter[2]);
  sphere.Radius = SphereRadius;
  this->Surfaces.Spheres.push_back(sphere);
  truth::Torus torus;
  torus.R = TorusRing;
  torus.r = TorusTube;
  // vtkTransform (pre-multiply): translate, then rotate about x: p_world = T · Rx · p.
  torus.ToWorld = glm::rotate(
    glm::translate(glm::dmat4(1.0), glm::dvec3(TorusCenter[0], TorusCenter[1], TorusCenter[2])),
    glm::radians(TorusTilt), glm::dvec3(1, 0, 0));
  this->Surfaces.Tori.push_back(torus);
  // Bounding sphere about the origin: the sphere reaches 2.3, the torus 1.3 + 0.8 + 0.35.
  this->Radius = TorusCenter[0] + TorusRing + TorusTube;

  vtkNew<vtkLight> key, fill;
  key->SetLightTypeToSceneLight();
  key->SetPosition(-2, -3, 4);
  key->SetFocalPoint(0, 0, 0);
  key->SetDiffuseColor(1.0, 0.92, 0.8);
  key->SetIntensity(0.9);
  fill->SetLightTypeToSceneLight();
  fill->PositionalOn();
  fill->SetConeAngle(90); // a point light, not a spot
  fill->SetPosition(3, -2, 1);
  fill->SetFocalPoint(0, 0, 0);
  fill->SetDiffuseColor(0.6, 0.7, 1.0);
  fill->SetIntensity(0.7);
  fill->SetAttenuationValues(1.0, 0.1, 0.05);
  this->LightList = { vtkSmartPointer<vtkLight>(key), vtkSmartPointer<vtkLight>(fill) };
  if (kind == SceneKind::Area)
  {
    this->LightList = { MakeAreaLight() };
    this->PointLightList = { MakeAreaPointLight() };
  }
}

vtkSmartPointer<vtkPolyData> ReportScene::Tessellate(int segments) const
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(SphereCenter[0], SphereCenter[1], SphereCenter[2]);
  sphere->SetRadius(SphereRadius);
  sphere->SetThetaResolution(2 * segments);
  sphere->SetPhiResolution(segments);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkTransform> place;
  place->Translate(TorusCenter[0], TorusCenter[1], TorusCenter[2]);
  place->RotateX(TorusTilt);
  vtkNew<vtkTransformPolyDataFilter> torus;
  torus->SetTransform(place);
  torus->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  torus->SetInputData(TessellateTorus(TorusRing, TorusTube, 2 * segments, segments));
  vtkNew<vtkAppendPolyData> both;
  both->AddInputConnection(sphere->GetOutputPort());
  both->AddInputConnection(torus->GetOutputPort());
  both->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  both->Update();
  vtkSmartPointer<vtkPolyData> out = both->GetOutput();
  return out;
}

void ReportScene::SetupCamera(vtkCamera* camera) const
{
  // The bounding sphere in a 30° view, from the front and slightly above.
  const double distance = 1.05 * this->Radius / std::sin(vtkMath::RadiansFromDegrees(15.0));
  const double dir[3] = { 0, -2 / std::sqrt(5.0), 1 / std::sqrt(5.0) };
  camera->SetFocalPoint(this->Center);
  camera->SetPosition(this->Center[0] + distance * dir[0], this->Center[1] + distance * dir[1],
    this->Center[2] + distance * dir[2]);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(0.5 * distance - this->Radius, distance + 2 * this->Radius);
}

void ReportScene::FrameBounds(const double b[6])
{
  double diagonal2 = 0;
  for (int i = 0; i < 3; ++i)
  {
    this->Center[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
    diagonal2 += (b[2 * i + 1] - b[2 * i]) * (b[2 * i + 1] - b[2 * i]);
  }
  this->Radius = std::max(0.5 * std::sqrt(diagonal2), 1e-30);
  this->Surfaces = truth::AnalyticScene();
}

phong::Material<double> ReportScene::EquationMaterial() const
{
  const MaterialSpec spec = this->Material();
  phong::Material<double> m;
  m.Ambient = spec.Ambient;
  m.Diffuse = spec.Diffuse;
  m.Specular = spec.Specular;
  m.SpecularPower = spec.SpecularPower;
  return m;
}

phong::Scene<double> ReportScene::EquationScene(
  vtkCamera* camera, std::vector<phong::Light<double>>& storage, bool point) const
{
  storage.clear();
  for (const auto& light : this->Lights(point))
  {
    storage.push_back(vtkPhongScene::ConvertLight(light, camera));
  }
  phong::Scene<double> s;
  s.Lights = storage.data();
  s.NumberOfLights = storage.size();
  s.Eye = vtkPhongScene::ConvertCamera(camera, true);
  s.AmbientLight = phong::Vec3<double>(1.0); // vtkRenderer's default ambient, the pass's Ia
  return s;
}

truth::RectangleLight ReportScene::AreaLight(vtkCamera* camera) const
{
  truth::RectangleLight out;
  if (this->Which != SceneKind::Area)
  {
    return out;
  }
  const phong::Light<double> light = vtkPhongScene::ConvertLight(this->LightList[0], camera);
  out.Position = light.Position;
  out.U = light.Shape.AxisU;
  out.V = light.Shape.AxisV;
  out.Color = light.Color;
  return out;
}

truth::Camera ReportScene::TruthCamera(vtkCamera* camera, int width, int height) const
{
  truth::Camera c;
  const double* p = camera->GetPosition();
  const double* f = camera->GetFocalPoint();
  const double* u = camera->GetViewUp();
  c.Position = glm::dvec3(p[0], p[1], p[2]);
  c.FocalPoint = glm::dvec3(f[0], f[1], f[2]);
  c.ViewUp = glm::dvec3(u[0], u[1], u[2]);
  c.ViewAngle = camera->GetViewAngle();
  c.Parallel = camera->GetParallelProjection() != 0;
  c.ParallelScale = camera->GetParallelScale();
  c.Width = width;
  c.Height = height;
  return c;
}

std::string ReportScene::Describe() const
{
  const MaterialSpec m = this->Material();
  std::ostringstream os;
  os << "a unit sphere at (" << SphereCenter[0] << ", 0, 0) and a torus (ring " << TorusRing
     << ", tube " << TorusTube << ") at (" << TorusCenter[0] << ", 0, 0) tilted " << TorusTilt
     << "° about x; ";
  if (this->Which == SceneKind::Area)
  {
    os << DescribeAreaLight();
  }
  else
  {
    os << "a directional key light from (-2, -3, 4), colour (1, 0.92, 0.8) × 0.9, and a "
          "positional fill light at (3, -2, 1), colour (0.6, 0.7, 1) × 0.7, attenuation 1/(1 + "
          "0.1·d + 0.05·d²)";
  }
  os << "; material ka " << m.Ambient << ", kd " << m.Diffuse << ", ks " << m.Specular << ", n "
     << m.SpecularPower << ", white; local viewer";
  return os.str();
}

} // namespace report
} // namespace phong
