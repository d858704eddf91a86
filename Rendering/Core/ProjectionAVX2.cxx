// SPDX-License-Identifier: BSD-3-Clause
// projectRange() eight vertices at a time in AVX2 lanes (Projection.h): the SSE2 path's
// operations, in the same order, on twice the lanes, so the scalar path's bits. Compiled for
// "avx2" per function (no FMA: a·b + c stays two roundings), called only where the processor
// has AVX2 (Rasterizer::UsesAVX2()).
#include "Projection.h"

#include <cstring>
#include <limits>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>

namespace phong
{
namespace raster
{
namespace detail
{
namespace
{
#define PHONG_AVX2 __attribute__((target("avx2")))

/// Eight vertices' clip coordinates, x, y, z, w in lanes.
struct Clip8
{
  __m256 X, Y, Z, W;
};

PHONG_AVX2 inline Clip8 loadClip8(const Vertices& v, std::size_t i, const __m256 m[4][4])
{
  Clip8 c;
  if (v.Clip)
  {
    __m128 lo[4], hi[4];
    for (int k = 0; k < 4; ++k)
    {
      lo[k] = _mm_loadu_ps(&v.Clip[i + k].x);
      hi[k] = _mm_loadu_ps(&v.Clip[i + 4 + k].x);
    }
    _MM_TRANSPOSE4_PS(lo[0], lo[1], lo[2], lo[3]);
    _MM_TRANSPOSE4_PS(hi[0], hi[1], hi[2], hi[3]);
    c.X = _mm256_set_m128(hi[0], lo[0]);
    c.Y = _mm256_set_m128(hi[1], lo[1]);
    c.Z = _mm256_set_m128(hi[2], lo[2]);
    c.W = _mm256_set_m128(hi[3], lo[3]);
    return c;
  }
  const glm::vec3* p = v.Points + i;
  const __m256 px = _mm256_setr_ps(p[0].x, p[1].x, p[2].x, p[3].x, p[4].x, p[5].x, p[6].x, p[7].x);
  const __m256 py = _mm256_setr_ps(p[0].y, p[1].y, p[2].y, p[3].y, p[4].y, p[5].y, p[6].y, p[7].y);
  const __m256 pz = _mm256_setr_ps(p[0].z, p[1].z, p[2].z, p[3].z, p[4].z, p[5].z, p[6].z, p[7].z);
  __m256 r[4];
  for (int row = 0; row < 4; ++row) // glm: (m0·x + m1·y) + (m2·z + m3·1), and m3·1 = m3
  {
    r[row] =
      _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(m[0][row], px), _mm256_mul_ps(m[1][row], py)),
        _mm256_add_ps(_mm256_mul_ps(m[2][row], pz), m[3][row]));
  }
  c.X = r[0], c.Y = r[1], c.Z = r[2], c.W = r[3];
  return c;
}

// The SSE2 path's predicates: cmpge/cmple/cmplt/cmpgt are the ordered, signalling ones.
PHONG_AVX2 inline __m256 lessEqual(__m256 a, __m256 b)
{
  return _mm256_cmp_ps(a, b, _CMP_LE_OS);
}
PHONG_AVX2 inline __m256 less(__m256 a, __m256 b)
{
  return _mm256_cmp_ps(a, b, _CMP_LT_OS);
}
PHONG_AVX2 inline __m256i bit(__m256 mask, int b)
{
  return _mm256_and_si256(_mm256_castps_si256(mask), _mm256_set1_epi32(b));
}

/// vertexFlags() of eight vertices, as 32-bit lanes.
PHONG_AVX2 inline __m256i flags8(const Clip8& c, const Viewport& vp)
{
  const __m256 sign = _mm256_set1_ps(-0.0f), negW = _mm256_xor_ps(c.W, sign);
  const __m256 largest = _mm256_set1_ps(std::numeric_limits<float>::max());
  const __m256 inside = _mm256_and_ps(_mm256_and_ps(lessEqual(negW, c.Z), lessEqual(c.W, largest)),
    _mm256_and_ps(lessEqual(_mm256_andnot_ps(sign, c.X), _mm256_mul_ps(_mm256_set1_ps(vp.GX), c.W)),
      lessEqual(_mm256_andnot_ps(sign, c.Y), _mm256_mul_ps(_mm256_set1_ps(vp.GY), c.W))));
  __m256i f = _mm256_or_si256(_mm256_or_si256(bit(less(c.X, negW), 1), bit(less(c.W, c.X), 2)),
    _mm256_or_si256(bit(less(c.Y, negW), 4), bit(less(c.W, c.Y), 8)));
  f = _mm256_or_si256(f, _mm256_or_si256(bit(less(c.Z, negW), 16), bit(less(c.W, c.Z), 32)));
  return _mm256_or_si256(
    f, _mm256_andnot_si256(_mm256_castps_si256(inside), _mm256_set1_epi32(Rasterizer::NeedsClip)));
}

/// projectVertex()'s window coordinate: (a/w · ½ + ½) · scale · 256.
PHONG_AVX2 inline __m256 window(__m256 a, __m256 invW, float scale)
{
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256 step = _mm256_set1_ps(static_cast<float>(1 << Rasterizer::SubPixelBits));
  return _mm256_mul_ps(
    _mm256_mul_ps(
      _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(a, invW), half), half), _mm256_set1_ps(scale)),
    step);
}

/// Round half away from zero (s + copysign(½, s), truncated), zero where !valid.
PHONG_AVX2 inline __m256 snap(__m256 s, __m256 valid)
{
  const __m256 r =
    _mm256_add_ps(s, _mm256_or_ps(_mm256_and_ps(s, _mm256_set1_ps(-0.0f)), _mm256_set1_ps(0.5f)));
  return _mm256_and_ps(_mm256_castsi256_ps(_mm256_cvttps_epi32(r)), valid);
}

/// projectVertex() of eight vertices, written as eight Screens.
PHONG_AVX2 inline void screens8(const Clip8& c, const Viewport& vp, Rasterizer::Screen* out)
{
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256 valid = _mm256_cmp_ps(c.W, _mm256_setzero_ps(), _CMP_GT_OS); // zero elsewhere
  const __m256 invW = _mm256_div_ps(_mm256_set1_ps(1.0f), c.W);
  const __m256 q[4] = { snap(window(c.X, invW, vp.W), valid), snap(window(c.Y, invW, vp.H), valid),
    _mm256_and_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(c.Z, invW), half), half), valid),
    _mm256_and_ps(invW, valid) };
  for (int h = 0; h < 2; ++h) // lanes → one Screen {X, Y, Z, InvW} each, four per half
  {
    __m128 s[4];
    for (int k = 0; k < 4; ++k)
    {
      s[k] = h ? _mm256_extractf128_ps(q[k], 1) : _mm256_castps256_ps128(q[k]);
    }
    _MM_TRANSPOSE4_PS(s[0], s[1], s[2], s[3]);
    for (int k = 0; k < 4; ++k)
    {
      std::memcpy(&out[4 * h + k], &s[k], sizeof(Rasterizer::Screen));
    }
  }
}
} // namespace

PHONG_AVX2 std::size_t projectRangeAVX2(const Vertices& v, std::size_t begin, std::size_t end,
  const Viewport& vp, Rasterizer::Screen* out, std::uint8_t* flags, std::uint8_t& any)
{
  __m256 m[4][4]; // m[column][row], broadcast
  for (int col = 0; col < 4; ++col)
  {
    for (int row = 0; row < 4; ++row)
    {
      m[col][row] = _mm256_set1_ps(v.ToClip[col][row]);
    }
  }
  __m256i anyLanes = _mm256_setzero_si256();
  std::size_t i = begin;
  for (; i + 8 <= end; i += 8)
  {
    const Clip8 c = loadClip8(v, i, m);
    const __m256i f = flags8(c, vp);
    anyLanes = _mm256_or_si256(anyLanes, f);
    const __m128i words =
      _mm_packs_epi32(_mm256_castsi256_si128(f), _mm256_extracti128_si256(f, 1));
    const long long packed = _mm_cvtsi128_si64(_mm_packus_epi16(words, _mm_setzero_si128()));
    std::memcpy(flags + i, &packed, 8);
    screens8(c, vp, out + i);
  }
  std::uint32_t lanes[8];
  std::memcpy(lanes, &anyLanes, sizeof(lanes));
  for (std::uint32_t l : lanes)
  {
    any = static_cast<std::uint8_t>(any | l);
  }
  return i;
}
} // namespace detail
} // namespace raster
} // namespace phong
#endif
