// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file CoverageAVX2.h
 * \brief coverQuads() eight tiny triangles at a time, in AVX2 lanes, chosen at run time on a
 *        processor that has AVX2 (Rasterizer::UsesAVX2()). Internal to the rasteriser (no VTK).
 *
 * The same operations as the SSE2 coverQuads() on the same exact values (every edge function
 * is an integer below 2^24, so exact in float; the barycentrics and depth take one IEEE
 * multiply, add, subtract or divide each, in the same order, and no FMA: the functions here
 * are compiled for "avx2" only, which does not let the compiler contract a·b + c). Samples
 * reach emit() in the order of two successive four-lane batches, so the visibility buffer,
 * and hence the image, is the SSE2 path's bit for bit (TestTinyTriangles checks both).
 */
#pragma once

#include "Coverage.h"

#if defined(PHONG_RASTER_SSE2_COVERAGE) && defined(__x86_64__) &&                                  \
  (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define PHONG_RASTER_AVX2_COVERAGE 1
#define PHONG_AVX2 __attribute__((target("avx2")))

namespace phong
{
namespace raster
{
namespace detail
{
/// pixelBoxLanes() in eight lanes: the pixel centres ceil(min − ½) … floor(max − ½) of eight
/// triangles, clamped to [loX, hiX] × [loY, hiY], and their extents.
struct BoxLanes8
{
  __m256i X0, Y0, X1, Y1, ExtentX, ExtentY;
};
PHONG_AVX2 inline BoxLanes8 pixelBoxLanes8(
  const __m256i x[3], const __m256i y[3], int loX, int loY, int hiX, int hiY)
{
  const int shift = Rasterizer::SubPixelBits;
  const __m256i roundUp = _mm256_set1_epi32(static_cast<int>(Step - Half - 1)),
                half = _mm256_set1_epi32(static_cast<int>(Half));
  const __m256i minX = _mm256_min_epi32(_mm256_min_epi32(x[0], x[1]), x[2]),
                maxX = _mm256_max_epi32(_mm256_max_epi32(x[0], x[1]), x[2]);
  const __m256i minY = _mm256_min_epi32(_mm256_min_epi32(y[0], y[1]), y[2]),
                maxY = _mm256_max_epi32(_mm256_max_epi32(y[0], y[1]), y[2]);
  BoxLanes8 b;
  b.X0 = _mm256_max_epi32(
    _mm256_set1_epi32(loX), _mm256_srai_epi32(_mm256_add_epi32(minX, roundUp), shift));
  b.Y0 = _mm256_max_epi32(
    _mm256_set1_epi32(loY), _mm256_srai_epi32(_mm256_add_epi32(minY, roundUp), shift));
  b.X1 = _mm256_min_epi32(
    _mm256_set1_epi32(hiX), _mm256_srai_epi32(_mm256_sub_epi32(maxX, half), shift));
  b.Y1 = _mm256_min_epi32(
    _mm256_set1_epi32(hiY), _mm256_srai_epi32(_mm256_sub_epi32(maxY, half), shift));
  b.ExtentX = _mm256_sub_epi32(maxX, minX);
  b.ExtentY = _mm256_sub_epi32(maxY, minY);
  return b;
}

/// The lanes' boxes (pixelBoxLanes() in eight lanes), their first centres and the edge set-up.
struct QuadLanes8
{
  __m256i X0, Y0, W, H;
  __m256 E[3], Bias[3], Across[3], Up[3], InvArea;
};

PHONG_AVX2 inline QuadLanes8 setupQuads8(QuadBatch& q, int tx0, int ty0, int tx1, int ty1)
{
  const int shift = Rasterizer::SubPixelBits;
  __m256i vx[3], vy[3];
  for (int k = 0; k < 3; ++k)
  {
    vx[k] = _mm256_load_si256(reinterpret_cast<const __m256i*>(q.X[k]));
    vy[k] = _mm256_load_si256(reinterpret_cast<const __m256i*>(q.Y[k]));
  }
  const __m256i half = _mm256_set1_epi32(static_cast<int>(Half)), one = _mm256_set1_epi32(1);
  const BoxLanes8 box = pixelBoxLanes8(vx, vy, tx0, ty0, tx1, ty1); // clamped to the tile
  QuadLanes8 l;
  l.X0 = box.X0;
  l.Y0 = box.Y0;
  const __m256i x1 = box.X1, y1 = box.Y1;
  const __m256i lanes =
    _mm256_cmpgt_epi32(_mm256_set1_epi32(q.Count), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  l.W = _mm256_and_si256(lanes, _mm256_sub_epi32(_mm256_add_epi32(x1, one), l.X0)); // 0: empty
  l.H = _mm256_sub_epi32(_mm256_add_epi32(y1, one), l.Y0);
  // Vertices relative to the box's first centre (exact in float, below 2^11).
  const __m256i px = _mm256_add_epi32(_mm256_slli_epi32(l.X0, shift), half),
                py = _mm256_add_epi32(_mm256_slli_epi32(l.Y0, shift), half);
  __m256 rx[3], ry[3];
  for (int k = 0; k < 3; ++k)
  {
    rx[k] = _mm256_cvtepi32_ps(_mm256_sub_epi32(vx[k], px));
    ry[k] = _mm256_cvtepi32_ps(_mm256_sub_epi32(vy[k], py));
  }
  const __m256 zero = _mm256_setzero_ps(), minusOne = _mm256_set1_ps(-1.0f);
  const __m256 step = _mm256_set1_ps(static_cast<float>(Step));
  for (int k = 0; k < 3; ++k) // edge k runs from vertex a to vertex b, opposite vertex k
  {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const __m256 dx = _mm256_sub_ps(rx[b], rx[a]), dy = _mm256_sub_ps(ry[b], ry[a]);
    l.E[k] = _mm256_sub_ps(_mm256_mul_ps(dy, rx[a]), _mm256_mul_ps(dx, ry[a]));
    // fillBias(): 0 for a left or top edge (going down, or horizontal going left), else −1.
    const __m256 owns = _mm256_or_ps(_mm256_cmp_ps(dy, zero, _CMP_LT_OQ),
      _mm256_and_ps(_mm256_cmp_ps(dy, zero, _CMP_EQ_OQ), _mm256_cmp_ps(dx, zero, _CMP_LT_OQ)));
    l.Bias[k] = _mm256_andnot_ps(owns, minusOne);
    l.Across[k] = _mm256_mul_ps(_mm256_sub_ps(zero, dy), step);
    l.Up[k] = _mm256_mul_ps(dx, step);
  }
  l.InvArea =
    _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_add_ps(_mm256_add_ps(l.E[0], l.E[1]), l.E[2]));
  _mm256_store_si256(reinterpret_cast<__m256i*>(q.X0), l.X0);
  _mm256_store_si256(reinterpret_cast<__m256i*>(q.Y0), l.Y0);
  _mm256_store_si256(reinterpret_cast<__m256i*>(q.W), l.W);
  _mm256_store_si256(reinterpret_cast<__m256i*>(q.H), l.H);
  return l;
}

/// Centre s = (s & 1, s >> 1) of every lane's box: the covered lanes (bit per lane) and the
/// barycentrics and depth there.
PHONG_AVX2 inline unsigned coverCentre8(
  const QuadLanes8& l, const QuadBatch& q, int s, float* l0, float* l1, float* depth)
{
  const int ox = s & 1, oy = s >> 1;
  __m256 in = _mm256_castsi256_ps(_mm256_and_si256(_mm256_cmpgt_epi32(l.W, _mm256_set1_epi32(ox)),
    _mm256_cmpgt_epi32(l.H, _mm256_set1_epi32(oy))));
  const __m256 zero = _mm256_setzero_ps();
  __m256 f[3];
  for (int k = 0; k < 3; ++k)
  {
    f[k] = ox ? _mm256_add_ps(l.E[k], l.Across[k]) : l.E[k];
    f[k] = oy ? _mm256_add_ps(f[k], l.Up[k]) : f[k];
    in = _mm256_and_ps(in, _mm256_cmp_ps(_mm256_add_ps(f[k], l.Bias[k]), zero, _CMP_GE_OQ));
  }
  const __m256 b0 = _mm256_mul_ps(f[0], l.InvArea), b1 = _mm256_mul_ps(f[1], l.InvArea);
  const __m256 b2 = _mm256_sub_ps(_mm256_sub_ps(_mm256_set1_ps(1.0f), b0), b1);
  const __m256 z0 = _mm256_load_ps(q.Z[0]), z1 = _mm256_load_ps(q.Z[1]),
               z2 = _mm256_load_ps(q.Z[2]);
  _mm256_store_ps(l0, b0);
  _mm256_store_ps(l1, b1);
  _mm256_store_ps(depth,
    _mm256_add_ps(
      _mm256_add_ps(_mm256_mul_ps(b0, z0), _mm256_mul_ps(b1, z1)), _mm256_mul_ps(b2, z2)));
  return static_cast<unsigned>(_mm256_movemask_ps(in));
}

/// coverQuads() for up to eight lanes (q.Lanes == 8): each lane's covered centres, lanes in
/// order, each lane's centres in order. Empties the batch.
template <typename Emit>
PHONG_AVX2 inline void coverQuadsAVX2(QuadBatch& q, int tx0, int ty0, int tx1, int ty1, Emit&& emit)
{
  const QuadLanes8 l = setupQuads8(q, tx0, ty0, tx1, ty1);
  // Bit 4·lane + s of `covered`: the lane covers centre s of its box.
  static constexpr std::uint16_t Spread[16] = { 0x0000, 0x0001, 0x0010, 0x0011, 0x0100, 0x0101,
    0x0110, 0x0111, 0x1000, 0x1001, 0x1010, 0x1011, 0x1100, 0x1101, 0x1110, 0x1111 };
  std::uint32_t covered = 0;
  alignas(32) float l0[4][8], l1[4][8], depth[4][8];
  for (int s = 0; s < 4; ++s)
  {
    const unsigned in = coverCentre8(l, q, s, l0[s], l1[s], depth[s]);
    covered |= (static_cast<std::uint32_t>(Spread[in & 15]) |
                 static_cast<std::uint32_t>(Spread[in >> 4]) << 16)
      << s;
  }
  for (; covered; covered &= covered - 1)
  {
    const int bit = __builtin_ctz(covered), lane = bit >> 2, s = bit & 3;
    emit(
      lane, q.X0[lane] + (s & 1), q.Y0[lane] + (s >> 1), l0[s][lane], l1[s][lane], depth[s][lane]);
  }
  q.Count = 0;
}
} // namespace detail
} // namespace raster
} // namespace phong
#endif

#ifdef PHONG_RASTER_AVX2_COVERAGE
namespace phong
{
namespace raster
{
namespace detail
{
/// Whether every edge function of `s` (with its bias) at the pixel centres of [x0, x1] ×
/// [y0, y1] fits 32 bits: they are linear, so their extremes lie at the box's corners.
inline bool boxFits32(const EdgeSetup& s, int x0, int y0, int x1, int y1)
{
  constexpr std::int64_t limit = (std::int64_t(1) << 31) - 2; // and without the bias (+1)
  for (int k = 0; k < 3; ++k)
  {
    for (int corner = 0; corner < 4; ++corner)
    {
      const std::int64_t px = (corner & 1 ? x1 : x0) * Step + Half,
                         py = (corner & 2 ? y1 : y0) * Step + Half;
      const std::int64_t e = s.at(k, px, py) + s.Bias[k];
      if (e > limit || e < -limit)
      {
        return false;
      }
    }
  }
  return true;
}

/// coverBox() eight pixel centres a step for a box where boxFits32(): the covered centres in
/// the same order, each handed to store(x, y, l0, l1, z) with the barycentrics and depth the
/// scalar loop computes, from the same integers by the same IEEE operations (an integer's
/// conversion to float rounds alike from 32 or 64 bits). Lanes past x1 may wrap; they are
/// masked. Returns whether any store() returned true.
template <typename Store>
PHONG_AVX2 inline bool coverBoxAVX2(const EdgeSetup& s, int x0, int y0, int x1, int y1,
  const float Z[3], float invArea, Store&& store)
{
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  __m256i across[3], bias[3];
  for (int k = 0; k < 3; ++k)
  {
    const std::int32_t dx =
      static_cast<std::int32_t>(-(s.Y[(k + 2) % 3] - s.Y[(k + 1) % 3]) * Step);
    across[k] = _mm256_mullo_epi32(lane, _mm256_set1_epi32(dx)); // wraps only past the box
    bias[k] = _mm256_set1_epi32(static_cast<std::int32_t>(s.Bias[k]));
  }
  const __m256 scale = _mm256_set1_ps(invArea), one = _mm256_set1_ps(1.0f);
  const __m256 z0 = _mm256_set1_ps(Z[0]), z1 = _mm256_set1_ps(Z[1]), z2 = _mm256_set1_ps(Z[2]);
  alignas(32) float l0[8], l1[8], depth[8];
  bool visible = false;
  for (int y = y0; y <= y1; ++y)
  {
    const std::int64_t py = y * Step + Half;
    for (int x = x0; x <= x1; x += 8)
    {
      const std::int64_t px = x * Step + Half;
      __m256i e[3];
      for (int k = 0; k < 3; ++k)
      {
        e[k] = _mm256_add_epi32(
          _mm256_set1_epi32(static_cast<std::int32_t>(s.at(k, px, py) + s.Bias[k])), across[k]);
      }
      const __m256i inside = _mm256_or_si256(_mm256_or_si256(e[0], e[1]), e[2]); // sign: out
      const int lanes = std::min(8, x1 - x + 1);
      unsigned covered = ~static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(inside))) &
        ((1u << lanes) - 1);
      if (!covered)
      {
        continue;
      }
      // The barycentrics' numerators are the edge functions without their bias.
      const __m256 b0 = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_sub_epi32(e[0], bias[0])), scale);
      const __m256 b1 = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_sub_epi32(e[1], bias[1])), scale);
      const __m256 b2 = _mm256_sub_ps(_mm256_sub_ps(one, b0), b1);
      _mm256_store_ps(l0, b0);
      _mm256_store_ps(l1, b1);
      _mm256_store_ps(depth,
        _mm256_add_ps(
          _mm256_add_ps(_mm256_mul_ps(b0, z0), _mm256_mul_ps(b1, z1)), _mm256_mul_ps(b2, z2)));
      for (; covered; covered &= covered - 1)
      {
        const int i = __builtin_ctz(covered);
        visible |= store(x + i, y, l0[i], l1[i], depth[i]);
      }
    }
  }
  return visible;
}
} // namespace detail
} // namespace raster
} // namespace phong
#endif
