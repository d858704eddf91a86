// SPDX-License-Identifier: BSD-3-Clause
#include "BackFaceCones.h"

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{
namespace raster
{

std::vector<NormalCone> buildNormalCones(
  const glm::vec3* points, const std::vector<Triangle>& triangles)
{
  constexpr std::size_t block = std::size_t(1) << Options::BlockShift;
  std::vector<NormalCone> cones((triangles.size() + block - 1) / block);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cones.size(), 64),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t b = r.begin(); b != r.end(); ++b)
      {
        const std::size_t begin = b * block, end = std::min(triangles.size(), begin + block);
        auto corner = [&](std::size_t t, int k)
        { return glm::dvec3(points[triangles[t].Index[k]]); };
        auto unitNormal = [&](std::size_t t) { // geometric, from the winding; zero when degenerate
          const glm::dvec3 n = glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));
          const double length = glm::length(n);
          return length > 0 ? n / length : glm::dvec3(0.0);
        };
        glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max()),
          sum(0.0);
        for (std::size_t t = begin; t < end; ++t)
        {
          for (int k = 0; k < 3; ++k)
          {
            lo = glm::min(lo, corner(t, k));
            hi = glm::max(hi, corner(t, k));
          }
          sum += unitNormal(t);
        }
        NormalCone& cone = cones[b];
        cone.Center = 0.5 * (lo + hi);
        for (std::size_t t = begin; t < end; ++t)
        {
          for (int k = 0; k < 3; ++k)
          {
            cone.Radius = std::max(cone.Radius, glm::length(corner(t, k) - cone.Center));
          }
        }
        const double length = glm::length(sum);
        if (!(length > 0) || !std::isfinite(length))
        {
          continue; // no direction (or NaN points): never skipped
        }
        cone.Axis = sum / length;
        cone.CosAlpha = 1;
        for (std::size_t t = begin; t < end; ++t)
        {
          const glm::dvec3 n = unitNormal(t);
          if (n != glm::dvec3(0.0)) // degenerate triangles cover nothing anyway
          {
            cone.CosAlpha = std::min(cone.CosAlpha, glm::dot(cone.Axis, n));
          }
        }
        cone.SinAlpha = std::sqrt(std::max(0.0, 1 - cone.CosAlpha * cone.CosAlpha));
      }
    });
  return cones;
}

void markBackFacingBlocks(const std::vector<NormalCone>& cones, bool parallel,
  const glm::dvec3& eye, std::vector<std::uint8_t>& skip, double margin)
{
  skip.resize(cones.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cones.size(), 1024),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t b = r.begin(); b != r.end(); ++b)
      {
        const NormalCone& cone = cones[b];
        // A triangle faces away when its normal n and any ray eye → p have n·(p − eye) > 0. The
        // rays to the sphere fill a cone of half-angle β around d = centre − eye; all normals
        // are within α of the axis: all face away if angle(axis, d) < 90° − (α + β).
        double cosBeta = 1, sinBeta = 0, cosAxis = 0;
        if (parallel)
        {
          cosAxis = glm::dot(cone.Axis, eye);
        }
        else
        {
          const glm::dvec3 d = cone.Center - eye;
          const double distance = glm::length(d);
          if (!(distance > cone.Radius))
          {
            skip[b] = 0; // the eye is inside the block's sphere
            continue;
          }
          sinBeta = cone.Radius / distance;
          cosBeta = std::sqrt(1 - sinBeta * sinBeta);
          cosAxis = glm::dot(cone.Axis, d) / distance;
        }
        const double cosSum = cone.CosAlpha * cosBeta - cone.SinAlpha * sinBeta; // cos(α + β)
        const double sinSum = cone.SinAlpha * cosBeta + cone.CosAlpha * sinBeta; // sin(α + β)
        skip[b] = cone.CosAlpha > 0 && cosSum > 0 && cosAxis > sinSum + margin;
      }
    });
}

} // namespace raster
} // namespace phong
