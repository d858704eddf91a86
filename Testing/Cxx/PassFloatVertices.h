// SPDX-License-Identifier: BSD-3-Clause
// The pass's float vertex path replicated for the extreme-case suite (TestExtremePass.cxx):
// points relative to the draw's origin in float, the composed matrix in float, and a bound on
// how far the resulting window positions may be from the exact ones. Header-only, no gtest.
#pragma once

#include "Rasterizer.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace extreme
{
using glm::dvec3;
using glm::dvec4;

inline const double uf = std::numeric_limits<float>::epsilon() / 2;

/// A vertex as the pass computes it, replicated: points relative to the middle of their bounds
/// (vtkPhongMeshCache) rounded to float, the matrix clip ← centred point composed in double and
/// rounded to float (vtkPhongSoftwareRenderer's Transforms), clip = M·p in float as
/// Rendering/Core does it (glm: (m0·x + m1·y) + (m2·z + m3)). Error: a bound on |clip − vp·P|
/// per coordinate. Each term M_ij·p_j carries at most five roundings of u_f (the point, the
/// matrix entry, the product, the two sums; fewer for m3), so the error is within
/// γ_5·Σ_j |M_ij|·|p_j| (p_3 = 1) of the exact M, p; of the rounded ones summed here, γ_7.
struct FloatVertex
{
  dvec4 Clip, Exact, Error;
  double Offset = 0; ///< distance from the draw's origin (the mesh centre)
};

inline std::vector<FloatVertex> FloatVertices(
  const std::vector<dvec3>& points, const dvec3& offset, const glm::dmat4& vp)
{
  dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const dvec3& p : points)
  {
    lo = glm::min(lo, offset + p), hi = glm::max(hi, offset + p);
  }
  const dvec3 centre = (lo + hi) * 0.5;
  glm::dmat4 translation(1.0);
  translation[3] = dvec4(centre, 1.0);
  const glm::mat4 toClip(vp * translation);
  const double gamma = 7 * uf / (1 - 7 * uf);
  std::vector<FloatVertex> out;
  for (const dvec3& p : points)
  {
    const glm::vec3 pf(offset + p - centre);
    FloatVertex v;
    v.Clip = dvec4(toClip * glm::vec4(pf, 1.f));
    v.Exact = vp * dvec4(offset + p, 1.0);
    v.Offset = glm::length(offset + p - centre);
    for (int i = 0; i < 4; ++i)
    {
      v.Error[i] = gamma *
        (std::fabs(toClip[0][i]) * std::fabs(pf.x) + std::fabs(toClip[1][i]) * std::fabs(pf.y) +
          std::fabs(toClip[2][i]) * std::fabs(pf.z) + std::fabs(toClip[3][i]));
    }
    out.push_back(v);
  }
  return out;
}

/// Window position (px) of a clip-space point in front of the eye.
inline glm::dvec2 Window(const dvec4& c, int w, int h)
{
  return { (c.x / c.w * 0.5 + 0.5) * w, (c.y / c.w * 0.5 + 0.5) * h };
}

/// Whether the rasteriser draws the vertex as it is (in front of the near plane, inside the
/// guard band: Rendering/Core's vertexFlags()), not through the clipper.
inline bool Unclipped(const dvec4& c, int w, int h)
{
  const double gx = 1 + 2.0 * phong::raster::Rasterizer::GuardBandPixels / w,
               gy = 1 + 2.0 * phong::raster::Rasterizer::GuardBandPixels / h;
  return c.w > 0 && c.z >= -c.w && std::fabs(c.x) <= gx * c.w && std::fabs(c.y) <= gy * c.w;
}

/// Bound (px) on the window position of a vertex with clip error e: over the box x ± e.x,
/// w ± e.w, x/w stays within (e.x·w + |x|·e.w) / (w·(w − e.w)) of x/w, and is unbounded once
/// w − e.w ≤ 0 (the vertex may be behind the eye); plus the float projection's own roundings
/// (1/w, the product, +½, ·W: 4 u_f of the window coordinate) and 1/512 px of snapping.
inline double WindowBound(const dvec4& c, const dvec4& e, int w, int h)
{
  if (!(c.w - e.w > 0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double dx = (e.x * c.w + std::fabs(c.x) * e.w) / (c.w * (c.w - e.w)) * 0.5 * w,
               dy = (e.y * c.w + std::fabs(c.y) * e.w) / (c.w * (c.w - e.w)) * 0.5 * h;
  const glm::dvec2 p = Window(c, w, h);
  return std::hypot(
    dx + 4 * uf * std::fabs(p.x) + 1.0 / 512, dy + 4 * uf * std::fabs(p.y) + 1.0 / 512);
}

/// The triangles of the pass's float vertices in window space (double from then on), when every
/// vertex is drawn unclipped.
struct FloatTriangle
{
  glm::dvec2 S[3];
  double Z[3], Area;
  glm::dvec2 Lo, Hi;
};

} // namespace extreme
