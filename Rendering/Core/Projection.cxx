// SPDX-License-Identifier: BSD-3-Clause
#include "Projection.h"

#include <cmath>
#include <cstring>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace phong
{
namespace raster
{
namespace detail
{
namespace
{
constexpr float Step = static_cast<float>(1 << Rasterizer::SubPixelBits);

/// Outcode against the view frustum (OpenGL clip space): a bit per plane the vertex is outside.
int outcode(const glm::vec4& c)
{
  return (c.x < -c.w) | (c.x > c.w) << 1 | (c.y < -c.w) << 2 | (c.y > c.w) << 3 |
    (c.z < -c.w) << 4 | (c.z > c.w) << 5;
}
} // namespace

Rasterizer::Screen projectVertex(const glm::vec4& c, const Viewport& vp)
{
  Rasterizer::Screen v;
  if (!(c.w > 0.0f))
  {
    v.X = v.Y = 0;
    v.Z = v.InvW = 0.0f;
    return v;
  }
  v.InvW = 1.0f / c.w;
  // Round half away from zero (std::lround's rule) without a branch or a library call.
  auto snap = [](float f) { return static_cast<std::int32_t>(f + std::copysign(0.5f, f)); };
  v.X = snap((c.x * v.InvW * 0.5f + 0.5f) * vp.W * Step);
  v.Y = snap((c.y * v.InvW * 0.5f + 0.5f) * vp.H * Step);
  v.Z = c.z * v.InvW * 0.5f + 0.5f;
  return v;
}

std::uint8_t vertexFlags(const glm::vec4& c, const Viewport& vp)
{
  // A finite w too: an overflowed vertex (w = ∞) would pass the band test with |x| = ∞.
  const bool clip = !(c.z >= -c.w && std::fabs(c.x) <= vp.GX * c.w &&
    std::fabs(c.y) <= vp.GY * c.w && c.w <= std::numeric_limits<float>::max());
  return static_cast<std::uint8_t>(outcode(c) | (clip ? Rasterizer::NeedsClip : 0));
}

std::uint8_t projectRangeScalar(const Vertices& v, std::size_t begin, std::size_t end,
  const Viewport& vp, Rasterizer::Screen* out, std::uint8_t* flags)
{
  std::uint8_t any = 0;
  for (std::size_t i = begin; i < end; ++i)
  {
    const glm::vec4 c = v[i];
    out[i] = projectVertex(c, vp);
    flags[i] = vertexFlags(c, vp);
    any |= flags[i];
  }
  return any;
}

#if defined(__SSE2__)
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PHONG_PROJECTION_AVX2 1
/// ProjectionAVX2.cxx: vertices [begin, i) eight at a time, OR-ing their flags into `any`;
/// returns i (the first vertex left).
std::size_t projectRangeAVX2(const Vertices& v, std::size_t begin, std::size_t end,
  const Viewport& vp, Rasterizer::Screen* out, std::uint8_t* flags, std::uint8_t& any);
#endif

std::uint8_t projectRange(const Vertices& v, std::size_t begin, std::size_t end, const Viewport& vp,
  Rasterizer::Screen* out, std::uint8_t* flags)
{
  std::uint8_t wide = 0;
  std::size_t i = begin;
#ifdef PHONG_PROJECTION_AVX2
  if (Rasterizer::UsesAVX2())
  {
    i = projectRangeAVX2(v, begin, end, vp, out, flags, wide);
  }
#endif
  // Lane k holds vertex i + k; each line below is the scalar code's operation on four lanes.
  const __m128 half = _mm_set1_ps(0.5f), one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps();
  const __m128 sign = _mm_set1_ps(-0.0f), scaleX = _mm_set1_ps(vp.W), scaleY = _mm_set1_ps(vp.H);
  const __m128 step = _mm_set1_ps(Step), gx = _mm_set1_ps(vp.GX), gy = _mm_set1_ps(vp.GY);
  const __m128 largest = _mm_set1_ps(std::numeric_limits<float>::max());
  __m128 m[4][4]; // m[column][row], broadcast
  for (int col = 0; col < 4; ++col)
  {
    for (int row = 0; row < 4; ++row)
    {
      m[col][row] = _mm_set1_ps(v.ToClip[col][row]);
    }
  }
  auto bit = [](__m128 mask, int b)
  { return _mm_and_si128(_mm_castps_si128(mask), _mm_set1_epi32(b)); };
  __m128i any = _mm_setzero_si128();
  for (; i + 4 <= end; i += 4)
  {
    __m128 c[4]; // x, y, z, w of the four vertices
    if (v.Clip)
    {
      for (int k = 0; k < 4; ++k)
      {
        c[k] = _mm_loadu_ps(&v.Clip[i + k].x);
      }
      _MM_TRANSPOSE4_PS(c[0], c[1], c[2], c[3]);
    }
    else
    {
      const glm::vec3* p = v.Points + i;
      const __m128 px = _mm_setr_ps(p[0].x, p[1].x, p[2].x, p[3].x);
      const __m128 py = _mm_setr_ps(p[0].y, p[1].y, p[2].y, p[3].y);
      const __m128 pz = _mm_setr_ps(p[0].z, p[1].z, p[2].z, p[3].z);
      for (int row = 0; row < 4; ++row) // glm: (m0·x + m1·y) + (m2·z + m3·1), and m3·1 = m3
      {
        c[row] = _mm_add_ps(_mm_add_ps(_mm_mul_ps(m[0][row], px), _mm_mul_ps(m[1][row], py)),
          _mm_add_ps(_mm_mul_ps(m[2][row], pz), m[3][row]));
      }
    }
    const __m128 x = c[0], y = c[1], z = c[2], w = c[3], negW = _mm_xor_ps(w, sign);

    // vertexFlags(): the outcode, and NeedsClip unless inside near plane and guard band.
    const __m128 inside = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(z, negW), _mm_cmple_ps(w, largest)),
      _mm_and_ps(_mm_cmple_ps(_mm_andnot_ps(sign, x), _mm_mul_ps(gx, w)),
        _mm_cmple_ps(_mm_andnot_ps(sign, y), _mm_mul_ps(gy, w))));
    __m128i f =
      _mm_or_si128(_mm_or_si128(bit(_mm_cmplt_ps(x, negW), 1), bit(_mm_cmpgt_ps(x, w), 2)),
        _mm_or_si128(bit(_mm_cmplt_ps(y, negW), 4), bit(_mm_cmpgt_ps(y, w), 8)));
    f = _mm_or_si128(f, _mm_or_si128(bit(_mm_cmplt_ps(z, negW), 16), bit(_mm_cmpgt_ps(z, w), 32)));
    f = _mm_or_si128(
      f, _mm_andnot_si128(_mm_castps_si128(inside), _mm_set1_epi32(Rasterizer::NeedsClip)));
    any = _mm_or_si128(any, f);
    const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(f, f), _mm_setzero_si128());
    const std::int32_t packed = _mm_cvtsi128_si32(bytes);
    std::memcpy(flags + i, &packed, 4);

    // projectVertex(): zero where !(w > 0).
    const __m128 valid = _mm_cmpgt_ps(w, zero);
    const __m128 invW = _mm_div_ps(one, w);
    auto snap = [&](__m128 s)
    {
      const __m128 r = _mm_add_ps(s, _mm_or_ps(_mm_and_ps(s, sign), half)); // s + copysign(½, s)
      return _mm_and_ps(_mm_castsi128_ps(_mm_cvttps_epi32(r)), valid);
    };
    __m128 q[4];
    q[0] = snap(_mm_mul_ps(
      _mm_mul_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(x, invW), half), half), scaleX), step));
    q[1] = snap(_mm_mul_ps(
      _mm_mul_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(y, invW), half), half), scaleY), step));
    q[2] = _mm_and_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(z, invW), half), half), valid);
    q[3] = _mm_and_ps(invW, valid);
    _MM_TRANSPOSE4_PS(q[0], q[1], q[2], q[3]); // lanes → one Screen {X, Y, Z, InvW} each
    for (int k = 0; k < 4; ++k)
    {
      std::memcpy(&out[i + k], &q[k], sizeof(Rasterizer::Screen));
    }
  }
  std::uint32_t lanes[4];
  std::memcpy(lanes, &any, sizeof(lanes));
  const std::uint8_t simd = static_cast<std::uint8_t>(lanes[0] | lanes[1] | lanes[2] | lanes[3]);
  return static_cast<std::uint8_t>(wide | simd | projectRangeScalar(v, i, end, vp, out, flags));
}
#else
std::uint8_t projectRange(const Vertices& v, std::size_t begin, std::size_t end, const Viewport& vp,
  Rasterizer::Screen* out, std::uint8_t* flags)
{
  return projectRangeScalar(v, begin, end, vp, out, flags);
}
#endif

} // namespace detail
} // namespace raster
} // namespace phong
