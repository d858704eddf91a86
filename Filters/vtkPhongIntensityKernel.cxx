// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongIntensityKernel.h"

#include "vtkPhongFaceSet.h"

#include "vtkAlgorithm.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace
{
using Vec3 = phong::Vec3<double>;

inline Vec3 Load(const double* a, vtkIdType i)
{
  return { a[3 * i], a[3 * i + 1], a[3 * i + 2] };
}
}

// (Facing() written out: this is the point-only scenes' loop, kept as it was before shapes.)
Vec3 vtkPhongShadingSetup::Evaluate(const Vec3& p, Vec3 n) const
{
  if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0)
  {
    return this->Ambient;
  }
  if (this->VTKCompatible)
  {
    const Vec3 toEye =
      this->ParallelProjection ? this->Scene.Eye.Direction : this->Scene.Eye.Position - p;
    if (glm::dot(n, toEye) < 0.0)
    {
      n = -n; // gl_FrontFacing == false
    }
  }
  return phong::evaluate(this->VTKCompatible, this->Material, this->Scene, p, n);
}

void vtkPhongIntensityKernel::Write(vtkIdType t, const Vec3& v) const
{
  for (int c = 0; c < 3; ++c)
  {
    this->I[3 * t + c] = v[c];
    this->C[3 * t + c] = phong::toByte(v[c]);
  }
}

void vtkPhongIntensityKernel::Slice(vtkIdType b, vtkIdType e)
{
  vtkPhongShadingSetup local = *this->Setup;
  if (this->CullSlices && e > b && vtkPhongLightSelection::HasSpot(local.Lights))
  {
    double bounds[6];
    vtkPhongLightSelection::ComputeBounds(this->P, b, e, bounds);
    local.Lights = vtkPhongLightSelection::Reaching(this->Setup->Lights, bounds);
    this->CulledInSlices += (e - b) * vtkIdType(this->Setup->Lights.size() - local.Lights.size());
  }
  local.Scene.Lights = local.Lights.data();
  local.Scene.NumberOfLights = local.Lights.size();
  this->Evaluations += (e - b) * vtkIdType(local.Lights.size());
  this->DirectionalEvaluations += (e - b) *
    std::count_if(local.Lights.begin(), local.Lights.end(),
      [](const phong::Light<double>& l) { return !l.Positional; });
  if (local.Lights.empty() && local.ShapedLights.empty())
  {
    this->Fill(this->First + b, this->First + e); // ambient + 0: the same bits, P and N unread
    return;
  }
  if (!local.ShapedLights.empty())
  {
    this->ShapedSlice(local, b, e);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<vtkIdType>(b, e, 1024),
    [&](const tbb::blocked_range<vtkIdType>& r)
    {
      for (vtkIdType i = r.begin(); i != r.end(); ++i)
      {
        this->Write(this->First + i, local.Evaluate(Load(this->P, i), Load(this->N, i)));
      }
    });
}

void vtkPhongIntensityKernel::Fill(vtkIdType b, vtkIdType e) const
{
  const Vec3 a = this->Setup->Ambient;
  const unsigned char bytes[3] = { phong::toByte(a.x), phong::toByte(a.y), phong::toByte(a.z) };
  tbb::parallel_for(tbb::blocked_range<vtkIdType>(b, e, 4096),
    [&](const tbb::blocked_range<vtkIdType>& r)
    {
      for (vtkIdType t = r.begin(); t != r.end(); ++t)
      {
        for (int c = 0; c < 3; ++c)
        {
          this->I[3 * t + c] = a[c];
          this->C[3 * t + c] = bytes[c];
        }
      }
    });
}

bool vtkPhongIntensityKernel::Run(vtkAlgorithm* self)
{
  this->Evaluations = this->DirectionalEvaluations = this->CulledInSlices = 0;
  this->PointPathEvaluations = this->ExactShapeEvaluations = this->FailedShapeEvaluations = 0;
  this->Fill(0, this->First);
  const vtkIdType n = this->Count, slices = n > 100000 ? 10 : 1;
  for (vtkIdType s = 0; s < slices; ++s)
  {
    if (vtkPhongFaceSet::CheckAbort(self))
    {
      return false;
    }
    this->Slice(n * s / slices, n * (s + 1) / slices);
    self->UpdateProgress(0.7 + 0.3 * double(s + 1) / double(slices));
  }
  return true;
}

vtkIdType vtkPhongIntensityKernel::CountNonFinite() const
{
  const vtkIdType values = 3 * (this->First + this->Count);
  if (this->Evaluations == 0)
  {
    const Vec3& a = this->Setup->Ambient;
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z) ? 0 : values;
  }
  return std::count_if(this->I, this->I + values, [](double v) { return !std::isfinite(v); });
}
