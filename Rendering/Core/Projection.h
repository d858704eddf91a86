// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file Projection.h
 * \brief The rasteriser's vertex projection: clip space → window coordinates snapped to 8
 *        sub-pixel bits, and frustum flags (no VTK).
 *
 * projectRange() does four vertices at a time with SSE2 where the compiler targets it, and is
 * bit-identical to projectVertex() / vertexFlags() applied one at a time (the reference, also
 * used for the tail and for vertices made by clipping): the same IEEE operations in the same
 * order, lane by lane, including glm's pairing in mat4 · vec4, (m0·x + m1·y) + (m2·z + m3).
 */
#pragma once

#include "Rasterizer.h"

namespace phong
{
namespace raster
{
namespace detail
{
/// What projection needs of the framebuffer: its size and the guard band's clip-space extent.
struct Viewport
{
  float W = 0, H = 0;   ///< pixels
  float GX = 1, GY = 1; ///< |x| ≤ GX·w and |y| ≤ GY·w lie within the guard band
  Viewport(int width, int height)
    : W(static_cast<float>(width))
    , H(static_cast<float>(height))
    , GX(1.0f + 2.0f * Rasterizer::GuardBandPixels / static_cast<float>(width))
    , GY(1.0f + 2.0f * Rasterizer::GuardBandPixels / static_cast<float>(height))
  {
  }
};

/// Window coordinates of a clip-space vertex: NDC, viewport, snap (round half away from
/// zero). Behind the eye (w ≤ 0, or NaN): all zero, as only the clipper's vertices are drawn.
Rasterizer::Screen projectVertex(const glm::vec4& c, const Viewport& vp);

/// The frustum planes c is outside (bits 0-5) and NeedsClip (behind the near plane, outside
/// the guard band, w not finite, or not a number).
std::uint8_t vertexFlags(const glm::vec4& c, const Viewport& vp);

/// Vertices [begin, end) into out[] and flags[] (indexed like the vertices); returns the OR of
/// their flags. AVX2 eight at a time where the processor has it (Rasterizer::UsesAVX2()),
/// then SSE2 four at a time, the rest by projectVertex() / vertexFlags(): the same bits.
std::uint8_t projectRange(const Vertices& v, std::size_t begin, std::size_t end, const Viewport& vp,
  Rasterizer::Screen* out, std::uint8_t* flags);

/// The same, one vertex at a time: the reference projectRange() must match bit for bit.
std::uint8_t projectRangeScalar(const Vertices& v, std::size_t begin, std::size_t end,
  const Viewport& vp, Rasterizer::Screen* out, std::uint8_t* flags);
} // namespace detail
} // namespace raster
} // namespace phong
