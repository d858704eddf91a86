// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file Coverage.h
 * \brief Which pixel centres of a box a triangle covers: edge functions on 8-bit fixed-point
 *        vertices with the top-left fill rule. Internal to the rasteriser (no VTK).
 *
 * coverBox() is exact for any triangle within the guard band (64-bit edge functions) and
 * calls sample(x, y, e0, e1) for each covered centre, with the edge functions of the edges
 * opposite vertices 0 and 1 (without the bias: the barycentrics' numerators).
 * coverQuads() does what coverBox() does for four tiny triangles at once (boxes of at most
 * 2×2 centres: 85% of the visits of a 1M-triangle sphere at 1080p), one per SSE2 lane, in
 * float, where their edge functions are exact integers.
 */
#pragma once

#include "Rasterizer.h"

#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#define PHONG_RASTER_SSE2_COVERAGE 1
#endif

namespace phong
{
namespace raster
{
namespace detail
{
/// A counter-clockwise triangle's vertices in fixed point and the fill-rule bias of each edge
/// (edge k is the one opposite vertex k).
struct EdgeSetup
{
  std::int64_t X[3], Y[3];
  std::int64_t Bias[3];

  explicit EdgeSetup(const Rasterizer::Screen* const q[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      this->X[k] = q[k]->X;
      this->Y[k] = q[k]->Y;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      this->Bias[k] = fillBias(this->X[a], this->Y[a], this->X[b], this->Y[b]);
    }
  }
  /// Edge function k (opposite vertex k) at fixed-point (px, py), without the bias.
  std::int64_t at(int k, std::int64_t px, std::int64_t py) const
  {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    return edge(this->X[a], this->Y[a], this->X[b], this->Y[b], px, py);
  }
};

constexpr std::int64_t Step = std::int64_t(1) << Rasterizer::SubPixelBits, Half = Step / 2;

/// Covered pixel centres of [x0, x1] × [y0, y1], 64-bit edge functions stepped per pixel.
template <typename Sample>
inline void coverBox(const EdgeSetup& s, int x0, int y0, int x1, int y1, Sample&& sample)
{
  std::int64_t dx[3];
  for (int k = 0; k < 3; ++k)
  {
    dx[k] = -(s.Y[(k + 2) % 3] - s.Y[(k + 1) % 3]) * Step;
  }
  for (int y = y0; y <= y1; ++y)
  {
    const std::int64_t py = y * Step + Half, px0 = x0 * Step + Half; // pixel centres
    std::int64_t e0 = s.at(0, px0, py) + s.Bias[0], e1 = s.at(1, px0, py) + s.Bias[1],
                 e2 = s.at(2, px0, py) + s.Bias[2];
    for (int x = x0; x <= x1; ++x, e0 += dx[0], e1 += dx[1], e2 += dx[2])
    {
      if ((e0 | e1 | e2) >= 0) // else outside, or on an edge the fill rule gives away
      {
        sample(x, y, e0 - s.Bias[0], e1 - s.Bias[1]);
      }
    }
  }
}

/// Triangles narrower and lower than this (sub-pixel units, i.e. 8 pixels) whose box holds at
/// most 2×2 pixel centres may go through coverQuads() (Rasterizer::QuadBit). Relative to their
/// box's first centre every coordinate is below 2^11, so each product is below 2^22 and each
/// edge function below 2^24: exact integers in float.
constexpr std::int32_t QuadExtent = 1 << 11;

#ifdef PHONG_RASTER_SSE2_COVERAGE
/// Lane-wise min and max of 32-bit integers (SSE2 has no pminsd / pmaxsd).
inline __m128i min32(__m128i a, __m128i b)
{
  const __m128i gt = _mm_cmpgt_epi32(a, b);
  return _mm_or_si128(_mm_and_si128(gt, b), _mm_andnot_si128(gt, a));
}
inline __m128i max32(__m128i a, __m128i b)
{
  const __m128i gt = _mm_cmpgt_epi32(a, b);
  return _mm_or_si128(_mm_and_si128(gt, a), _mm_andnot_si128(gt, b));
}

/// The pixelBox() of four triangles, vertices x[k], y[k] in lanes: the pixel centres
/// ceil(min − ½) … floor(max − ½), clamped to [loX, hiX] × [loY, hiY], and the extents.
struct BoxLanes
{
  __m128i X0, Y0, X1, Y1, ExtentX, ExtentY;
};
inline BoxLanes pixelBoxLanes(
  const __m128i x[3], const __m128i y[3], int loX, int loY, int hiX, int hiY)
{
  const int shift = Rasterizer::SubPixelBits;
  const __m128i roundUp = _mm_set1_epi32(static_cast<int>(Step - Half - 1)),
                half = _mm_set1_epi32(static_cast<int>(Half));
  const __m128i minX = min32(min32(x[0], x[1]), x[2]), maxX = max32(max32(x[0], x[1]), x[2]);
  const __m128i minY = min32(min32(y[0], y[1]), y[2]), maxY = max32(max32(y[0], y[1]), y[2]);
  BoxLanes b;
  b.X0 = max32(_mm_set1_epi32(loX), _mm_srai_epi32(_mm_add_epi32(minX, roundUp), shift));
  b.Y0 = max32(_mm_set1_epi32(loY), _mm_srai_epi32(_mm_add_epi32(minY, roundUp), shift));
  b.X1 = min32(_mm_set1_epi32(hiX), _mm_srai_epi32(_mm_sub_epi32(maxX, half), shift));
  b.Y1 = min32(_mm_set1_epi32(hiY), _mm_srai_epi32(_mm_sub_epi32(maxY, half), shift));
  b.ExtentX = _mm_sub_epi32(maxX, minX);
  b.ExtentY = _mm_sub_epi32(maxY, minY);
  return b;
}

/// Up to four (SSE2) or eight (AVX2, CoverageAVX2.h) such triangles side by side, one per
/// lane, in submission order.
struct QuadBatch
{
  static constexpr int MaxLanes = 8;
  int Lanes = 4; ///< the batch is full at this count: 4, or 8 with AVX2
  /// Window coordinates of the (counter-clockwise) vertices. Stale lanes keep old values.
  alignas(32) std::int32_t X[3][MaxLanes] = {}, Y[3][MaxLanes] = {};
  alignas(32) float Z[3][MaxLanes] = {};
  Rasterizer::Ref Ref[MaxLanes] = {};
  int Count = 0;
  /// Set by coverQuads(): each lane's box, [X0, X0 + W) × [Y0, Y0 + H).
  alignas(32) std::int32_t X0[MaxLanes], Y0[MaxLanes], W[MaxLanes], H[MaxLanes];

  void add(Rasterizer::Ref ref, const Rasterizer::Screen& a, const Rasterizer::Screen& b,
    const Rasterizer::Screen& c)
  {
    const int lane = this->Count++;
    const Rasterizer::Screen* q[3] = { &a, &b, &c };
    for (int k = 0; k < 3; ++k)
    {
      this->X[k][lane] = q[k]->X;
      this->Y[k][lane] = q[k]->Y;
      this->Z[k][lane] = q[k]->Z;
    }
    this->Ref[lane] = ref;
  }
};

/// The covered samples of a four-lane batch: for each lane in order, each covered centre of its box
/// (clamped to the tile [tx0, tx1] × [ty0, ty1]), emit(lane, x, y, l0, l1, z) with the
/// screen-space barycentrics and depth coverBox()'s caller computes from the same exact
/// values by the same operations. Empties the batch.
template <typename Emit>
inline void coverQuads(QuadBatch& q, int tx0, int ty0, int tx1, int ty1, Emit&& emit)
{
  auto load = [](const std::int32_t* v)
  { return _mm_load_si128(reinterpret_cast<const __m128i*>(v)); };
  __m128i vx[3], vy[3];
  for (int k = 0; k < 3; ++k)
  {
    vx[k] = load(q.X[k]);
    vy[k] = load(q.Y[k]);
  }
  const BoxLanes box = pixelBoxLanes(vx, vy, tx0, ty0, tx1, ty1); // clamped to the tile
  const __m128i x0 = box.X0, y0 = box.Y0, x1 = box.X1, y1 = box.Y1;
  const __m128i half = _mm_set1_epi32(static_cast<int>(Half));
  const int shift = Rasterizer::SubPixelBits;
  const __m128i lanes = _mm_cmplt_epi32(_mm_setr_epi32(0, 1, 2, 3), _mm_set1_epi32(q.Count));
  const __m128i w =
    _mm_and_si128(lanes, _mm_sub_epi32(_mm_add_epi32(x1, _mm_set1_epi32(1)), x0)); // 0: empty lane
  const __m128i h = _mm_sub_epi32(_mm_add_epi32(y1, _mm_set1_epi32(1)), y0);
  _mm_store_si128(reinterpret_cast<__m128i*>(q.X0), x0);
  _mm_store_si128(reinterpret_cast<__m128i*>(q.Y0), y0);
  _mm_store_si128(reinterpret_cast<__m128i*>(q.W), w);
  _mm_store_si128(reinterpret_cast<__m128i*>(q.H), h);
  // Vertices relative to the box's first centre (exact in float, below 2^11).
  const __m128i px = _mm_add_epi32(_mm_slli_epi32(x0, shift), half),
                py = _mm_add_epi32(_mm_slli_epi32(y0, shift), half);
  __m128 rx[3], ry[3];
  for (int k = 0; k < 3; ++k)
  {
    rx[k] = _mm_cvtepi32_ps(_mm_sub_epi32(vx[k], px));
    ry[k] = _mm_cvtepi32_ps(_mm_sub_epi32(vy[k], py));
  }

  const __m128 zero = _mm_setzero_ps(), fone = _mm_set1_ps(1.0f), minusOne = _mm_set1_ps(-1.0f);
  const __m128 step = _mm_set1_ps(static_cast<float>(Step));
  __m128 e[3], bias[3], across[3], up[3];
  for (int k = 0; k < 3; ++k) // edge k runs from vertex a to vertex b, opposite vertex k
  {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const __m128 dx = _mm_sub_ps(rx[b], rx[a]), dy = _mm_sub_ps(ry[b], ry[a]);
    e[k] = _mm_sub_ps(_mm_mul_ps(dy, rx[a]), _mm_mul_ps(dx, ry[a])); // edge() at the first centre
    // fillBias(): 0 for a left or top edge (going down, or horizontal going left), else −1.
    const __m128 owns =
      _mm_or_ps(_mm_cmplt_ps(dy, zero), _mm_and_ps(_mm_cmpeq_ps(dy, zero), _mm_cmplt_ps(dx, zero)));
    bias[k] = _mm_andnot_ps(owns, minusOne);
    across[k] = _mm_mul_ps(_mm_sub_ps(zero, dy), step);
    up[k] = _mm_mul_ps(dx, step);
  }
  // Twice the area: the three edge functions sum to it anywhere. 1 / area as sample() has it.
  const __m128 invArea = _mm_div_ps(fone, _mm_add_ps(_mm_add_ps(e[0], e[1]), e[2]));
  const __m128 z0 = _mm_load_ps(q.Z[0]), z1 = _mm_load_ps(q.Z[1]), z2 = _mm_load_ps(q.Z[2]);
  // Bit 4·lane + s of `covered`: the lane covers centre s of its box, (s & 1, s >> 1).
  static constexpr std::uint16_t Spread[16] = { 0x0000, 0x0001, 0x0010, 0x0011, 0x0100, 0x0101,
    0x0110, 0x0111, 0x1000, 0x1001, 0x1010, 0x1011, 0x1100, 0x1101, 0x1110, 0x1111 };
  unsigned covered = 0;
  alignas(16) float l0[4][4], l1[4][4], depth[4][4];
  for (int s = 0; s < 4; ++s)
  {
    const int ox = s & 1, oy = s >> 1;
    __m128 in = _mm_castsi128_ps(_mm_and_si128(
      _mm_cmplt_epi32(_mm_set1_epi32(ox), w), _mm_cmplt_epi32(_mm_set1_epi32(oy), h)));
    __m128 f[3];
    for (int k = 0; k < 3; ++k)
    {
      f[k] = ox ? _mm_add_ps(e[k], across[k]) : e[k];
      f[k] = oy ? _mm_add_ps(f[k], up[k]) : f[k];
      in = _mm_and_ps(in, _mm_cmpge_ps(_mm_add_ps(f[k], bias[k]), zero));
    }
    covered |= static_cast<unsigned>(Spread[_mm_movemask_ps(in)]) << s;
    const __m128 b0 = _mm_mul_ps(f[0], invArea), b1 = _mm_mul_ps(f[1], invArea);
    const __m128 b2 = _mm_sub_ps(_mm_sub_ps(fone, b0), b1);
    _mm_store_ps(l0[s], b0);
    _mm_store_ps(l1[s], b1);
    _mm_store_ps(
      depth[s], _mm_add_ps(_mm_add_ps(_mm_mul_ps(b0, z0), _mm_mul_ps(b1, z1)), _mm_mul_ps(b2, z2)));
  }
  for (; covered; covered &= covered - 1) // lanes in order, each lane's centres in order
  {
    const int bit = __builtin_ctz(covered), lane = bit >> 2, s = bit & 3;
    emit(
      lane, q.X0[lane] + (s & 1), q.Y0[lane] + (s >> 1), l0[s][lane], l1[s][lane], depth[s][lane]);
  }
  q.Count = 0;
}
#endif
} // namespace detail
} // namespace raster
} // namespace phong
