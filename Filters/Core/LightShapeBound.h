// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file LightShapeBound.h
 * \brief Leaving out what the scene does not need: where a shaped light (LightShapes.h) may be
 *        evaluated as a point light, by a derived bound of |shape − point|. Plain C++17 + GLM
 *        (no VTK); docs/light-shape-bound.md derives every constant below.
 *
 * Both factors are integrals over the emitting surface of one integrand H (per unit Ip):
 *
 *   shape = (1/A) ∫_source g(ω(y)) cosθ_e(y) / |y − p|² dA,     point = the same at y = c,
 *
 * g the equation's term as a function of the direction ω = (y − p)/|y − p| (diffuse max(N·ω,0),
 * specular [N·ω > 0]·lobe(ω)), c the light's Position. Both sources are centrally symmetric
 * about c, so the first-order Taylor term of H about c integrates to zero and
 *
 *   |shape − point| ≤ ½ sup|H''| · (1/A)∫|y − c|² dA       (g C¹, g' Lipschitz: order 2),
 *   |shape − point| ≤ sup|H'| · (1/A)∫|y − c| dA           (g Lipschitz: order 1),
 *   |shape − point| ≤ max(shape, point) ≤ sup H             (g bounded: order 0),
 *
 * whichever is smallest of those that apply. The sphere is taken as a solid-angle integral over
 * its cap instead (with the cap's excess Le·Ω − Ip/d² = Ip·tan²(α/2)/d² kept exactly); Lambert's
 * term over a sphere wholly above the horizon is exactly the point light (bound 0). H'' and H'
 * come from three constants of g on the source's directions (sup g, the sup of its gradient and
 * of its second derivative along great circles), bounded for every unit view vector (Blinn: every
 * one with N·V ≥ 0) and, without a normal, every unit normal.
 *
 * Cost: square roots and a few exp/log1p/asin calls, no quadrature: about 30 ns for a
 * sphere and 100 ns for a rectangle per light and element at -O2, against 10 ns for the point
 * and 20 µs for shapeFactors() (docs §7). Tested in TestLightShapeBound.cxx.
 */
#pragma once

#include "LightShapes.h" // ShapeFactors, ShapeStatus, checkShape, pointFactors, kPi

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{

/// A bound, per unit Ip, of |shapeFactors − shapePointFactors| for each factor.
template <typename T>
struct ShapePointBound
{
  T Diffuse = 0;
  T Specular = 0;
};

/// The point approximation of a shaped light, what the shape tends to as it shrinks: the
/// inverse-square point light at Position (no cone), and for the rectangle the same times its
/// emitter cosine max(n_e·(p − Position)/|p − Position|, 0), n_e = normalize(u × v). Per unit
/// Ip, as shapeFactors(); the same statuses for the same inputs.
template <typename T>
inline ShapeFactors<T> shapePointFactors(const LightShape<T>& shape, const Vec3<T>& lightPosition,
  const Vec3<T>& p, const Vec3<T>& n, const Vec3<T>& v, SpecularModel model, T shininess,
  bool specular)
{
  ShapeFactors<T> f;
  f.Status = shapeInputStatus(shape, lightPosition, p, n, v, shininess);
  if (f.Status != ShapeStatus::Ok)
  {
    return f;
  }
  const Vec3<T> c = lightPosition - p;
  f = pointFactors(c, n, v, model, shininess, specular);
  if (shape.Kind == LightShapeKind::Rectangle)
  {
    const Vec3<T> ne = glm::normalize(glm::cross(shape.AxisU, shape.AxisV));
    const T d = glm::length(c);
    const T cosE = d > T(0) ? std::max(-glm::dot(ne, c) / d, T(0)) : T(0); // emitting side only
    f.Diffuse *= cosE;
    f.Specular *= cosE;
  }
  return f;
}

/// The bound's parts, by the steps of docs/light-shape-bound.md.
namespace pointbound
{

// ---------------------------------------------------------------------------------------------
// The integrand's constants on the source's directions (docs/light-shape-bound.md, §3).

/// How smooth g is on the set D of directions from the region to the source, and its sizes
/// there: Order 2 (C¹ with g' Lipschitz), 1 (Lipschitz) or 0 (bounded);
/// G0 = sup g, L1 = sup |∇g| (geodesic), K2 = sup |(g∘γ)''| over unit-speed great circles γ.
/// G0 = 0: g vanishes on D (the source below every horizon), and so do both factors.
template <typename T>
struct Smoothness
{
  int Order = 0;
  T G0 = 1, L1 = 0, K2 = 0;
};

/// The elevations e_lo ≤ e_hi (in [−π/2, π/2]) between which every direction of D lies above
/// the horizon of every normal considered, as the sines and cosine the bounds use.
template <typename T>
struct Elevation
{
  T SinLow = -1, CosLow = 0; ///< sin e_lo, cos e_lo
  T SinHigh = 1;             ///< sin e_hi
};

/// An angle in [0, π] by its cosine and sine (sine ≥ 0): sums and differences without
/// trigonometric calls.
template <typename T>
struct Angle
{
  T Cos = 1, Sin = 0;
};

/// The angle β = asin(s) ∈ [0, π/2] for 0 ≤ s < 1, and π for s ≥ 1 (a cone holding everything).
template <typename T>
inline Angle<T> angleOfSine(T s)
{
  return s < T(1) ? Angle<T>{ std::sqrt((T(1) - s) * (T(1) + s)), s } : Angle<T>{ T(-1), T(0) };
}

/// min(a + b, π): a + b ≥ π ⟺ b ≥ π − a ⟺ cos b ≤ −cos a (cos decreases on [0, π]).
template <typename T>
inline Angle<T> addClamped(const Angle<T>& a, const Angle<T>& b)
{
  return b.Cos <= -a.Cos ? Angle<T>{ T(-1), T(0) }
                         : Angle<T>{ a.Cos * b.Cos - a.Sin * b.Sin, a.Sin * b.Cos + a.Cos * b.Sin };
}

/// max(a − b, 0): b ≥ a ⟺ cos b ≤ cos a.
template <typename T>
inline Angle<T> subtractClamped(const Angle<T>& a, const Angle<T>& b)
{
  return b.Cos <= a.Cos ? Angle<T>{ T(1), T(0) }
                        : Angle<T>{ a.Cos * b.Cos + a.Sin * b.Sin, a.Sin * b.Cos - a.Cos * b.Sin };
}

/// D lies in the cone of half-angle `spread` about the unit vector w; the normals in the cone of
/// half-angle `kappa` about `axis` (none: every unit normal). Angles to the normal then lie in
/// [ψ − spread − κ, ψ + spread + κ] ∩ [0, π], ψ the angle between axis and w; e = π/2 − angle.
template <typename T>
inline Elevation<T> coneElevation(
  const Vec3<T>& w, const Angle<T>& spread, const Vec3<T>* axis, const Angle<T>& kappa)
{
  Elevation<T> e;
  if (axis == nullptr)
  {
    return e;
  }
  const Angle<T> psi{ glm::dot(*axis, w), glm::length(glm::cross(*axis, w)) };
  const Angle<T> sigma = addClamped(spread, kappa);
  const Angle<T> widest = addClamped(psi, sigma);
  e.SinLow = widest.Cos;
  e.CosLow = widest.Sin;
  e.SinHigh = subtractClamped(psi, sigma).Cos;
  return e;
}

/// Lambert's max(N·ω, 0): N·ω itself above the horizon (its great-circle second derivative is
/// −N·ω, its gradient sin ψ), 1-Lipschitz across it, zero below.
template <typename T>
inline Smoothness<T> lambertSmoothness(const Elevation<T>& e)
{
  Smoothness<T> s;
  s.G0 = std::max(e.SinHigh, T(0));
  s.Order = e.SinLow > T(0) ? 2 : 1;
  s.L1 = e.SinLow > T(0) ? e.CosLow : T(1);
  s.K2 = s.G0;
  return s;
}

/// Lambert's bound over a set of normals some of which cut D with their horizon: each normal
/// either sees D wholly above (order 2, G0 ≤ sin e_hi) or wholly below (nothing) or cuts it, and
/// then D lies within 2·spread of that horizon (order 1 with G0 ≤ sin 2·spread): the larger of
/// the two bounds holds for every normal (docs §3.1). `orderBound` maps a Smoothness to a bound.
template <typename T, typename F>
inline T lambertBound(const Elevation<T>& e, const Angle<T>& spread, const F& orderBound)
{
  const Smoothness<T> s = lambertSmoothness(e);
  if (s.Order == 2 || !(s.G0 > T(0)))
  {
    return orderBound(s);
  }
  Smoothness<T> cut = s, above = s;
  const bool narrow = spread.Cos > spread.Sin; // β < π/4: sin 2β = 2 sin β cos β
  cut.G0 = narrow ? std::min(s.G0, T(2) * spread.Sin * spread.Cos) : s.G0;
  above.Order = 2;
  return std::max(orderBound(cut), orderBound(above));
}

/// sup over θ of |d/dθ cos^n θ| = √n (1 − 1/n)^((n−1)/2) for n ≥ 1 (at tan²θ = 1/(n − 1)).
template <typename T>
inline T lobeSlope(T n)
{
  return n > T(1) ? std::sqrt(n) * std::exp(T(0.5) * (n - T(1)) * std::log1p(T(-1) / n)) : T(1);
}

/// The specular lobe times [N·ω > 0], for every view vector (Blinn: every one with N·V ≥ 0).
/// Straddling the horizon it jumps (order 0). Above it: Phong's max(ω·R_V, 0)^n about any axis
/// has sup |g''| = n for n ≥ 2 (docs §3.2); Blinn's (N·H)^n, H = (ω + V)/ρ, ρ = |ω + V| ≥
/// 2 sin(e/2) for the lowest elevation e, has |g'| ≤ slope/ρ and |g''| ≤ n/ρ²·(max(1,
/// 2(1 − 1/n)^(n/2)) + 2·slope/n) (§3.3). Lipschitz only for 1 ≤ n < 2, Hölder below 1.
template <typename T>
inline Smoothness<T> lobeSmoothness(const Elevation<T>& e, SpecularModel model, T n)
{
  Smoothness<T> s;
  if (!(e.SinHigh > T(0)))
  {
    s.G0 = 0;
    return s;
  }
  if (!(e.SinLow > T(0)) || (n > T(0) && n < T(1)))
  {
    return s; // order 0, G0 = 1
  }
  if (n == T(0))
  {
    s.Order = 2; // the lobe is 1: only the solid angle and the emitter's weight vary
    return s;
  }
  const T slope = lobeSlope(n);
  s.Order = n >= T(2) ? 2 : 1;
  if (model == SpecularModel::Phong)
  {
    s.L1 = slope;
    s.K2 = n;
    return s;
  }
  const T rho = std::sqrt(T(2)) * e.SinLow / std::sqrt(T(1) + e.CosLow); // 2 sin(e_lo/2)
  const T radial = std::max(T(1), T(2) * std::exp(T(0.5) * n * std::log1p(T(-1) / n)));
  s.L1 = slope / rho;
  s.K2 = n / (rho * rho) * (radial + T(2) * slope / n);
  return s;
}

// ---------------------------------------------------------------------------------------------
// The sphere: a solid-angle integral over the cap of half-angle α (sin α = r/d) about ĉ.

/// |shape − point| for a cap seen at distance d (docs §4): with ε = g(ĉ)·tan²(α/2)/d² the cap's
/// excess over the point's solid angle, order 2: K2·α⁴/(4r²) + ε, order 1: L1·2α³/(3r²) + ε,
/// order 0: G0·2/(d²(1 + cos α)). α⁴/r² is written α²(α/sin α)²/d² so that r → 0 is exact.
template <typename T>
inline T sphereOrderBound(const Smoothness<T>& s, T sinAlpha, T d)
{
  if (!(s.G0 > T(0)))
  {
    return T(0);
  }
  const T cosAlpha = std::sqrt((T(1) - sinAlpha) * (T(1) + sinAlpha));
  const T alpha = std::asin(sinAlpha);
  const T ratio = sinAlpha > T(0) ? alpha / sinAlpha : T(1); // ≤ π/2
  const T invD2 = T(1) / (d * d);
  const T tanHalf = sinAlpha / (T(1) + cosAlpha);
  const T excess = s.G0 * tanHalf * tanHalf * invD2;
  T bound = s.G0 * T(2) / (T(1) + cosAlpha) * invD2;
  if (s.Order >= 1)
  {
    bound = std::min(bound, s.L1 * (T(2) / T(3)) * alpha * ratio * ratio * invD2 + excess);
  }
  if (s.Order >= 2)
  {
    bound = std::min(bound, s.K2 * T(0.25) * alpha * alpha * ratio * ratio * invD2 + excess);
  }
  return bound;
}

template <typename T>
inline ShapePointBound<T> sphereBound(T r, const Vec3<T>& c, T reach, const Vec3<T>* axis,
  const Angle<T>& kappa, SpecularModel model, T shininess, bool specular)
{
  ShapePointBound<T> b;
  const T d = glm::length(c), dmin = d - reach;
  if (!(dmin > r))
  {
    const T inf = std::numeric_limits<T>::infinity();
    return { inf, specular ? inf : T(0) }; // the region touches (or holds) the sphere
  }
  // Every direction from the ball of radius reach about p to the sphere lies within
  // asin((r + reach)/d) of ĉ; from each point q the cap is α_q ≤ asin(r/dmin).
  const Angle<T> spread = angleOfSine((r + reach) / d);
  const Elevation<T> e = coneElevation(c / d, spread, axis, kappa);
  // Wholly above the horizon, Lambert's term over a sphere is the point light exactly (§4.1).
  b.Diffuse = lambertBound(e, spread,
    [&](const Smoothness<T>& s)
    { return s.Order == 2 ? T(0) : sphereOrderBound(s, r / dmin, dmin); });
  if (specular)
  {
    b.Specular = sphereOrderBound(lobeSmoothness(e, model, shininess), r / dmin, dmin);
  }
  return b;
}

// ---------------------------------------------------------------------------------------------
// The rectangle: a surface integral of H(x) = g(x̂)·h/|x|³ over the parallelogram (h the
// distance to its plane), against H(c).

/// What the rectangle's bounds need of the geometry (docs §5), over every shaded point q of the
/// region: Rho ≤ |x| (the nearest distance to the source), Cos ≥ h/|x| (sup of the emitter
/// cosine), Sin ≥ sin θ_e (the in-plane part of x̂, which bounds |x̂·e| for in-plane e),
/// Moment = (1/A)∫|y − c|² dA = (|u|² + |v|²)/3; and what the three orders multiply their
/// brackets by: Weight0 = sup h/|x|³ = Cos/Rho², Weight1 = Weight0/Rho·√Moment,
/// Weight2 = ½·Weight0/Rho²·Moment.
template <typename T>
struct RectangleView
{
  T Rho = 0, Cos = 1, Sin = 1, CosMin = 0, Moment = 0; ///< CosMin = √(1 − Sin²)
  T Weight0 = 0, Weight1 = 0, Weight2 = 0;
};

/// The in-plane distance from the point e (relative to the centre, in the plane) to the
/// parallelogram ±u ±v: 0 inside, else the nearest of its four edges.
template <typename T>
inline T parallelogramDistance(const Vec3<T>& e, const Vec3<T>& u, const Vec3<T>& v)
{
  const T uu = glm::dot(u, u), vv = glm::dot(v, v), uv = glm::dot(u, v);
  const T eu = glm::dot(e, u), ev = glm::dot(e, v), det = uu * vv - uv * uv;
  const T s = (eu * vv - ev * uv) / det, t = (ev * uu - eu * uv) / det;
  if (std::fabs(s) <= T(1) && std::fabs(t) <= T(1))
  {
    return T(0);
  }
  auto segment = [&e](const Vec3<T>& centre, const Vec3<T>& half, T halfSquared)
  {
    const Vec3<T> x = e - centre;
    const T tau = std::min(T(1), std::max(T(-1), glm::dot(x, half) / halfSquared));
    const Vec3<T> off = x - tau * half;
    return glm::dot(off, off);
  };
  return std::sqrt(std::min(std::min(segment(u, v, vv), segment(-u, v, vv)),
    std::min(segment(v, u, uu), segment(-v, u, uu))));
}

/// max of a + b·cos t + c·sin t (c ≥ 0) over cos t ∈ [lo, hi] ⊂ [−1, 1], t ∈ [0, π]: the
/// sinusoid has one maximum there, at cos t = b/√(b² + c²); clamped to the interval.
template <typename T>
inline T sinusoidMax(T a, T b, T c, T lo, T hi)
{
  const T amplitude = std::sqrt(b * b + c * c);
  const T x = std::min(hi, std::max(lo, amplitude > T(0) ? b / amplitude : hi));
  return a + b * x + c * std::sqrt(std::max(T(0), (T(1) - x) * (T(1) + x)));
}

/// max over in-plane unit e of the bracket of |H''| ≤ h/|x|⁵·[...] (docs §5.2), with
/// y = cos²γ = (1 − cos t)/2 ≤ s²:  K2 (1 − y) + 8 L1 √(y(1 − y)) + 3 G0 |5y − 1|
///   = K2/2 + (K2/2) cos t + 4 L1 sin t + 3 G0 |3/2 − (5/2) cos t|,
/// a sinusoid on each side of the kink cos t = 3/5.
template <typename T>
inline T curvatureBracket(const Smoothness<T>& g, T s)
{
  const T lo = T(1) - T(2) * s * s; // cos t ≥ lo
  const T a = g.K2 / T(2), k = T(7.5) * g.G0;
  T best = sinusoidMax(a - T(4.5) * g.G0, a + k, T(4) * g.L1, std::max(lo, T(0.6)), T(1));
  if (lo < T(0.6))
  {
    best = std::max(best, sinusoidMax(a + T(4.5) * g.G0, a - k, T(4) * g.L1, lo, T(0.6)));
  }
  return best;
}

/// The order 2, 1 and 0 bounds over the parallelogram (docs §5):
///   |H''| ≤ h/|x|⁵·max over |cos γ| ≤ s of (K2 sin²γ + 4·L1·|sin 2γ| + 3·G0·|5cos²γ − 1|),
///   |H'| ≤ h/|x|⁴·max over |cos γ| ≤ s of (L1 sin γ + 3·G0 |cos γ|),   H ≤ G0·h/|x|³,
/// with s = Sin, h/|x| ≤ Cos, |x| ≥ Rho, and ∫|y − c| ≤ √Moment (Cauchy–Schwarz).
template <typename T>
inline T rectangleOrderBound(const Smoothness<T>& g, const RectangleView<T>& w)
{
  if (!(g.G0 > T(0)))
  {
    return T(0);
  }
  T bound = g.G0 * w.Weight0;
  if (g.Order >= 1)
  {
    const T full = std::sqrt(g.L1 * g.L1 + T(9) * g.G0 * g.G0);
    // The maximum is at |cos γ| = 3·G0/full, if s reaches it; else at |cos γ| = s.
    const T slope = w.Sin * full >= T(3) * g.G0 ? full : g.L1 * w.CosMin + T(3) * g.G0 * w.Sin;
    bound = std::min(bound, slope * w.Weight1);
  }
  if (g.Order >= 2)
  {
    bound = std::min(bound, curvatureBracket(g, w.Sin) * w.Weight2);
  }
  return bound;
}

/// With one normal (κ = 0), N·(y − q) over the source and the ball is N·c ± |N·u| ± |N·v| ±
/// reach exactly: a sharper elevation range than the cone's, and "above" is exact.
template <typename T>
inline void refineByCorners(Elevation<T>& e, const Vec3<T>& n, const Vec3<T>& c, const Vec3<T>& u,
  const Vec3<T>& v, T reach, T nearest, T farthest)
{
  const T spread = std::fabs(glm::dot(n, u)) + std::fabs(glm::dot(n, v)) + reach;
  const T lowest = glm::dot(n, c) - spread, highest = glm::dot(n, c) + spread;
  if (lowest > T(0) && lowest / farthest > e.SinLow)
  {
    e.SinLow = std::min(T(1), lowest / farthest);
    e.CosLow = std::sqrt((T(1) - e.SinLow) * (T(1) + e.SinLow));
  }
  e.SinHigh = highest > T(0) ? std::min(e.SinHigh, highest / nearest) : T(0);
}

template <typename T>
inline ShapePointBound<T> rectangleBound(const Vec3<T>& u, const Vec3<T>& v, const Vec3<T>& c,
  T reach, const Vec3<T>* axis, const Angle<T>& kappa, SpecularModel model, T shininess,
  bool specular)
{
  const Vec3<T> ne = glm::normalize(glm::cross(u, v));
  const T h = -glm::dot(ne, c); // > 0 on the emitting side
  if (!(h + reach > T(0)))
  {
    return {}; // the whole region is in the plane or behind it: both factors vanish
  }
  RectangleView<T> w;
  const Vec3<T> e = -c - glm::dot(-c, ne) * ne; // p in the plane, relative to the centre
  const T planar = parallelogramDistance(e, u, v);
  w.Rho = std::sqrt(h * h + planar * planar) - reach;
  if (!(w.Rho > T(0)))
  {
    const T inf = std::numeric_limits<T>::infinity();
    return { inf, specular ? inf : T(0) }; // the region touches the source
  }
  const T d = glm::length(c);
  const T radius = std::sqrt(glm::dot(u, u) + glm::dot(v, v) + T(2) * std::fabs(glm::dot(u, v)));
  const T farthest = d + radius + reach;
  const T cosMin = std::max(T(0), h - reach) / farthest; // the emitter cosine, at least
  w.Cos = std::min(T(1), (h + reach) / w.Rho);
  w.Sin = std::sqrt(std::max(T(0), (T(1) - cosMin) * (T(1) + cosMin)));
  w.CosMin = cosMin;
  w.Moment = (glm::dot(u, u) + glm::dot(v, v)) / T(3);
  w.Weight0 = w.Cos / (w.Rho * w.Rho);
  w.Weight1 = w.Weight0 / w.Rho * std::sqrt(w.Moment);
  w.Weight2 = T(0.5) * w.Weight0 / (w.Rho * w.Rho) * w.Moment;
  const Angle<T> spread = angleOfSine((radius + reach) / d);
  Elevation<T> el = coneElevation(c / d, spread, axis, kappa);
  if (axis != nullptr && kappa.Sin == T(0) && kappa.Cos == T(1))
  {
    refineByCorners(el, *axis, c, u, v, reach, w.Rho, farthest);
  }
  ShapePointBound<T> b;
  b.Diffuse =
    lambertBound(el, spread, [&w](const Smoothness<T>& s) { return rectangleOrderBound(s, w); });
  if (specular)
  {
    b.Specular = rectangleOrderBound(lobeSmoothness(el, model, shininess), w);
  }
  return b;
}

} // namespace pointbound

// ---------------------------------------------------------------------------------------------
// The entry points.

namespace pointbound
{
/// The normal's type, not deduced: T comes from the other arguments, so `nullptr` can be
/// passed as it is.
template <typename T>
struct NonDeduced
{
  using type = T;
};
} // namespace pointbound

/// shapePointBound() for the normals within `halfAngle` (radians, in [0, π]) of the unit vector
/// `axis` (nullptr: every unit normal): a block of triangles whose normals form a cone.
template <typename T>
inline ShapePointBound<T> shapePointBoundCone(const LightShape<T>& shape,
  const Vec3<T>& lightPosition, const Vec3<T>& p, T reach,
  const typename pointbound::NonDeduced<Vec3<T>>::type* axis, T halfAngle, SpecularModel model,
  T shininess, bool specular)
{
  const T inf = std::numeric_limits<T>::infinity();
  const ShapePointBound<T> unknown{ inf, specular ? inf : T(0) };
  const Vec3<T> n = axis != nullptr ? *axis : Vec3<T>(0, 0, 1);
  if (shapeInputStatus(shape, lightPosition, p, n, n, shininess) != ShapeStatus::Ok ||
    !(reach >= T(0)) || !std::isfinite(reach) || !(halfAngle >= T(0)))
  {
    return unknown; // let the exact path report the status
  }
  if (shape.Kind == LightShapeKind::Point || (axis != nullptr && *axis == Vec3<T>(0)))
  {
    return {}; // the point itself; a zero normal receives nothing from either
  }
  using pointbound::Angle;
  const Angle<T> kappa = halfAngle == T(0) ? Angle<T>{}
    : halfAngle < kPi<T>                   ? Angle<T>{ std::cos(halfAngle), std::sin(halfAngle) }
                                           : Angle<T>{ T(-1), T(0) };
  const Vec3<T> c = lightPosition - p;
  return shape.Kind == LightShapeKind::Sphere
    ? pointbound::sphereBound(shape.Radius, c, reach, axis, kappa, model, shininess, specular)
    : pointbound::rectangleBound(
        shape.AxisU, shape.AxisV, c, reach, axis, kappa, model, shininess, specular);
}

/// A bound, per unit Ip, of |shapeFactors − shapePointFactors| for the diffuse and the specular
/// factor, valid for every shaded point within distance `reach` of p (reach = 0: p itself),
/// for the unit `normal` when it is not null (else every unit normal: a block of triangles), and
/// every unit view vector (Blinn: every one on the normal's side, N·V ≥ 0). Infinity when no
/// finite bound applies (the region touches the source) or the inputs are not valid (then
/// shapeFactors() reports why). Specular is 0 when not asked for. The caller takes the point
/// path where Ip_max·(kd·max(Cd)·Diffuse + ks·max(Cs)·Specular) ≤ its tolerance.
template <typename T>
inline ShapePointBound<T> shapePointBound(const LightShape<T>& shape, const Vec3<T>& lightPosition,
  const Vec3<T>& p, T reach, const typename pointbound::NonDeduced<Vec3<T>>::type* normal,
  SpecularModel model, T shininess, bool specular)
{
  return shapePointBoundCone(
    shape, lightPosition, p, reach, normal, T(0), model, shininess, specular);
}

} // namespace phong
