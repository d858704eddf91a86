// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file SetupLanes.h
 * \brief Triangle set-up four at a time (SSE2), for triangles smaller than QuadExtent: facing,
 *        screen pixel box, one-tile and QuadBit — the values the scalar set-up computes.
 *        Internal to the rasteriser (no VTK).
 *
 * Below QuadExtent every vertex difference is below 2^11, so twice the area is an integer
 * below 2^23 and exact in float; its sign (the facing) is then the 64-bit edge function's.
 * Lanes of larger triangles are reported as not Small and left to the scalar set-up.
 */
#pragma once

#include "Coverage.h"

#ifdef PHONG_RASTER_SSE2_COVERAGE
namespace phong
{
namespace raster
{
namespace detail
{
/// Four (SSE2) or eight (AVX2, SetupLanesAVX2.h) triangles' set-up, lane k for triangle
/// first + k.
struct TriangleLanes
{
  alignas(32) std::int32_t X0[8], Y0[8], X1[8], Y1[8]; ///< pixel boxes, clamped to the screen
  int Small = 0;   ///< bit k: lane k was set up here (else the scalar set-up must do it)
  int Drawn = 0;   ///< bit k: non-zero area, not culled, a pixel centre in its box
  int Back = 0;    ///< bit k: clockwise on screen
  int OneTile = 0; ///< bit k: its box lies in one tile
  int Quad = 0;    ///< bit k: Rasterizer::QuadBit
  alignas(32) std::uint32_t Ref[8]; ///< first + k with BackBit and QuadBit as set up
  alignas(32) std::int32_t Tile[8]; ///< index of the tile of a OneTile lane
};

/// Sets up the draw triangles first … first + 3, vertices v[k][0..2], on a width × height
/// screen of tilesX tiles a row.
inline void setupLanes(const Rasterizer::Screen* const v[4][3], std::uint32_t first, int width,
  int height, int tilesX, bool cullBackFaces, bool cullFrontFaces, TriangleLanes& out)
{
  auto bits = [](__m128i mask) { return _mm_movemask_ps(_mm_castsi128_ps(mask)); };
  __m128i x[3], y[3];
  for (int j = 0; j < 3; ++j)
  {
    x[j] = _mm_setr_epi32(v[0][j]->X, v[1][j]->X, v[2][j]->X, v[3][j]->X);
    y[j] = _mm_setr_epi32(v[0][j]->Y, v[1][j]->Y, v[2][j]->Y, v[3][j]->Y);
  }
  const BoxLanes box = pixelBoxLanes(x, y, 0, 0, width - 1, height - 1); // clamped to the screen
  const __m128i x0 = box.X0, y0 = box.Y0, x1 = box.X1, y1 = box.Y1;
  const __m128i extent = _mm_set1_epi32(QuadExtent);
  const __m128i small =
    _mm_and_si128(_mm_cmplt_epi32(box.ExtentX, extent), _mm_cmplt_epi32(box.ExtentY, extent));

  // edge(a, b, d): (bx − ax)(dy − ay) − (by − ay)(dx − ax), exact in float for small lanes.
  auto diff = [](__m128i p, __m128i q) { return _mm_cvtepi32_ps(_mm_sub_epi32(p, q)); };
  const __m128 area = _mm_sub_ps(
    _mm_mul_ps(diff(x[1], x[0]), diff(y[2], y[0])), _mm_mul_ps(diff(y[1], y[0]), diff(x[2], x[0])));
  const __m128i zeroArea = _mm_castps_si128(_mm_cmpeq_ps(area, _mm_setzero_ps()));
  const __m128i back = _mm_castps_si128(_mm_cmplt_ps(area, _mm_setzero_ps()));

  const __m128i empty = _mm_or_si128(_mm_cmpgt_epi32(x0, x1), _mm_cmpgt_epi32(y0, y1));
  __m128i rejected = _mm_or_si128(empty, zeroArea);
  if (cullBackFaces)
  {
    rejected = _mm_or_si128(rejected, back);
  }
  if (cullFrontFaces) // area > 0: neither zero nor negative
  {
    rejected = _mm_or_si128(rejected, _mm_castps_si128(_mm_cmpgt_ps(area, _mm_setzero_ps())));
  }
  const int ts = Rasterizer::TileShift;
  const __m128i oneTile =
    _mm_and_si128(_mm_cmpeq_epi32(_mm_srai_epi32(x0, ts), _mm_srai_epi32(x1, ts)),
      _mm_cmpeq_epi32(_mm_srai_epi32(y0, ts), _mm_srai_epi32(y1, ts)));
  const __m128i two = _mm_set1_epi32(2);
  const __m128i quad = _mm_and_si128(_mm_and_si128(small, oneTile),
    _mm_and_si128(
      _mm_cmplt_epi32(_mm_sub_epi32(x1, x0), two), _mm_cmplt_epi32(_mm_sub_epi32(y1, y0), two)));

  // The refs as binned, and the tile of one-tile lanes: ty·tilesX + tx, exact in float.
  const __m128i refs =
    _mm_or_si128(_mm_add_epi32(_mm_set1_epi32(static_cast<int>(first)), _mm_setr_epi32(0, 1, 2, 3)),
      _mm_or_si128(_mm_and_si128(back, _mm_set1_epi32(static_cast<int>(Rasterizer::BackBit))),
        _mm_and_si128(quad, _mm_set1_epi32(static_cast<int>(Rasterizer::QuadBit)))));
  const __m128 tile = _mm_add_ps(
    _mm_mul_ps(_mm_cvtepi32_ps(_mm_srai_epi32(y0, ts)), _mm_set1_ps(static_cast<float>(tilesX))),
    _mm_cvtepi32_ps(_mm_srai_epi32(x0, ts)));
  _mm_store_si128(reinterpret_cast<__m128i*>(out.Ref), refs);
  _mm_store_si128(reinterpret_cast<__m128i*>(out.Tile), _mm_cvttps_epi32(tile));
  _mm_store_si128(reinterpret_cast<__m128i*>(out.X0), x0);
  _mm_store_si128(reinterpret_cast<__m128i*>(out.Y0), y0);
  _mm_store_si128(reinterpret_cast<__m128i*>(out.X1), x1);
  _mm_store_si128(reinterpret_cast<__m128i*>(out.Y1), y1);
  out.Small = bits(small);
  out.Drawn = ~bits(rejected) & 0xF;
  out.Back = bits(back);
  out.OneTile = bits(oneTile);
  out.Quad = bits(quad);
}
} // namespace detail
} // namespace raster
} // namespace phong
#endif
