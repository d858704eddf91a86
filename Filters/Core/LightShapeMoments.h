// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file LightShapeMoments.h
 * \brief Arvo's axial moments ∫_A (w·ω)^n dω of a convex spherical polygon for whole n (the
 *        rectangle's Phong lobe, LightShapes.h), no VTK: the boundary sum of Arvo (1995), each
 *        edge's sum of line integrals by its recurrence (small n) or by a quadrature of their
 *        closed-form geometric sum (large n), with a bound of the rounding error, so that the
 *        closed form is taken only where its digits are there. docs/distributed-lights.md,
 *        "Arvo's moments".
 */
#pragma once

#include "LightShapeGeometry.h"
#include "LightShapeQuadrature.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{

/// One edge's sum S = Σ J^m over m ≡ n − 1 (mod 2), m < n, of J^m = ∫_edge (w·ω)^m ds, by
///   m J^m = (m − 1) ρ² J^{m−2} + a^{m−1} b − c^{m−1} c',
/// a, b: w·v and w·t at the start (t the unit tangent), c, c' at the end, ρ² = a² + b², and a
/// running bound of its rounding error (Error). Digits in n: an error in J^{m−2} reaches J^m
/// times (m − 1)ρ²/m < 1, so none is amplified, but each step adds its own: where the edge's
/// great circle passes near the lobe's axis (ρ → 1) they add up, to a relative error of about
/// min(m, 1/(1 − ρ²))·u in J^m — n·u in the worst case, not u. The bound follows that sum step
/// by step (Wilkinson's running error analysis) from each step's input errors (ρ², b and c'
/// within a few u; the powers, exp((m − 1)·log1p(−h)) with h = |w − v|²/2 exact near the axis,
/// within u(2 + (m − 1)(4|w − v| + |log a|))), so that Arvo's form is trusted only where its
/// digits are there; S itself is summed with Neumaier's compensation (no n·u from the sum).
/// products: the powers as running products by a² instead (m/2 roundings more each, the
/// bounded-absolute path's cheaper form, counted in the bound).
template <typename T>
struct EdgeSum
{
  T Value = 0;
  T Error = 0;
  T Last = 0; ///< J^{n−1} (J^{n−2} for even n... the last term): at least ∫_edge (w·ω)^n ds
};

template <typename T>
inline EdgeSum<T> edgeMomentSum(const Vec3<T>& v0, const Vec3<T>& v1, const Vec3<T>& normal,
  T theta, const Vec3<T>& w, int n, bool products = false)
{
  const T u = std::numeric_limits<T>::epsilon() / T(2);
  const Vec3<T> d0 = w - v0, d1 = w - v1;
  const T h0 = T(0.5) * glm::dot(d0, d0), h1 = T(0.5) * glm::dot(d1, d1);
  const T a = T(1) - h0, c = T(1) - h1;
  const T b = glm::dot(w, glm::cross(normal, v0)), cp = glm::dot(w, glm::cross(normal, v1));
  const T la = std::log1p(-std::min(h0, T(1))), lc = std::log1p(-std::min(h1, T(1)));
  const T rho2 = a * a + b * b;
  const T s = std::sin(theta / T(2));
  const T j1 = a * std::sin(theta) + b * T(2) * s * s;
  T jm = n % 2 == 1 ? theta : j1; // J^0 or J^1
  T err = u * (n % 2 == 1 ? T(4) * theta : T(8) * (std::fabs(a) + std::fabs(b)));
  T sum = jm, carry = 0, errSum = err;
  const int m0 = n % 2 == 1 ? 2 : 3;
  const T moveA = T(4) * std::sqrt(T(2) * h0) + std::fabs(la);
  const T moveC = T(4) * std::sqrt(T(2) * h1) + std::fabs(lc);
  T pa = std::exp(T(m0 - 1) * la), pc = std::exp(T(m0 - 1) * lc);
  const T a2 = std::exp(T(2) * la), c2 = std::exp(T(2) * lc);
  for (int m = m0; m <= n - 1; m += 2)
  {
    if (!products)
    {
      pa = std::exp(T(m - 1) * la);
      pc = std::exp(T(m - 1) * lc);
    }
    const T boundary = pa * b - pc * cp, prev = T(m - 1) * rho2 * jm;
    const T powerErr = u * (T(2) + T(m - 1) * (products ? T(1) : T(0)));
    const T relA = powerErr + u * T(m - 1) * moveA, relC = powerErr + u * T(m - 1) * moveC;
    // (A vertex on the lobe's zero has a = 0: its powers are 0 and so is their error.)
    const T boundaryErr = (pa > T(0) ? pa * (T(4) * u + std::fabs(b) * relA) : T(0)) +
      (pc > T(0) ? pc * (T(4) * u + std::fabs(cp) * relC) : T(0));
    err = (T(m - 1) * rho2 * err + T(m - 1) * std::fabs(jm) * T(6) * u + boundaryErr +
            T(4) * u * (std::fabs(prev) + std::fabs(boundary))) /
      T(m);
    jm = (prev + boundary) / T(m);
    errSum += err;
    const T t = sum + jm; // Neumaier: the low part of each addition, kept
    carry += std::fabs(sum) >= std::fabs(jm) ? (sum - t) + jm : (jm - t) + sum;
    sum = t;
    pa *= a2;
    pc *= c2;
  }
  EdgeSum<T> r;
  r.Value = sum + carry;
  r.Error = errSum + T(2) * u * std::fabs(r.Value);
  r.Last = std::fabs(jm);
  return r;
}

/// The geometric sum S(x) = Σ_{m ≡ n−1 (2), 0 ≤ m < n} x^m = x^p (1 − x^{2K}) / (1 − x²) (p the
/// least such m, K their number) at x = 1 − h, from h: −expm1(2K·log1p(−h)) / (h(2 − h)), a
/// few u at every n and h (K at h = 0; the clipped polygons keep 0 ≤ x ≤ 1).
template <typename T>
inline T geometricLobeSum(T h, int p, int count)
{
  if (!(h > T(0)))
  {
    return T(count);
  }
  if (!(h < T(1)))
  {
    return p == 0 ? T(1) : T(0); // x = 0: only x^0
  }
  const T x = T(1) - h, l = std::log1p(-h);
  return (p == 0 ? T(1) : x) * -std::expm1(T(2 * count) * l) / (h * (T(2) - h));
}

/// One edge's sum for large n: S = ∫_edge S(x(s)) ds with the closed-form geometric sum
/// (geometricLobeSum), h(s) = |w − ω(s)|²/2 from ω(s) = cos s v0 + sin s t0 taken as
/// (w − v0) + 2 sin²(s/2) v0 − sin s t0 (exact near the axis), by adaptive Gauss–Kronrod split
/// at the edge's point nearest w: an error that does not grow with n (the recurrence's adds up
/// to n·u where the great circle passes near w). Error: the quadrature's estimate.
template <typename T>
inline EdgeSum<T> edgeQuadratureSum(
  const Vec3<T>& v0, const Vec3<T>& normal, T theta, const Vec3<T>& w, int n)
{
  const Vec3<T> t0 = glm::cross(normal, v0), d0 = w - v0;
  const int p = (n - 1) % 2, count = (n - 1 - p) / 2 + 1;
  auto lobeSum = [&](T s)
  {
    const T half = std::sin(T(0.5) * s);
    const Vec3<T> d = d0 + (T(2) * half * half) * v0 - std::sin(s) * t0;
    return geometricLobeSum(T(0.5) * glm::dot(d, d), p, count);
  };
  const T nearest = std::atan2(glm::dot(w, t0), glm::dot(w, v0));
  T breaks[3] = { T(0), nearest, theta };
  const int nb = nearest > T(0) && nearest < theta ? 3 : 2;
  breaks[nb - 1] = theta;
  const T u = std::numeric_limits<T>::epsilon() / T(2);
  const Quadrature<T> q = integrateAdaptive(lobeSum, breaks, nb, T(64) * u, T(0), 40);
  EdgeSum<T> r;
  r.Value = q.Value;
  r.Error = q.Error + T(8) * u * q.Value; // the sum's few u per node, beyond the estimate
  r.Last = q.Value / T(count);            // S ≥ count·x^{n−1}
  return r;
}

/// ∫_A (w·ω)^n dω for a whole n ≥ 1 over the polygon (clipped to w·ω ≥ 0 beforehand, where
/// the lobe is (w·ω)^n itself), by Arvo's recurrence summed per edge (Arvo 1995, derived in
/// docs/distributed-lights.md):
///   (n + 1) I_n = Σ_k (w·n_k) Σ_{m ≡ n−1 (2), m<n} J_k^m  [+ Ω for even n].
/// Magnitude adds Σ_k S_k (each S_k ≥ 0: the clipped edges have w·ω ≥ 0), the size of what the
/// sum cancels when w lies outside the polygon or the polygon is small; the edge normals come
/// from v_k × (v_{k+1} − v_k), exact for short edges. Error bounds the result's rounding: the
/// edges' running bounds, their normals' (4u each), the final sum's (8u·Magnitude), and the
/// polygon's own: a vertex placed from its offsets turns by up to 4u(1 + |g|/|x|), which moves
/// the edge by as much, changing the moment by that times ∫_edge (w·ω)^n ds ≤ J^{n−1}.
/// Above this n each edge's sum is a quadrature of its closed form (edgeQuadratureSum): the
/// recurrence's n/2 steps of two exponentials each cost more, and lose up to n·u.
constexpr int kRecurrenceLimit = 64;

template <typename T>
struct Moment
{
  T Value = 0;
  T Magnitude = 0;
  T Error = 0;
};

template <typename T>
inline Moment<T> polygonAxialMoment(
  const PolygonView<T>& pv, const Vec3<T>& w, int n, bool products = false)
{
  const T u = std::numeric_limits<T>::epsilon() / T(2);
  Moment<T> r;
  T total = 0, magnitude = 0, error = 0, placement = 0;
  for (int k = 0; k < pv.Count; ++k)
  {
    const int j = (k + 1) % pv.Count;
    const Vec3<T> c = glm::cross(pv.Unit[k], pv.Delta[j] - pv.Delta[k]);
    const T cl = glm::length(c);
    if (!(cl > T(0)))
    {
      continue; // a zero-length edge adds nothing
    }
    const Vec3<T> normal = pv.Normal[k] != Vec3<T>(0) ? pv.Normal[k] : c / cl;
    const EdgeSum<T> e = n <= kRecurrenceLimit || products
      ? edgeMomentSum(pv.Unit[k], pv.Unit[j], normal, pv.Angle[k], w, n, products)
      : edgeQuadratureSum(pv.Unit[k], normal, pv.Angle[k], w, n);
    const T wn = glm::dot(w, normal);
    total += wn * e.Value;
    magnitude += e.Value;
    error += std::fabs(wn) * e.Error + T(4) * u * e.Value;
    const T xk = glm::length(pv.Mean + pv.Rel[k]), xj = glm::length(pv.Mean + pv.Rel[j]);
    const T spread = std::max(glm::length(pv.Rel[k]), glm::length(pv.Rel[j])) / std::min(xk, xj);
    placement += T(4) * u * (T(1) + spread) * e.Last;
  }
  if (n % 2 == 0)
  {
    const T omega = polygonSolidAngle(pv);
    total += omega;
    magnitude += omega;
  }
  r.Value = total / T(n + 1);
  r.Magnitude = magnitude / T(n + 1);
  r.Error = (error + T(8) * u * magnitude) / T(n + 1) + placement;
  return r;
}

} // namespace phong
