// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file LightCulling.h
 * \brief Lights that provably add nothing to a block of triangles (no VTK).
 *
 * Both equations of PhongLighting.h skip a light at a point where its attenuation is 0 (a spot
 * cone missed) or N·L ≤ 0 (shade(): `att > 0 && N·L > 0`; shadeVTKLights(): `att·N·L > 0`), and
 * the skip leaves the sums untouched. A light that is skipped at every point of a block can be
 * left out of the block's scene without changing one bit. Per block of 2^Options::BlockShift
 * triangles, a ShadingCone bounds what a fragment can be lit with, and cullLights() proves,
 * with margins well above float rounding, that a light misses:
 * - N·L ≤ 0 everywhere: the shader lights with normalize(A⁻ᵀ·n) and L ∝ A·(L_obj − p) for the
 *   draw's linear map A, and (A⁻ᵀn)·(A·v) = n·v, so the sign is the object-space one: the
 *   normal cone (α) against the cone of directions from the block's sphere to the light (β)
 *   misses when angle(axis, to-light) > 90° + α + β. For back fragments under two-sided
 *   lighting the normal is −n.
 * - a spot cone missing the block's sphere, in the lighting frame (where the cone is round):
 *   angle(spot axis, light → centre) > cone angle + β.
 * Shaped lights (Light::Shape, LightShapes.h: no cone) add nothing where every normal faces away
 * from every emitting point — the test above with the source's reach added to the block's
 * radius in β (its points lie within r, or the farthest corner |u ± v|, of Position; in object
 * space within that times ‖A⁻¹‖) — and a rectangle nothing to a block wholly in its plane or
 * behind it. Their terms are then exactly 0 too (the clipped polygon or cap is empty).
 * Interpolated normals stay in the cone of the vertex normals while it is narrower than 90°
 * (convex combinations); interpolated points stay in the vertices' bounding sphere.
 */
#pragma once

#include "PhongLighting.h"
#include "Rasterizer.h" // for Triangle, Options::BlockShift

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phong
{
namespace raster
{

/// What any fragment of a block can be lit with: points within Radius of Center, shading
/// normals within HalfAngle of Axis (object space, the points' frame).
struct ShadingCone
{
  glm::dvec3 Center{ 0.0 };
  double Radius = 0;
  glm::dvec3 Axis{ 0.0 };
  double HalfAngle = 4; ///< radians; ≥ π/2 (or no axis): the normals are not bounded
};

/// The cone of each block of `triangles`: over the vertices' normals (`vertexNormals`, indexed
/// like `points`), or over one normal per triangle (`triangleNormals`, indexed like
/// `triangles`) when `vertexNormals` is null. Normals need not be unit; zero ones are ignored.
std::vector<ShadingCone> buildShadingCones(const glm::vec3* points, const glm::vec3* vertexNormals,
  const glm::vec3* triangleNormals, const std::vector<Triangle>& triangles);

/// The frame's lights as the shader gets them, and the draw's map to the lighting frame.
struct LightCullingInput
{
  const Light<float>* Lights = nullptr;
  std::size_t NumberOfLights = 0;
  glm::dmat4 ToLighting{ 1.0 }; ///< the points' frame → lighting frame (affine)
  bool TwoSided = true;         ///< back fragments are lit with −n
  double Margin = 1e-3;         ///< radians kept on every test
};

/// Per block b, masks[2b] (front fragments) and masks[2b + 1] (back fragments): bit i set when
/// light i (i < 32) adds nothing to any fragment of the block. Blocks with skip[b] set (skip
/// may be null) get 0. Returns false, masks all 0, when the map is too ill-conditioned for the
/// margins (cond(A) > 100) or there is nothing to cull.
bool cullLights(const std::vector<ShadingCone>& cones, const LightCullingInput& in,
  const std::uint8_t* skip, std::vector<std::uint32_t>& masks);

} // namespace raster
} // namespace phong
