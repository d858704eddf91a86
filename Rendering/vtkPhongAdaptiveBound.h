// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongAdaptiveBound.h
 * \brief ADAPTIVE shading's decision: a conservative, derived bound on |Gouraud − Phong| over
 *        one triangle (private to PhongShading::Rendering, VTK-free, double).
 *
 * The derivation (docs/adaptive-shading.md has it at length):
 *
 * A fragment has perspective-correct weights w (on the 2-simplex). Phong evaluates
 * g(w) = f(N(w), X(w)) with N(w) = normalize(Σ w_i m_i) (m_i the vertex normals after the
 * normal matrix, not normalised) and X(w) = Σ w_i p_i; Gouraud evaluates the interpolant
 * G(w) = Σ w_i g(e_i) (its vertex colours are f(normalize(m_i), p_i) = g(e_i)). Colour is a sum
 * of terms (ambient, and per light a diffuse and a specular term per channel), so
 * |G − g| ≤ Σ_terms |G_t − g_t|, and each term gets the smaller of two valid bounds:
 *
 * 1. Range: G_t(w) is a convex combination of values of g_t and g_t(w) is a value, so
 *    |G_t − g_t| ≤ max g_t − min g_t over the triangle's attainable (N, X) set (an interval
 *    bound over the normal cone and the position ball). Valid for any term, kinks included.
 * 2. Second order: Taylor-expanding g_t from w to each vertex e_i,
 *    G_t(w) − g_t(w) = Σ w_i ∫(1−s) g_t''(s) ds along the segment w → e_i (Σ w_i (e_i − w) = 0
 *    removes the first order); on that segment |u'| ≤ (1 − w_i) Du and |X'| ≤ (1 − w_i) Dx, and
 *    sup |g''| is homogeneous of degree 2 in them, so |G_t − g_t| ≤ ½ Σ w_i (1 − w_i)² S ≤ (2/9) S
 *    with S = sup |g_t''| computed for |u'| ≤ Du, |X'| ≤ Dx (max of Σ w_i(1−w_i)² = 4/9). Valid
 * when g_t is C¹ with bounded second derivative on the triangle (max(x,0)^n with n ≥ 2 is). Along a
 * segment, u' = m_i − u(w) (|u'| ≤ Du, the vertex normals' diameter) and X' = p_i − X(w) (|X'| ≤
 * Dx, the longest edge); u'' = X'' = 0. sup |g''| comes from second-order interval arithmetic
 * ("jets": a value interval, a bound on |q'| and one on |q''|) through the equation: for N = u/|u|,
 * |N'| ≤ |u'|/|u| and |N''| ≤ (2/√3)|u'|²/|u|² with |u| ≥ min_i m_i·a over the cone (axis a); the
 * same for L and V (t = Q − X, |t| ≥ dist(Q, ball) ), and d = |t| with |d'| ≤ |X'|, |d''| ≤
 * |X'|²/d; dots |(a·b)'| ≤ |a'| + |b'|, |(a·b)''| ≤ |a''| + 2|a'||b'| + |b''| (unit vectors);
 *    products by Leibniz; φ(q) by |φ'(q)| |q''| + |φ''(q)| |q'|² with sup |φ'|, |φ''| over q's
 *    interval (x^n, 1/x, √x).
 *
 * Terms covered: the diffuse cosine (its normalisation included), the Phong lobe (R·V), the
 * Blinn lobe (N·H), positional lights (direction and distance attenuation), the local viewer,
 * spot cones (smooth inside; a cone wholly missing the triangle gives 0; an edge that can cross
 * the triangle leaves only the range bound, so in practice Phong), VTK's floors (1e-6 on the
 * headlight's diffuse, 1e-5 on R·V: the floor's kink is handled as max(x,0)^n plus a part
 * bounded by 1e-5^n; a crossing of the diffuse floor leaves the range bound), the sign gates
 * (N·L crossing 0 on the triangle: range bound). A small allowance for float rounding (the
 * image is computed in float) is added. Anything not established (a normal cone ≥ 90°, a
 * light or the eye inside the triangle's ball, negative attenuation, zero normals) → Phong.
 */
#ifndef vtkPhongAdaptiveBound_h
#define vtkPhongAdaptiveBound_h

#include "PhongLighting.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{
namespace pass
{
namespace adaptive
{
using dvec3 = glm::dvec3;
constexpr double Inf = std::numeric_limits<double>::infinity();

/// 0·∞ = 0 (a constant quantity stays constant through any function).
inline double mulSafe(double a, double b)
{
  return (a == 0.0 || b == 0.0) ? 0.0 : a * b;
}

/// A scalar along any admissible segment: value in [Lo, Hi], |q'| ≤ D1, |q''| ≤ D2.
struct Jet
{
  double Lo = 0, Hi = 0, D1 = 0, D2 = 0;
  double Mag() const { return std::max(std::abs(this->Lo), std::abs(this->Hi)); }
  double Range() const { return this->Hi - this->Lo; }
};

inline Jet constant(double v)
{
  return { v, v, 0, 0 };
}
inline Jet operator+(const Jet& a, const Jet& b)
{
  return { a.Lo + b.Lo, a.Hi + b.Hi, a.D1 + b.D1, a.D2 + b.D2 };
}
inline Jet scaled(const Jet& a, double k)
{
  const double x = k * a.Lo, y = k * a.Hi;
  return { std::min(x, y), std::max(x, y), std::abs(k) * a.D1, std::abs(k) * a.D2 };
}
inline Jet operator*(const Jet& a, const Jet& b)
{
  const double p[4] = { a.Lo * b.Lo, a.Lo * b.Hi, a.Hi * b.Lo, a.Hi * b.Hi };
  const double ma = a.Mag(), mb = b.Mag();
  return { *std::min_element(p, p + 4), *std::max_element(p, p + 4),
    mulSafe(a.D1, mb) + mulSafe(ma, b.D1),
    mulSafe(a.D2, mb) + 2 * mulSafe(a.D1, b.D1) + mulSafe(ma, b.D2) };
}
/// φ∘q with φ's value interval [lo, hi] and sup |φ'| = s1, sup |φ''| = s2 over q's interval.
inline Jet apply(const Jet& q, double lo, double hi, double s1, double s2)
{
  return { lo, hi, mulSafe(s1, q.D1), mulSafe(s1, q.D2) + mulSafe(s2, mulSafe(q.D1, q.D1)) };
}
/// x^e for x ≥ 0: whole exponents by repeated squaring (phong::Power), others by std::pow.
inline double powd(double x, double e)
{
  return phong::Power<double>(e)(x);
}

/// q^e for q ≥ 0 on its interval (Lo clamped at 0); *slope (optional) gets sup |φ'|.
inline Jet power(const Jet& q, double e, double* slope = nullptr)
{
  if (e == 0.0)
  {
    if (slope)
    {
      *slope = 0;
    }
    return constant(1.0);
  }
  const double lo = std::max(q.Lo, 0.0), hi = std::max(q.Hi, 0.0);
  double s1, s2, hiE;
  if (e >= 2)
  {
    const double h2 = powd(hi, e - 2); // one power; the others by products
    s2 = e * (e - 1) * h2;
    s1 = e * h2 * hi;
    hiE = h2 * hi * hi;
  }
  else
  {
    hiE = powd(hi, e);
    s1 = e >= 1 ? e * powd(hi, e - 1) : (lo > 0 ? e * powd(lo, e - 1) : Inf);
    s2 = e == 1 ? 0.0 : (lo > 0 ? std::abs(e * (e - 1)) * powd(lo, e - 2) : Inf);
  }
  if (slope)
  {
    *slope = s1;
  }
  return apply(q, powd(lo, e), hiE, s1, s2);
}
/// sup of x^a (1 − x²)^b over [lo, hi] ∩ [0, 1] (a, b ≥ 0, not both 0): the function rises to
/// its one maximum at x* = √(a/(a + 2b)) and falls after it.
inline double supPowTimesSine(double lo, double hi, double a, double b)
{
  lo = std::clamp(lo, 0.0, 1.0);
  hi = std::clamp(hi, 0.0, 1.0);
  const double x = std::clamp(std::sqrt(a / (a + 2 * b)), lo, hi);
  const double c = std::max(0.0, 1 - x * x); // (b is ½ or 1 here: no pow call)
  return powd(x, a) * (b == 0.5 ? std::sqrt(c) : b == 1.0 ? c : std::pow(c, b));
}

/// The lobe x^e (e ≥ 2) of x = A·B for two unit fields A, B turning at most at angular speed
/// `omega` together: |x'| = sin∠(A,B) |∠'| ≤ √(1 − x²) ω, so |(x^e)'| ≤ e ω sup x^{e−1}√(1 − x²)
/// and |(x^e)''| ≤ e(e − 1) ω² sup x^{e−2}(1 − x²) + e sup x^{e−1} |x''|. Near-sharp at the
/// highlight, where the generic rule pairs the largest |x'| with x^{e−2} = 1 (n times too
/// much). Tightens `lobe` (the generic power(x, e)) with these when they are smaller.
inline void tightenLobe(Jet& lobe, const Jet& x, double e, double omega)
{
  if (!(e >= 2) || !std::isfinite(omega))
  {
    return;
  }
  const double hi = std::clamp(x.Hi, 0.0, 1.0);
  const double d1 = e * omega * supPowTimesSine(x.Lo, x.Hi, e - 1, 0.5);
  const double d2 = e * (e - 1) * omega * omega * supPowTimesSine(x.Lo, x.Hi, e - 2, 1.0) +
    mulSafe(e * powd(hi, e - 1), x.D2);
  lobe.D1 = std::min(lobe.D1, d1);
  lobe.D2 = std::min(lobe.D2, d2);
}

inline Jet reciprocal(const Jet& q) // q.Lo > 0
{
  return apply(q, 1 / q.Hi, 1 / q.Lo, 1 / (q.Lo * q.Lo), 2 / (q.Lo * q.Lo * q.Lo));
}
inline Jet squareRoot(const Jet& q) // q.Lo > 0
{
  const double r = std::sqrt(q.Lo);
  return apply(q, r, std::sqrt(q.Hi), 0.5 / r, 0.25 / (q.Lo * r));
}
inline Jet clampedTo(Jet q, double lo, double hi)
{
  q.Lo = std::max(q.Lo, lo);
  q.Hi = std::min(q.Hi, hi);
  return q;
}

/// A unit-vector field: within the cone (Axis, half-angle with cosine Cos, sine Sin), with
/// |v'| ≤ D1 and |v''| ≤ D2.
struct Direction
{
  dvec3 Axis{ 0, 0, 1 };
  double Cos = 1, Sin = 0, D1 = 0, D2 = 0;
  /// For v = u/|u| with u linear along the segment: a bound on |r'/r| (r = |u|), which gives
  /// v'' = −|v'|² v − 2 (r'/r) v' its structure (see curvatureAlong). ∞: not known.
  double Radial = Inf;
  Direction flipped() const
  {
    return { -this->Axis, this->Cos, this->Sin, this->D1, this->D2, this->Radial };
  }
};

/// |v''·b| for a unit b with |v·b| ≤ maxDot: at most |v''| (D2), and for v = u/|u| with u'' = 0,
/// from v'' = −|v'|² v − 2 (r'/r) v', at most |v'|² maxDot + 2 |r'/r| |v'|. Near-sharp where the
/// second form is smaller: where |u| barely changes along the segment (a normal field whose
/// vertex normals have about one length), r'/r is of second order and v''·b ≈ −|v'|² (v·b).
inline double curvatureAlong(const Direction& v, double maxDot)
{
  return std::min(v.D2, mulSafe(v.D1 * v.D1, maxDot) + 2 * mulSafe(v.Radial, v.D1));
}

inline Direction fixedDirection(const dvec3& v)
{
  return { v, 1, 0, 0, 0 };
}

/// a·b: its interval from the cones' angles (cos(α ± (θa + θb)), no trigonometric calls).
inline Jet dot(const Direction& a, const Direction& b)
{
  const double ca = std::clamp(glm::dot(a.Axis, b.Axis), -1.0, 1.0),
               sa = std::sqrt(std::max(0.0, 1 - ca * ca));
  const double cs = a.Cos * b.Cos - a.Sin * b.Sin,
               ss = a.Sin * b.Cos + a.Cos * b.Sin; // spread θa + θb
  // spread ≥ π − α  ⇔  cos(spread) ≤ −cos α (both angles in [0, π]; spread < π since each < π/2).
  const double lo = cs <= -ca ? -1.0 : ca * cs - sa * ss;
  const double hiv = cs <= ca ? 1.0 : ca * cs + sa * ss;
  const double l = std::max(-1.0, lo), h = std::min(1.0, hiv);
  const double most = std::max(std::abs(l), std::abs(h));
  return { l, h, a.D1 + b.D1, curvatureAlong(a, most) + 2 * a.D1 * b.D1 + curvatureAlong(b, most) };
}

/// |N''| ≤ NormalizeCurvature·|u'|²/|u|² for N = u/|u| along a line u(s) (u'' = 0): from
/// u = rN, 0 = r''N + 2r'N' + rN'' with r' = N·u', r'' = r|N'|², N'' = −|N'|²N − 2(r'/r)N'; with
/// φ the angle between u' and N, |N''|² = (|u'|/r)⁴ sin²φ (1 + 3cos²φ), whose maximum over φ is
/// 4/3 (at sin²φ = 2/3).
constexpr double NormalizeCurvature = 1.1547005383792517; // 2/√3

/// The triangle as the bound sees it, in the lighting frame.
struct Patch
{
  Direction N; ///< the normal field
  dvec3 Centre{ 0 };
  double Radius = 0; ///< ball around Centre holding the triangle
  double Dx = 0;     ///< |X'| bound: the longest edge
};

/// From the three vertices' points and (transformed, unnormalised) normals; false when the
/// normals' cone is not established (a zero normal, a spread ≥ 90°).
inline bool makePatch(const dvec3 p[3], const dvec3 m[3], Patch& out)
{
  dvec3 unit[3], sum(0);
  for (int k = 0; k < 3; ++k)
  {
    const double len = glm::length(m[k]);
    if (!(len > 0) || !std::isfinite(len))
    {
      return false;
    }
    unit[k] = m[k] / len;
    sum += unit[k];
  }
  const double sl = glm::length(sum);
  if (!(sl > 1e-12))
  {
    return false;
  }
  const dvec3 axis = sum / sl;
  double cosT = 1, uMin = Inf;
  for (int k = 0; k < 3; ++k)
  {
    cosT = std::min(cosT, glm::dot(unit[k], axis));
    uMin = std::min(uMin, glm::dot(m[k], axis));
  }
  cosT -= 1e-12; // the cone's own rounding
  if (!(cosT > 0.0) || !(uMin > 0.0))
  {
    return false;
  }
  auto len2 = [](const dvec3& v) { return glm::dot(v, v); };
  const double du =
    std::sqrt(std::max({ len2(m[0] - m[1]), len2(m[1] - m[2]), len2(m[2] - m[0]) }));
  const double sigma = du / uMin;
  // r' = N·u' with u' = Σ_j w_j (m_i − m_j) and N in the cone (N = cos α a + sin α t, t ⟂ a,
  // α ≤ θ): |N·(m_i − m_j)| ≤ |a·(m_i − m_j)| + sin θ |m_i − m_j|, so |r'| ≤ (1 − w_i) ρ.
  const double sinT = std::sqrt(std::max(0.0, 1 - cosT * cosT));
  double along = 0;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = i + 1; j < 3; ++j)
    {
      along = std::max(along, std::abs(glm::dot(axis, m[i] - m[j])));
    }
  }
  const double rho = along + sinT * du;
  out.N = { axis, cosT, sinT, sigma, NormalizeCurvature * sigma * sigma, rho / uMin };
  out.Centre = (p[0] + p[1] + p[2]) / 3.0;
  out.Radius = std::sqrt(std::max(
                 { len2(p[0] - out.Centre), len2(p[1] - out.Centre), len2(p[2] - out.Centre) })) *
      (1 + 1e-12) +
    1e-300;
  out.Dx = std::sqrt(std::max({ len2(p[0] - p[1]), len2(p[1] - p[2]), len2(p[2] - p[0]) }));
  return true;
}

/// Towards a point Q from the triangle (unit direction and distance); false when Q can be in
/// the triangle's ball.
inline bool towards(const Patch& t, const dvec3& q, Direction& dir, Jet& dist)
{
  const dvec3 v = q - t.Centre;
  const double dc = glm::length(v);
  const double near = dc - t.Radius;
  if (!(near > 1e-9 * dc) || !(near > 0))
  {
    return false;
  }
  const double s = t.Radius / dc;
  const double k = t.Dx / near;
  dir = { v / dc, std::sqrt(std::max(0.0, 1 - s * s)), s, k, NormalizeCurvature * k * k, k };
  dist = { near, dc + t.Radius, t.Dx, t.Dx * t.Dx / near };
  return true;
}

/// How far float rounding of the lobe's argument (≤ 4e-6) can move x^n, given sup |φ'|: for
/// n < 1 at 0 (an infinite slope) x^n is concave, its largest increment (4e-6)^n.
inline double roundingOf(double slope, double n)
{
  return std::isfinite(slope) ? 4e-6 * slope : std::pow(4e-6, std::min(n, 1.0));
}

/// Per channel: the bound, accumulated over the terms.
struct Bound
{
  dvec3 Error{ 0 };
  /// One term coef·q (coef ≥ 0 per channel): min(range, 2/9 sup |q''|), plus a rounding
  /// allowance. (Along w → e_i the derivatives are at most (1 − w_i) times those the jets were
  /// given, Du and Dx, and q'' is homogeneous of degree 2 in them: the error is at most
  /// ½ Σ w_i (1 − w_i)² sup|q''| ≤ ½ · 4/9 · sup|q''|, the maximum being at the centroid.)
  void add(const dvec3& coef, const Jet& q, double extra = 0, double rounding = 0)
  {
    const double e = std::min(q.Range(), (2.0 / 9.0) * q.D2) + extra + rounding + 1e-5 * q.Mag();
    this->Error += glm::abs(coef) * (std::isnan(e) ? Inf : e);
  }
  /// One term coef·max(q, 0) with q smooth (|q'| ≤ D1, |q''| ≤ D2 along the segments), where q
  /// can cross 0 on the triangle (the diffuse gate at the terminator). With Δ_i = q_i − q(w):
  /// max(q_i, 0) ≤ max(q(w), 0) + max(Δ_i, 0), so G − g ≤ Σ w_i max(Δ_i, 0)
  /// = ½ (Σ w_i Δ_i + Σ w_i |Δ_i|) ≤ ½ ((2/9) D2 + (2/3) D1) (Σ w_i Δ_i is q's own interpolation
  /// error, |Δ_i| ≤ (1 − w_i) D1 and Σ w_i (1 − w_i) ≤ 2/3); and by convexity and the
  /// 1-Lipschitz max, G − g ≥ max(Σ w_i q_i, 0) − max(q(w), 0) ≥ −(2/9) D2. The range
  /// [0, max(q.Hi, 0)] bounds it too; the smaller is taken.
  void addKink(const dvec3& coef, const Jet& q)
  {
    const double range = std::max(q.Hi, 0.0);
    const double kink = std::max(q.D2 / 9 + q.D1 / 3, (2.0 / 9.0) * q.D2);
    const double e = std::min(range, kink) + 1e-5 * q.Mag();
    this->Error += glm::abs(coef) * (std::isnan(e) ? Inf : e);
  }
  double Max() const { return std::max({ this->Error.x, this->Error.y, this->Error.z }); }
};

/// Bounds |Gouraud − Phong| of one side's shading over a triangle.
struct Evaluator
{
  const phong::Scene<float>* Scene = nullptr;
  bool VTKCompatible = true;
  /// Stop as soon as the bound exceeds this (the caller draws the triangle per pixel then).
  double GiveUp = Inf;

  /// The bound for material m with the normal field t.N (flipped by the caller for a back side).
  double operator()(const phong::Material<float>& m, const Patch& t) const
  {
    const phong::Scene<float>& s = *this->Scene;
    const double n = m.SpecularPower;
    const dvec3 kdCd = dvec3(m.DiffuseColor) * double(m.Diffuse);
    const dvec3 ksCs = dvec3(m.SpecularColor) * double(m.Specular);
    const bool spec = m.Specular != 0.f;
    Bound b;
    if (this->VTKCompatible && phong::usesVTKHeadlight(s))
    {
      const dvec3 ip(s.Lights[0].Color);
      const Jet nz = dot(t.N, fixedDirection(dvec3(s.Eye.Direction)));
      constexpr double floorD = 1e-6;
      Jet df;
      if (nz.Lo > floorD + 1e-5)
      {
        df = nz;
      }
      else if (nz.Hi < floorD - 1e-5)
      {
        df = constant(floorD);
      }
      else
      {
        df = { floorD, std::max(floorD, nz.Hi), Inf, Inf }; // the floor's kink (for the lobe)
      }
      if (std::isfinite(df.D1) || !std::isfinite(nz.D1))
      {
        b.add(ip * kdCd, df);
      }
      else // max(N·z, floor) = floor + max(N·z − floor, 0): a kink
      {
        b.addKink(ip * kdCd, constant(-floorD) + nz);
      }
      if (spec)
      {
        double slope = 0;
        Jet sf = power(df, n, &slope);
        if (df.D1 == nz.D1) // (not the floor): the lobe of N·z, both unit
        {
          tightenLobe(sf, df, n, t.N.D1);
        }
        b.add(ip * ksCs, sf, 0, roundingOf(slope, n));
      }
      return b.Max();
    }
    Direction v;
    Jet eyeDist;
    const bool local = this->VTKCompatible || s.Eye.Local;
    if (spec)
    {
      if (local)
      {
        if (!towards(t, dvec3(s.Eye.Position), v, eyeDist))
        {
          return Inf;
        }
      }
      else
      {
        v = fixedDirection(dvec3(s.Eye.Direction));
      }
    }
    // What does not depend on the light, once: N·V and VTK's floor of the lobe, 1e-5^n.
    const Jet nv = spec ? dot(t.N, v) : Jet{};
    const double floorPow = this->VTKCompatible ? powd(1e-5, n) : 0.0;
    for (std::size_t i = 0; i < s.NumberOfLights; ++i)
    {
      const phong::Light<float>& light = s.Lights[i];
      const dvec3 ip(light.Color);
      Direction l;
      Jet att = constant(1.0);
      if (!light.Positional)
      {
        l = fixedDirection(-dvec3(light.Direction));
      }
      else
      {
        Jet d;
        if (!towards(t, dvec3(light.Position), l, d))
        {
          return Inf;
        }
        const dvec3 a(light.Attenuation);
        if (a.x < 0 || a.y < 0 || a.z < 0)
        {
          return Inf;
        }
        const Jet q = constant(a.x) + scaled(d, a.y) + scaled(d * d, a.z);
        if (!(q.Lo > 0))
        {
          return Inf;
        }
        att = reciprocal(q);
        if (light.ConeAngle < 90.f)
        {
          const float cosCone = std::cos(light.ConeAngle * 3.14159265358979323846f / 180.f);
          const Jet cd = dot(l.flipped(), fixedDirection(dvec3(light.Direction)));
          if (cd.Hi < double(cosCone) - 1e-5)
          {
            continue; // the cone misses the triangle's ball: 0 everywhere
          }
          const Jet spot = power(clampedTo(cd, 0.0, 1.0), light.Exponent);
          if (cd.Lo > double(cosCone) + 1e-5)
          {
            att = att * spot;
          }
          else // the cone's edge can cross the triangle: range only
          {
            att = { 0.0, att.Hi * spot.Hi, Inf, Inf };
          }
        }
      }
      const Jet nl = dot(t.N, l);
      if (nl.Hi < -1e-5)
      {
        continue; // unlit on the whole triangle (both equations gate on N·L > 0)
      }
      Jet lobe = constant(0.0);
      double lobeExtra = 0, lobeRounding = 0;
      if (spec)
      {
        Jet x;
        double omega; // angular speed of the lobe's two unit vectors (R and V, or N and H)
        if (this->VTKCompatible || s.Model == phong::SpecularModel::Phong)
        {
          x = clampedTo(scaled(nl * nv, 2.0) + scaled(dot(l, v), -1.0), -1.0, 1.0); // R·V
          omega = 2 * t.N.D1 + l.D1 + v.D1; // |R'| ≤ 2|N'| + |L'| (a reflection about N)
        }
        else
        {
          const Jet h2 = constant(2.0) + scaled(dot(l, v), 2.0); // |L + V|²
          if (!(h2.Lo > 1e-12))
          {
            return Inf;
          }
          x = clampedTo((nl + nv) * reciprocal(squareRoot(h2)), -1.0, 1.0); // N·H
          omega = t.N.D1 + (l.D1 + v.D1) / std::sqrt(h2.Lo); // |H'| ≤ |(L + V)'| / |L + V|
        }
        const double floorS = this->VTKCompatible ? 1e-5 : 0.0;
        double slope =
          0; // sup of the lobe's slope: float rounding of x (≤ 4e-6) moves it by that much
        if (x.Hi <= floorS)
        {
          lobe = constant(this->VTKCompatible ? floorPow : (n == 0 ? 1.0 : 0.0));
          power(constant(std::max(x.Hi, 0.0) + 1e-5), n, &slope);
        }
        else if (x.Lo > floorS || n == 0)
        {
          lobe = power(x, n, &slope);
          tightenLobe(lobe, x, n, omega);
        }
        else if (n >= 2) // max(x,0)^n is C¹ with bounded x''; VTK's floor adds ≤ 1e-5^n
        {
          lobe = power(clampedTo(x, 0.0, 1.0), n, &slope);
          tightenLobe(lobe, x, n, omega);
          lobe.Lo = 0;
          lobeExtra = this->VTKCompatible ? 2 * floorPow : 0.0;
        }
        else
        {
          lobe = power(clampedTo(x, 0.0, 1.0), n, &slope);
          lobe.Lo = 0, lobe.D2 = Inf;
        }
        lobeRounding = roundingOf(slope, n);
      }
      Jet diffuse = att * nl, specular = att * lobe;
      const bool crosses = !(nl.Lo > 1e-5); // N·L can cross 0 on the triangle (the gates)
      if (crosses)                          // the specular gate is a step there: range only
      {
        specular = { 0.0, std::max(0.0, specular.Hi), Inf, Inf };
      }
      if (crosses) // the diffuse max(att·N·L, 0) a kink (att > 0)
      {
        b.addKink(ip * kdCd, diffuse);
      }
      else
      {
        b.add(ip * kdCd, diffuse);
      }
      if (spec)
      {
        b.add(ip * ksCs, specular, att.Hi * lobeExtra, att.Hi * lobeRounding);
      }
      if (b.Max() > this->GiveUp)
      {
        return Inf;
      }
    }
    return b.Max();
  }
};

} // namespace adaptive
} // namespace pass
} // namespace phong

#endif
