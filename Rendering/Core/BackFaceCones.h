// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file BackFaceCones.h
 * \brief Blocks of consecutive triangles that face away from the eye as a whole (no VTK).
 *
 * The cluster cone culling of meshoptimizer and mesh shaders: for each block of
 * 2^Options::BlockShift consecutive triangles, a bounding sphere and a cone holding all their
 * geometric normals. When every normal of the cone points away from every point of the sphere
 * as seen from the eye, every triangle of the block is back-facing, and a draw that culls back
 * faces can skip the block without reading it (Options::SkipBlocks). Built once per mesh; one
 * test per block per frame.
 */
#pragma once

#include "Rasterizer.h" // for Triangle, Options::BlockShift

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phong
{
namespace raster
{

struct NormalCone
{
  glm::dvec3 Center{ 0.0 };
  double Radius = 0;
  glm::dvec3 Axis{ 0.0 };
  double CosAlpha = -1, SinAlpha = 0; ///< the cone's half-angle; CosAlpha ≤ 0: never skipped
};

/// The cone of each block of `triangles` over `points` (object space).
std::vector<NormalCone> buildNormalCones(
  const glm::vec3* points, const std::vector<Triangle>& triangles);

/// skip[b] = 1 for the blocks whose triangles all face away from the eye, else 0. Perspective:
/// `eye` is the eye position; parallel: the direction of projection (eye towards the scene),
/// both in the points' frame. `margin` (in cosine) keeps blocks close to the silhouette.
void markBackFacingBlocks(const std::vector<NormalCone>& cones, bool parallel,
  const glm::dvec3& eye, std::vector<std::uint8_t>& skip, double margin = 1e-3);

} // namespace raster
} // namespace phong
