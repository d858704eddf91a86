// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file Lanes.h
 * \brief Four floats at once, as a scalar type of the lighting equation: with T = Float4 the
 *        templates of PhongLighting.h shade four points per call, each lane with exactly the
 *        operations (and so the bits) of T = float. SSE2 where the compiler targets it, else a
 *        loop over the lanes.
 *
 * The equation's branches on values are written with select(), which is `c ? a : b` for
 * scalars and a lane-wise blend here; IEEE +, −, ×, ÷ and sqrt round the same in SSE2 lanes as
 * in scalar code (no FMA contraction: the project does not build with -ffast-math or -mfma).
 */
#pragma once

#include <glm/vec3.hpp>

#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#define PHONG_LANES_SSE2 1
#endif

namespace phong
{

/// A lane-wise condition of Float4 comparisons.
struct Mask4
{
#ifdef PHONG_LANES_SSE2
  __m128 V;
  int bits() const
  {
    return _mm_movemask_ps(this->V);
  } ///< bit k: lane k is true
#else
  bool B[4];
  int bits() const
  {
    return this->B[0] | this->B[1] << 1 | this->B[2] << 2 | this->B[3] << 3;
  }
#endif
};

struct Float4
{
#ifdef PHONG_LANES_SSE2
  __m128 V;
  Float4() = default;
  explicit Float4(__m128 v)
    : V(v)
  {
  }
  Float4(float f) // NOLINT: a scalar constant broadcasts, as T(1e-6) does for float
    : V(_mm_set1_ps(f))
  {
  }
  /// Lanes 0…3 from four scalars, in registers (no round trip through memory).
  Float4(float a, float b, float c, float d)
    : V(_mm_setr_ps(a, b, c, d))
  {
  }
  static Float4 load(const float* p)
  {
    return Float4(_mm_loadu_ps(p));
  }
  void store(float* p) const
  {
    _mm_storeu_ps(p, this->V);
  }
#else
  Float4(float a, float b, float c, float d)
    : V{ a, b, c, d }
  {
  }
  float V[4];
  Float4() = default;
  Float4(float f) // NOLINT
    : V{ f, f, f, f }
  {
  }
  static Float4 load(const float* p)
  {
    Float4 r;
    for (int k = 0; k < 4; ++k)
    {
      r.V[k] = p[k];
    }
    return r;
  }
  void store(float* p) const
  {
    for (int k = 0; k < 4; ++k)
    {
      p[k] = this->V[k];
    }
  }
#endif
  Float4(double d) // NOLINT: as static_cast<float>(d) would give for float
    : Float4(static_cast<float>(d))
  {
  }
  Float4(int i) // NOLINT
    : Float4(static_cast<float>(i))
  {
  }
  float operator[](int k) const
  {
    float v[4];
    this->store(v);
    return v[k];
  }
};

#ifdef PHONG_LANES_SSE2
inline Float4 operator+(Float4 a, Float4 b)
{
  return Float4(_mm_add_ps(a.V, b.V));
}
inline Float4 operator-(Float4 a, Float4 b)
{
  return Float4(_mm_sub_ps(a.V, b.V));
}
inline Float4 operator*(Float4 a, Float4 b)
{
  return Float4(_mm_mul_ps(a.V, b.V));
}
inline Float4 operator/(Float4 a, Float4 b)
{
  return Float4(_mm_div_ps(a.V, b.V));
}
inline Float4 operator-(Float4 a)
{
  return Float4(_mm_xor_ps(a.V, _mm_set1_ps(-0.0f)));
}
inline Mask4 operator<(Float4 a, Float4 b)
{
  return { _mm_cmplt_ps(a.V, b.V) };
}
inline Mask4 operator>(Float4 a, Float4 b)
{
  return { _mm_cmpgt_ps(a.V, b.V) };
}
inline Mask4 operator<=(Float4 a, Float4 b)
{
  return { _mm_cmple_ps(a.V, b.V) };
}
inline Mask4 operator>=(Float4 a, Float4 b)
{
  return { _mm_cmpge_ps(a.V, b.V) };
}
inline Mask4 operator&&(Mask4 a, Mask4 b)
{
  return { _mm_and_ps(a.V, b.V) };
}
inline Mask4 operator!(Mask4 a)
{
  return { _mm_xor_ps(a.V, _mm_castsi128_ps(_mm_set1_epi32(-1))) };
}
/// m ? a : b in each lane.
inline Float4 select(Mask4 m, Float4 a, Float4 b)
{
  return Float4(_mm_or_ps(_mm_and_ps(m.V, a.V), _mm_andnot_ps(m.V, b.V)));
}
inline Float4 sqrt(Float4 a)
{
  return Float4(_mm_sqrt_ps(a.V));
}
/// A mask from per-lane booleans.
inline Mask4 maskOf(bool b0, bool b1, bool b2, bool b3)
{
  return { _mm_castsi128_ps(_mm_setr_epi32(-int(b0), -int(b1), -int(b2), -int(b3))) };
}
#else
namespace detail
{
template <typename F>
inline Float4 lanewise(F f)
{
  Float4 r;
  for (int k = 0; k < 4; ++k)
  {
    r.V[k] = f(k);
  }
  return r;
}
template <typename F>
inline Mask4 maskwise(F f)
{
  Mask4 m;
  for (int k = 0; k < 4; ++k)
  {
    m.B[k] = f(k);
  }
  return m;
}
} // namespace detail
inline Float4 operator+(Float4 a, Float4 b)
{
  return detail::lanewise([&](int k) { return a.V[k] + b.V[k]; });
}
inline Float4 operator-(Float4 a, Float4 b)
{
  return detail::lanewise([&](int k) { return a.V[k] - b.V[k]; });
}
inline Float4 operator*(Float4 a, Float4 b)
{
  return detail::lanewise([&](int k) { return a.V[k] * b.V[k]; });
}
inline Float4 operator/(Float4 a, Float4 b)
{
  return detail::lanewise([&](int k) { return a.V[k] / b.V[k]; });
}
inline Float4 operator-(Float4 a)
{
  return detail::lanewise([&](int k) { return -a.V[k]; });
}
inline Mask4 operator<(Float4 a, Float4 b)
{
  return detail::maskwise([&](int k) { return a.V[k] < b.V[k]; });
}
inline Mask4 operator>(Float4 a, Float4 b)
{
  return detail::maskwise([&](int k) { return a.V[k] > b.V[k]; });
}
inline Mask4 operator<=(Float4 a, Float4 b)
{
  return detail::maskwise([&](int k) { return a.V[k] <= b.V[k]; });
}
inline Mask4 operator>=(Float4 a, Float4 b)
{
  return detail::maskwise([&](int k) { return a.V[k] >= b.V[k]; });
}
inline Mask4 operator&&(Mask4 a, Mask4 b)
{
  return detail::maskwise([&](int k) { return a.B[k] && b.B[k]; });
}
inline Mask4 operator!(Mask4 a)
{
  return detail::maskwise([&](int k) { return !a.B[k]; });
}
inline Float4 select(Mask4 m, Float4 a, Float4 b)
{
  return detail::lanewise([&](int k) { return m.B[k] ? a.V[k] : b.V[k]; });
}
inline Float4 sqrt(Float4 a)
{
  return detail::lanewise([&](int k) { return std::sqrt(a.V[k]); });
}
inline Mask4 maskOf(bool b0, bool b1, bool b2, bool b3)
{
  return { { b0, b1, b2, b3 } };
}
#endif
inline Float4& operator+=(Float4& a, Float4 b)
{
  return a = a + b;
}
inline Float4& operator-=(Float4& a, Float4 b)
{
  return a = a - b;
}
inline Float4& operator*=(Float4& a, Float4 b)
{
  return a = a * b;
}
inline Float4& operator/=(Float4& a, Float4 b)
{
  return a = a / b;
}
/// std::pow in each lane (non-whole exponents only: Power squares whole ones).
inline Float4 pow(Float4 x, Float4 n)
{
  float a[4], b[4];
  x.store(a);
  n.store(b);
  for (int k = 0; k < 4; ++k)
  {
    a[k] = std::pow(a[k], b[k]);
  }
  return Float4::load(a);
}

/// c ? a : b, for a scalar condition (float, double, their glm vectors).
template <typename T>
inline T select(bool c, const T& a, const T& b)
{
  return c ? a : b;
}
/// m ? a : b in each lane, component by component.
template <glm::qualifier Q>
inline glm::vec<3, Float4, Q> select(
  Mask4 m, const glm::vec<3, Float4, Q>& a, const glm::vec<3, Float4, Q>& b)
{
  return { select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z) };
}

} // namespace phong

/// Float4 is an IEEE float per lane: glm's geometric functions accept it.
namespace std
{
template <>
struct numeric_limits<phong::Float4> : numeric_limits<float>
{
};
} // namespace std
