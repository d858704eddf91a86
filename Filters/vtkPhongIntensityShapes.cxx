// SPDX-License-Identifier: BSD-3-Clause
// vtkPhongIntensityKernel's shaped lights (spheres, rectangles): the exact shape or its point
// approximation per element, decided by the bound (LightShapeBound.h). In a file of its own so
// that the point-only loop (vtkPhongIntensityKernel.cxx) is compiled, and inlined, as before.
#include "vtkPhongIntensityKernel.h"

#include "LightShapeBound.h"
#include "LightShapes.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

namespace
{
using Vec3 = phong::Vec3<double>;

inline Vec3 Load(const double* a, vtkIdType i)
{
  return { a[3 * i], a[3 * i + 1], a[3 * i + 2] };
}

inline double MaxOf(const Vec3& a)
{
  return std::max(a.x, std::max(a.y, a.z));
}
}

Vec3 vtkPhongShadingSetup::Facing(const Vec3& p, const Vec3& n) const
{
  if (this->VTKCompatible)
  {
    const Vec3 toEye =
      this->ParallelProjection ? this->Scene.Eye.Direction : this->Scene.Eye.Position - p;
    if (glm::dot(n, toEye) < 0.0)
    {
      return -n; // gl_FrontFacing == false
    }
  }
  return n;
}

Vec3 vtkPhongShadingSetup::EvaluateWithShapes(
  const Vec3& p, Vec3 n, ShapeTally& tally, const char* region) const
{
  if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0)
  {
    return this->Ambient;
  }
  n = this->Facing(p, n);
  return phong::evaluate(this->VTKCompatible, this->Material, this->Scene, p, n) +
    this->Shapes(p, n, tally, region);
}

// The block's bounding sphere and the cone of its (facing) normals, then the bound over both.
void vtkPhongShadingSetup::RegionTakesPointPath(
  const double* P, const double* N, vtkIdType b, vtkIdType e, char* region) const
{
  Vec3 lo = Load(P, b), hi = lo, sum(0);
  for (vtkIdType i = b; i < e; ++i)
  {
    const Vec3 p = Load(P, i);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
    sum += this->Facing(p, Load(N, i)); // (zero normals add nothing)
  }
  const Vec3 axis = phong::safeNormalize(sum);
  double cosine = 1.0;
  for (vtkIdType i = b; i < e; ++i)
  {
    const Vec3 n = Load(N, i);
    if (n != Vec3(0))
    {
      cosine = std::min(cosine, glm::dot(axis, this->Facing(Load(P, i), n)));
    }
  }
  const bool cone = axis != Vec3(0);
  const double halfAngle = cone ? std::acos(std::max(-1.0, cosine)) * (1 + 1e-12) + 1e-12 : 0.0;
  const phong::SpecularModel model =
    this->VTKCompatible ? phong::SpecularModel::Phong : this->Scene.Model;
  const bool specular = this->Material.Specular != 0.0;
  for (std::size_t k = 0; k < this->ShapedLights.size(); ++k)
  {
    region[k] = this->LightShapeTolerance > 0.0 &&
      this->TakesPointPath(this->ShapedLights[k], 0.5 * (lo + hi), 0.5 * glm::length(hi - lo),
        cone ? &axis : nullptr, halfAngle, model, specular);
  }
}

// The point approximation where the bound of |shape − point| at this element (its normal, every
// view vector) keeps every channel within the tolerance.
bool vtkPhongShadingSetup::TakesPointPath(const phong::Light<double>& light, const Vec3& p,
  double reach, const Vec3* n, double halfAngle, phong::SpecularModel model, bool specular) const
{
  const double kdCd = this->Material.Diffuse * MaxOf(this->Material.DiffuseColor);
  const double ksCs =
    specular ? this->Material.Specular * MaxOf(this->Material.SpecularColor) : 0.0;
  const phong::ShapePointBound<double> b = phong::shapePointBoundCone(light.Shape, light.Position,
    p, reach, n, halfAngle, model, this->Material.SpecularPower, specular);
  // (A zero coefficient takes no part: 0 · an infinite bound is no error, not NaN.)
  const double error =
    (kdCd > 0.0 ? kdCd * b.Diffuse : 0.0) + (ksCs > 0.0 ? ksCs * b.Specular : 0.0);
  return MaxOf(light.Color) * error <= this->LightShapeTolerance;
}

Vec3 vtkPhongShadingSetup::Shapes(
  const Vec3& p, const Vec3& n, ShapeTally& tally, const char* region) const
{
  // VTK's shader: Phong's lobe against the per-point eye vector, whatever the model.
  const phong::SpecularModel model =
    this->VTKCompatible ? phong::SpecularModel::Phong : this->Scene.Model;
  const Vec3 v = this->VTKCompatible ? phong::safeNormalize(this->Scene.Eye.Position - p)
                                     : phong::viewVector(this->Scene.Eye, p);
  const bool specular = this->Material.Specular != 0.0;
  // The bound holds for Blinn's lobe on the normal's side of the view only (N·V ≥ 0).
  const bool mayApproximate = this->LightShapeTolerance > 0.0 &&
    !(specular && model == phong::SpecularModel::BlinnPhong && glm::dot(n, v) < 0.0);
  const double shininess = this->Material.SpecularPower;
  Vec3 diffuse(0), spec(0);
  for (std::size_t k = 0; k < this->ShapedLights.size(); ++k)
  {
    const phong::Light<double>& light = this->ShapedLights[k];
    phong::ShapeStatus status;
    if (mayApproximate &&
      ((region && region[k]) || this->TakesPointPath(light, p, 0.0, &n, 0.0, model, specular)))
    {
      const phong::ShapeFactors<double> f =
        phong::shapePointFactors(light.Shape, light.Position, p, n, v, model, shininess, specular);
      status = f.Status;
      diffuse += f.Diffuse * light.Color;
      spec += f.Specular * light.Color;
      ++tally.PointPath;
    }
    else
    {
      const phong::ShapeTerms<double> t =
        phong::shapeTerms(light, light.Shape, p, n, v, model, shininess, this->ShapeOptions);
      status = t.Status;
      diffuse += t.Diffuse;
      spec += t.Specular;
      ++tally.Exact;
    }
    tally.Failed += status != phong::ShapeStatus::Ok;
  }
  return this->Material.Diffuse * this->Material.DiffuseColor * diffuse +
    this->Material.Specular * this->Material.SpecularColor * spec;
}

// Elements [b, e) with shaped lights: smaller grains (an exact shape costs up to a quadrature),
// each cut in blocks of 64 for the regional bound, the tallies summed per grain.
void vtkPhongIntensityKernel::ShapedSlice(
  const vtkPhongShadingSetup& local, vtkIdType b, vtkIdType e)
{
  constexpr vtkIdType Block = 64;
  this->Evaluations += (e - b) * vtkIdType(local.ShapedLights.size());
  std::atomic<vtkIdType> point(0), exact(0), failed(0);
  tbb::parallel_for(tbb::blocked_range<vtkIdType>(b, e, Block),
    [&](const tbb::blocked_range<vtkIdType>& r)
    {
      vtkPhongShadingSetup::ShapeTally tally;
      std::vector<char> region(local.ShapedLights.size());
      for (vtkIdType block = r.begin(); block < r.end(); block += Block)
      {
        const vtkIdType end = std::min(block + Block, r.end());
        local.RegionTakesPointPath(this->P, this->N, block, end, region.data());
        for (vtkIdType i = block; i < end; ++i)
        {
          this->Write(this->First + i,
            local.EvaluateWithShapes(Load(this->P, i), Load(this->N, i), tally, region.data()));
        }
      }
      point += tally.PointPath;
      exact += tally.Exact;
      failed += tally.Failed;
    });
  this->PointPathEvaluations += point;
  this->ExactShapeEvaluations += exact;
  this->FailedShapeEvaluations += failed;
}
