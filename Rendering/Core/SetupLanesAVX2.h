// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file SetupLanesAVX2.h
 * \brief setupLanes() eight triangles at a time in AVX2 lanes, where the processor has AVX2
 *        (Rasterizer::UsesAVX2()). Internal to the rasteriser (no VTK).
 *
 * Integer operations and, for the facing, the float area of vertex differences below 2^11
 * (an integer below 2^23, exact): the values setupLanes() computes, lane by lane, so the bins
 * are the same (TestTinyTriangles compares the images of both paths bit for bit).
 */
#pragma once

#include "CoverageAVX2.h"
#include "SetupLanes.h"

#ifdef PHONG_RASTER_AVX2_COVERAGE
namespace phong
{
namespace raster
{
namespace detail
{
PHONG_AVX2 inline int bits8(__m256i mask)
{
  return _mm256_movemask_ps(_mm256_castsi256_ps(mask));
}
PHONG_AVX2 inline __m256 diff8(__m256i p, __m256i q)
{
  return _mm256_cvtepi32_ps(_mm256_sub_epi32(p, q));
}

/// Sets up the draw triangles first … first + 7, vertices v[k][0..2], on a width × height
/// screen of tilesX tiles a row (setupLanes() on eight lanes).
PHONG_AVX2 inline void setupLanes8(const Rasterizer::Screen* const v[8][3], std::uint32_t first,
  int width, int height, int tilesX, bool cullBackFaces, bool cullFrontFaces, TriangleLanes& out)
{
  __m256i x[3], y[3];
  for (int j = 0; j < 3; ++j)
  {
    x[j] = _mm256_setr_epi32(v[0][j]->X, v[1][j]->X, v[2][j]->X, v[3][j]->X, v[4][j]->X, v[5][j]->X,
      v[6][j]->X, v[7][j]->X);
    y[j] = _mm256_setr_epi32(v[0][j]->Y, v[1][j]->Y, v[2][j]->Y, v[3][j]->Y, v[4][j]->Y, v[5][j]->Y,
      v[6][j]->Y, v[7][j]->Y);
  }
  const BoxLanes8 box = pixelBoxLanes8(x, y, 0, 0, width - 1, height - 1); // clamped to the screen
  const __m256i x0 = box.X0, y0 = box.Y0, x1 = box.X1, y1 = box.Y1;
  const __m256i extent = _mm256_set1_epi32(QuadExtent);
  const __m256i small = _mm256_and_si256(
    _mm256_cmpgt_epi32(extent, box.ExtentX), _mm256_cmpgt_epi32(extent, box.ExtentY));

  // edge(a, b, d): (bx − ax)(dy − ay) − (by − ay)(dx − ax), exact in float for small lanes.
  const __m256 area = _mm256_sub_ps(_mm256_mul_ps(diff8(x[1], x[0]), diff8(y[2], y[0])),
    _mm256_mul_ps(diff8(y[1], y[0]), diff8(x[2], x[0])));
  const __m256 zero = _mm256_setzero_ps();
  const __m256i zeroArea = _mm256_castps_si256(_mm256_cmp_ps(area, zero, _CMP_EQ_OQ));
  const __m256i back = _mm256_castps_si256(_mm256_cmp_ps(area, zero, _CMP_LT_OS));

  const __m256i empty = _mm256_or_si256(_mm256_cmpgt_epi32(x0, x1), _mm256_cmpgt_epi32(y0, y1));
  __m256i rejected = _mm256_or_si256(empty, zeroArea);
  if (cullBackFaces)
  {
    rejected = _mm256_or_si256(rejected, back);
  }
  if (cullFrontFaces) // area > 0: neither zero nor negative
  {
    rejected =
      _mm256_or_si256(rejected, _mm256_castps_si256(_mm256_cmp_ps(zero, area, _CMP_LT_OS)));
  }
  const int ts = Rasterizer::TileShift;
  const __m256i tx = _mm256_srai_epi32(x0, ts), ty = _mm256_srai_epi32(y0, ts);
  const __m256i oneTile = _mm256_and_si256(_mm256_cmpeq_epi32(tx, _mm256_srai_epi32(x1, ts)),
    _mm256_cmpeq_epi32(ty, _mm256_srai_epi32(y1, ts)));
  const __m256i two = _mm256_set1_epi32(2);
  const __m256i quad = _mm256_and_si256(_mm256_and_si256(small, oneTile),
    _mm256_and_si256(_mm256_cmpgt_epi32(two, _mm256_sub_epi32(x1, x0)),
      _mm256_cmpgt_epi32(two, _mm256_sub_epi32(y1, y0))));

  // The refs as binned, and the tile of one-tile lanes: ty·tilesX + tx.
  const __m256i refs = _mm256_or_si256(_mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(first)),
                                         _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)),
    _mm256_or_si256(
      _mm256_and_si256(back, _mm256_set1_epi32(static_cast<int>(Rasterizer::BackBit))),
      _mm256_and_si256(quad, _mm256_set1_epi32(static_cast<int>(Rasterizer::QuadBit)))));
  const __m256i tile = _mm256_add_epi32(_mm256_mullo_epi32(ty, _mm256_set1_epi32(tilesX)), tx);
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.Ref), refs);
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.Tile), tile);
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.X0), x0);
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.Y0), y0);
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.X1), x1);
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.Y1), y1);
  out.Small = bits8(small);
  out.Drawn = ~bits8(rejected) & 0xFF;
  out.Back = bits8(back);
  out.OneTile = bits8(oneTile);
  out.Quad = bits8(quad);
}
} // namespace detail
} // namespace raster
} // namespace phong
#endif
