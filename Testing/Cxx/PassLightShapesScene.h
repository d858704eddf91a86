// SPDX-License-Identifier: BSD-3-Clause
// TestPassLightShapes' scenes and measurements: a plane (or any mesh) under a shaped light,
// drawn by vtkPhongSoftwareRenderer (no window), the point the pass shades at a pixel centre by
// the rasteriser's own conventions, and the long-double reference colour there
// (LightShapesReference.h, LightShapesReferenceSphere.h: independent of LightShapes.h).
#ifndef PassLightShapesScene_h
#define PassLightShapesScene_h

#include "LightShapes.h"
#include "LightShapesReferenceSphere.h"
#include "PassTestUtil.h" // W, H
#include "vtkPhongLightShape.h"
#include "vtkPhongSoftwareRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
using glm::dvec3;
using Renderer = vtkPhongSoftwareRenderer;

/// The plane z = 0 over [−1, 1]², `res` quads a side, triangulated (normals +z).
vtkSmartPointer<vtkPolyData> Plane(int res)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1, -1, 0);
  plane->SetPoint1(1, -1, 0);
  plane->SetPoint2(-1, 1, 0);
  plane->SetResolution(res, res);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

/// The material of every test: no ambient, so the image is the shaped light's terms alone.
void SetMaterial(vtkProperty* p, double shininess)
{
  p->SetInterpolationToPhong();
  p->SetAmbient(0);
  p->SetDiffuse(0.7);
  p->SetDiffuseColor(0.9, 0.8, 0.7);
  p->SetSpecular(0.4);
  p->SetSpecularColor(1, 1, 1);
  p->SetSpecularPower(shininess);
}

const double kIp[3] = { 1.2, 1.08, 0.96 }; // colour (1, 0.9, 0.8) × intensity 1.2
const dvec3 kRectU(0.25, 0.05, 0), kRectV(0.03, -0.15, 0.02); // emits down: u × v · z < 0

vtkNew<vtkLight> MakeLight(const dvec3& position, int shape, double radius = 0.15)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetPosition(position.x, position.y, position.z);
  light->SetFocalPoint(position.x, position.y, position.z - 1);
  light->SetColor(1, 0.9, 0.8);
  light->SetIntensity(1.2);
  light->SetConeAngle(180);
  if (shape == vtkPhongLightShape::SPHERE)
  {
    vtkPhongLightShape::SetSphere(light, radius);
  }
  else if (shape == vtkPhongLightShape::RECTANGLE)
  {
    const double u[3] = { kRectU.x, kRectU.y, kRectU.z }, v[3] = { kRectV.x, kRectV.y, kRectV.z };
    vtkPhongLightShape::SetRectangle(light, u, v);
  }
  return light;
}

/// A renderer (no window: vtkPhongSoftwareRenderer draws into its own framebuffer) with one
/// actor of `mesh` and the given lights, seen from `eye`.
vtkNew<vtkRenderer> Scene(vtkPolyData* mesh, double shininess, const std::vector<vtkLight*>& lights,
  const dvec3& eye = dvec3(0.4, -2.2, 2.0))
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  SetMaterial(actor->GetProperty(), shininess);
  renderer->AddActor(actor);
  for (vtkLight* l : lights)
  {
    renderer->AddLight(l);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(eye.x, eye.y, eye.z);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
  return renderer;
}

/// The point the pass shades at the centre of pixel (i, j) (bottom row first) of `mesh` (a mesh
/// of triangles), by the rasteriser's conventions: the vertices projected by the composite
/// projection in float as the pass composes it, snapped to 1/256 pixel (Rasterizer::SubPixelBits)
/// as Projection.cxx snaps them, the pixel centre's barycentrics in the snapped triangle, made
/// perspective-correct with 1/w; of the triangles holding it, the nearest. (The true ray through
/// the centre differs by the snap, up to 1/512 pixel: 2e-4 of the light's terms where they are
/// steep; the projection in double, by a unit of the snap at some vertices: 1e-4.) False when no
/// triangle holds the centre.
struct Sample
{
  dvec3 Point;
  vtkIdType Ids[3];
  double Weights[3]; ///< of the triangle's vertices (perspective-correct)
};
bool PassPoint(vtkRenderer* renderer, vtkPolyData* mesh, int i, int j, Sample& sample)
{
  // The pass's map: the composite projection with the mesh's bounds centre folded in (double),
  // rounded to float, applied to the float points relative to that centre (vtkPhongMeshCache).
  vtkMatrix4x4* m = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    double(W) / double(H), -1, 1);
  double b[6];
  mesh->GetBounds(b);
  const dvec3 middle = dvec3(b[0] + b[1], b[2] + b[3], b[4] + b[5]) * 0.5;
  glm::dmat4 mvp(1.0), shift(1.0);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      mvp[c][r] = m->GetElement(r, c);
    }
  }
  shift[3] = glm::dvec4(middle, 1.0);
  const glm::mat4 toClip(mvp * shift);
  const dvec3 centre((i + 0.5) * 256.0, (j + 0.5) * 256.0, 0);
  bool found = false;
  double nearest = 0;
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(t, n, ids);
    dvec3 world[3], screen[3];
    double invW[3];
    for (int k = 0; k < 3; ++k)
    {
      double x[3];
      mesh->GetPoint(ids[k], x);
      world[k] = dvec3(x[0], x[1], x[2]);
      const glm::vec4 c = toClip * glm::vec4(glm::vec3(world[k] - middle), 1.f);
      const float iw = 1.0f / c.w; // Projection.cxx's projectVertex(), in float
      auto snap = [](float f)
      { return double(static_cast<std::int32_t>(f + std::copysign(0.5f, f))); };
      screen[k] = dvec3(snap((c.x * iw * 0.5f + 0.5f) * float(W) * 256.f),
        snap((c.y * iw * 0.5f + 0.5f) * float(H) * 256.f), 0);
      invW[k] = iw;
    }
    auto edge = [](const dvec3& a, const dvec3& b, const dvec3& p)
    { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
    const double area = edge(screen[0], screen[1], screen[2]);
    const double l[3] = { edge(screen[1], screen[2], centre) / area,
      edge(screen[2], screen[0], centre) / area, edge(screen[0], screen[1], centre) / area };
    if (std::min({ l[0], l[1], l[2] }) < 0)
    {
      continue;
    }
    const double w[3] = { l[0] * invW[0], l[1] * invW[1], l[2] * invW[2] };
    const double sum = w[0] + w[1] + w[2];
    const double depth = 1 / sum; // (the interpolated w: the nearest triangle is seen)
    if (found && !(depth < nearest))
    {
      continue;
    }
    found = true;
    nearest = depth;
    sample.Point = (w[0] * world[0] + w[1] * world[1] + w[2] * world[2]) / sum;
    for (int k = 0; k < 3; ++k)
    {
      sample.Ids[k] = ids[k];
      sample.Weights[k] = w[k] / sum;
    }
  }
  return found;
}

/// A light as the reference sees it.
struct RefLight
{
  int Shape = vtkPhongLightShape::RECTANGLE;
  dvec3 Position{ 0.0 }, U = kRectU, V = kRectV;
  double Radius = 0.15;
  double Ip[3] = { kIp[0], kIp[1], kIp[2] };
};

/// The reference colour at p with unit normal n under `lights` (SetMaterial()'s material, no
/// ambient): Σ Ip·(kd·Cd·D + ks·Cs·S) with the long-double factors.
std::array<double, 3> ReferenceColour(const std::vector<RefLight>& lights, const dvec3& p,
  const dvec3& n, const dvec3& eye, double shininess)
{
  using ref::V3;
  const V3 nn(n), v = glm::normalize(V3(eye) - V3(p));
  const ref::Integrand gd = ref::integrand(ref::Integrand::Diffuse, nn, v, shininess);
  const ref::Integrand gs = ref::integrand(ref::Integrand::Phong, nn, v, shininess);
  const double cd[3] = { 0.9, 0.8, 0.7 };
  std::array<double, 3> rgb{ 0, 0, 0 };
  for (const RefLight& l : lights)
  {
    const V3 c = V3(l.Position) - V3(p);
    const bool sphere = l.Shape == vtkPhongLightShape::SPHERE;
    const ref::LD d =
      sphere ? ref::sphere(c, l.Radius, gd) : ref::rectangle(c, V3(l.U), V3(l.V), gd);
    const ref::LD s =
      sphere ? ref::sphere(c, l.Radius, gs) : ref::rectangle(c, V3(l.U), V3(l.V), gs);
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] += double(l.Ip[k] * (0.7 * cd[k] * d + 0.4 * s));
    }
  }
  return rgb;
}

/// The same for one light of MakeLight()'s on the plane (normal +z).
std::array<double, 3> Reference(int shape, const dvec3& light, const dvec3& p, const dvec3& eye,
  double shininess, double radius = 0.15)
{
  RefLight l;
  l.Shape = shape;
  l.Position = light;
  l.Radius = radius;
  return ReferenceColour({ l }, p, dvec3(0, 0, 1), eye, shininess);
}

/// shapeFactors in float at p: what a float evaluation would give (for the choice of double).
std::array<double, 3> FloatCore(int shape, const dvec3& light, const dvec3& p, const dvec3& eye,
  double shininess, double radius = 0.15)
{
  phong::LightShape<float> s;
  s.Kind = static_cast<phong::LightShapeKind>(shape);
  s.Radius = float(radius);
  s.AxisU = glm::vec3(kRectU);
  s.AxisV = glm::vec3(kRectV);
  const glm::vec3 pe(p - eye), n(0, 0, 1), v = glm::normalize(-pe);
  const phong::ShapeFactors<float> f = phong::shapeFactors(
    s, glm::vec3(light - eye), pe, n, v, phong::SpecularModel::Phong, float(shininess));
  const double cd[3] = { 0.9, 0.8, 0.7 };
  return { kIp[0] * (0.7 * cd[0] * f.Diffuse + 0.4 * f.Specular),
    kIp[1] * (0.7 * cd[1] * f.Diffuse + 0.4 * f.Specular),
    kIp[2] * (0.7 * cd[2] * f.Diffuse + 0.4 * f.Specular) };
}

double RelativeError(const float* pass, const std::array<double, 3>& reference)
{
  double e = 0;
  for (int k = 0; k < 3; ++k)
  {
    e = std::max(e, std::abs(double(pass[k]) - reference[k]) / std::abs(reference[k]));
  }
  return e;
}

/// The largest |a − b| over the pixels both images cover, per channel.
double MaxDifference(const Renderer& a, const std::vector<float>& b)
{
  const std::vector<float>& c = a.GetFramebuffer().Color;
  double e = 0;
  for (std::size_t k = 0; k < c.size(); ++k)
  {
    e = std::max(e, std::abs(double(c[k]) - double(b[k])));
  }
  return e;
}

bool AnyNaN(const std::vector<float>& v)
{
  return std::any_of(v.begin(), v.end(), [](float x) { return std::isnan(x); });
}

} // namespace

#endif
