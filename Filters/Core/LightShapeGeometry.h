// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file LightShapeGeometry.h
 * \brief The closed forms of the distributed lights (LightShapes.h), in plain C++17 + GLM (no
 *        VTK): a convex polygon seen from the shaded point (clipped to half-spaces, Lambert's
 *        vector irradiance, its solid angle) and the projected solid angle of a sphere cut by
 *        the horizon; Arvo's axial moments are in LightShapeMoments.h.
 *        docs/distributed-lights.md derives each.
 *
 * The shaded point is the origin here: callers pass the source relative to it (P − p, exact for
 * camera-relative coordinates). A polygon keeps its vertices as offsets from a point of its
 * plane, so a small source far away keeps its shape to full relative precision: the formulas
 * below are arranged so that no sum cancels what the offsets know (see each function).
 */
#pragma once

#include "PhongLighting.h" // Vec3

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{

template <typename T>
constexpr T kPi = T(3.14159265358979323846264338327950288L);

/// x − sin x for x ≥ 0 to full relative precision: below 1, where the difference cancels, the
/// series x³/3! − x⁵/5! + …; above, directly (at most 3 bits lost at x = 1).
template <typename T>
inline T xMinusSin(T x)
{
  if (!(x < T(1)))
  {
    return x - std::sin(x);
  }
  const T x2 = x * x;
  T term = x * x2 / T(6), sum = term;
  for (int k = 2; k < 40 && std::fabs(term) > std::numeric_limits<T>::epsilon() * sum; ++k)
  {
    term *= -x2 / T((2 * k) * (2 * k + 1));
    sum += term;
  }
  return sum;
}

/// At most 4 corners, one vertex per clipping plane (two: the horizon and the lobe), and as
/// many again from splitting long edges.
constexpr int kMaxPolygonVertices = 16;

/// A convex polygon in a plane that misses the origin: vertex k is Base + Offset[k], ordered so
/// that Lambert's vector irradiance points towards the polygon (clockwise seen from the origin).
/// EdgeNormal[k]: the unit normal of edge k's great circle (towards the inside) when it is known
/// exactly, i.e. for an edge made by clipping, which lies in the clipping plane; else zero.
template <typename T>
struct ConvexPolygon
{
  Vec3<T> Base{ 0 };
  Vec3<T> Offset[kMaxPolygonVertices];
  Vec3<T> EdgeNormal[kMaxPolygonVertices];
  int Count = 0;
  Vec3<T> vertex(int k) const { return this->Base + this->Offset[k]; }
};

/// The parallelogram with centre c and half-edges u, v (corners c ± u ± v), in the order that
/// makes its vector irradiance point at it from the side u × v points to.
template <typename T>
inline ConvexPolygon<T> parallelogram(const Vec3<T>& c, const Vec3<T>& u, const Vec3<T>& v)
{
  ConvexPolygon<T> poly;
  poly.Base = c;
  poly.Offset[0] = u + v;
  poly.Offset[1] = u - v;
  poly.Offset[2] = -u - v;
  poly.Offset[3] = -u + v;
  for (int k = 0; k < 4; ++k)
  {
    poly.EdgeNormal[k] = Vec3<T>(0); // the sides' great circles come from their corners
  }
  poly.Count = 4;
  return poly;
}

/// The part of the polygon where a·x ≥ 0 (a unit; Sutherland–Hodgman against a plane through
/// the origin). A crossing is placed from the offsets (s_j − s_k = a·(e_j − e_k)), so it is as
/// precise as the polygon's shape; the new edge between the crossings lies in the plane, so its
/// normal is a itself, exactly. Fewer than 3 vertices left: Count = 0.
template <typename T>
inline ConvexPolygon<T> clipPolygon(const ConvexPolygon<T>& poly, const Vec3<T>& a)
{
  ConvexPolygon<T> out;
  out.Base = poly.Base;
  const T a0 = glm::dot(a, poly.Base);
  auto push = [&out](const Vec3<T>& e, const Vec3<T>& outgoing)
  {
    if (out.Count > 0 && e == out.Offset[out.Count - 1])
    {
      out.EdgeNormal[out.Count - 1] = outgoing; // a vertex on the plane is not repeated
      return;
    }
    out.Offset[out.Count] = e;
    out.EdgeNormal[out.Count++] = outgoing;
  };
  for (int j = 0; j < poly.Count; ++j)
  {
    const int k = (j + 1) % poly.Count;
    const Vec3<T>&ej = poly.Offset[j], &ek = poly.Offset[k];
    const T sj = a0 + glm::dot(a, ej), sk = a0 + glm::dot(a, ek);
    if (sj >= T(0))
    {
      push(ej, poly.EdgeNormal[j]);
    }
    if ((sj >= T(0)) != (sk >= T(0)))
    {
      // Leaving: the next edge runs in the plane; entering: it continues edge j.
      // The offsets' difference is the precise denominator; where it rounds to a value that
      // disagrees with the signs (two vertices within an ulp of the plane), the signs' own.
      T t = sj / glm::dot(a, ej - ek);
      t = t >= T(0) && t <= T(1) ? t : sj / (sj - sk);
      push(ej + t * (ek - ej), sj >= T(0) ? a : poly.EdgeNormal[j]);
    }
  }
  if (out.Count > 1 && out.Offset[0] == out.Offset[out.Count - 1])
  {
    --out.Count;
  }
  if (out.Count < 3)
  {
    out.Count = 0;
  }
  return out;
}

/// Splits each edge that subtends more than 90° at the origin at the foot of the perpendicular
/// from the origin; both halves then subtend less, so θ/sin θ below stays under π/2 and
/// 2·asin(|Δ|/2) gives each angle to full precision. Not an edge with an exact normal: its
/// foot can lie arbitrarily close to the origin (a point near the source's plane, the horizon's
/// chord passing by it), where a rounded position is a poor direction; Lambert's formula takes
/// such an edge as θ n with n exact instead.
template <typename T>
inline ConvexPolygon<T> splitWideEdges(const ConvexPolygon<T>& poly)
{
  ConvexPolygon<T> out;
  out.Base = poly.Base;
  for (int j = 0; j < poly.Count; ++j)
  {
    const int k = (j + 1) % poly.Count;
    out.EdgeNormal[out.Count] = poly.EdgeNormal[j];
    out.Offset[out.Count++] = poly.Offset[j];
    const Vec3<T> xj = poly.vertex(j), edge = poly.Offset[k] - poly.Offset[j];
    const T ee = glm::dot(edge, edge);
    if (glm::dot(xj, poly.vertex(k)) < T(0) && ee > T(0) && poly.EdgeNormal[j] == Vec3<T>(0) &&
      out.Count < kMaxPolygonVertices)
    {
      out.EdgeNormal[out.Count] = Vec3<T>(0);
      out.Offset[out.Count++] = poly.Offset[j] - (glm::dot(xj, edge) / ee) * edge;
    }
  }
  out.Count = poly.Count == 0 ? 0 : out.Count;
  return out;
}

/// The polygon on the unit sphere about the origin, in the terms the formulas use: the unit
/// vector W to the mean of the vertices (inside the polygon), and for each vertex v_k its
/// difference δ_k = v_k − W, computed from the offsets as
///   δ_k = g/|x| − m·(2m·g + g·g)/(|m||x|(|m| + |x|)),  m = mean, g = x − m,
/// so that a polygon of angular size ε keeps δ to relative precision (v_k − W rounded would
/// have absolute errors of one ulp, relative u/ε); for a vertex within |m|/2 of the point,
/// v_k − W directly (there the form's two terms, each ~|m|/|x|, would cancel).
template <typename T>
struct PolygonView
{
  int Count = 0;
  Vec3<T> W{ 0 };
  Vec3<T> Mean{ 0 }; ///< m: the vertices' mean, relative to the origin
  Vec3<T> Delta[kMaxPolygonVertices];
  Vec3<T> Unit[kMaxPolygonVertices];   ///< v_k
  Vec3<T> Rel[kMaxPolygonVertices];    ///< g_k = x_k − m
  T Angle[kMaxPolygonVertices] = {};   ///< θ_k between v_k and v_{k+1}
  T KMinus1[kMaxPolygonVertices] = {}; ///< θ_k / sin θ_k − 1, to relative precision
  /// Edge k's great-circle normal when exact (a clipped edge wider than kExactEdge), else zero.
  Vec3<T> Normal[kMaxPolygonVertices];
  Vec3<T> Clip[kMaxPolygonVertices]; ///< edge k's clipping plane (any width), else zero
};

/// A clipped edge wider than this (radians) is taken with its exact normal; narrower ones go
/// through the differences δ like the others (which a small polygon needs).
template <typename T>
constexpr T kExactEdge = T(0.5);

template <typename T>
inline PolygonView<T> viewPolygon(const ConvexPolygon<T>& poly)
{
  PolygonView<T> pv;
  if (poly.Count < 3)
  {
    return pv;
  }
  pv.Count = poly.Count;
  Vec3<T> mean(0);
  for (int k = 0; k < poly.Count; ++k)
  {
    mean += poly.Offset[k];
  }
  mean /= T(poly.Count);
  const Vec3<T> m = poly.Base + mean;
  const T ml = glm::length(m);
  pv.W = m / ml;
  pv.Mean = m;
  for (int k = 0; k < poly.Count; ++k)
  {
    const Vec3<T> g = poly.Offset[k] - mean;
    const Vec3<T> x = m + g;
    const T xl = glm::length(x);
    pv.Rel[k] = g;
    pv.Unit[k] = x / xl;
    // Far closer to the point than the mean (a vertex next to the point, |g| ≈ |m|), the two
    // terms of the form below would cancel by |m|/|x|: there v − W itself has no such loss.
    pv.Delta[k] = xl < T(0.5) * ml
      ? pv.Unit[k] - pv.W
      : g / xl - m * ((T(2) * glm::dot(m, g) + glm::dot(g, g)) / (ml * xl * (ml + xl)));
  }
  for (int k = 0; k < poly.Count; ++k)
  {
    // Where two clipping planes meet close to the point (the horizon's and the lobe's chords of
    // a source the point nearly touches), the rounded position is a poor direction: the
    // vertex is the planes' common line itself.
    const Vec3<T>&before = poly.EdgeNormal[(k + poly.Count - 1) % poly.Count],
          &after = poly.EdgeNormal[k];
    const Vec3<T> meet = safeNormalize(glm::cross(before, after));
    const Vec3<T> xk = m + pv.Rel[k];
    if (before != Vec3<T>(0) && after != Vec3<T>(0) && meet != Vec3<T>(0) &&
      glm::length(xk) < T(1e-3) * ml)
    {
      pv.Unit[k] = glm::dot(meet, xk) < T(0) ? -meet : meet;
      pv.Delta[k] = pv.Unit[k] - pv.W;
    }
  }
  for (int k = 0; k < poly.Count; ++k)
  {
    const int j = (k + 1) % poly.Count;
    const Vec3<T> step = pv.Delta[j] - pv.Delta[k];
    T theta = T(2) * std::asin(std::min(T(1), glm::length(step) / T(2)));
    pv.Normal[k] = Vec3<T>(0);
    pv.Clip[k] = poly.EdgeNormal[k];
    if (poly.EdgeNormal[k] != Vec3<T>(0) && theta > kExactEdge<T>)
    {
      // Unsplit, possibly near 180°: the angle by atan2, exact there.
      theta = std::atan2(
        glm::length(glm::cross(pv.Unit[k], pv.Unit[j])), glm::dot(pv.Unit[k], pv.Unit[j]));
      pv.Normal[k] = poly.EdgeNormal[k];
    }
    pv.Angle[k] = theta;
    pv.KMinus1[k] = theta > T(0) ? xMinusSin(theta) / std::sin(theta) : T(0);
  }
  return pv;
}

/// A value with the size of what its sum cancels: its rounding error is a small multiple of
/// u·Magnitude (u the unit roundoff), which is how a caller picks a form or trusts a result.
template <typename T>
struct Estimate
{
  T Value = 0;
  T Magnitude = 0;
};

/// Lambert's vector irradiance F = ∫_A ω dω = ½ Σ θ_k n_k (n_k = unit normal of the edge's
/// great circle), the projected solid angle about N being N·F. With v_k = W + δ_k and
/// k_k = θ_k / sin θ_k,
///   2F = Σ k_k v_k × v_{k+1} = Σ k_k δ_k × δ_{k+1} + W × Σ (k_k − 1)(δ_{k+1} − δ_k),
/// the W × Σ(δ_{k+1} − δ_k) = 0 part dropped exactly: terms of the polygon's own size, so a
/// polygon of 1e-12 sr is summed without the 1/ε cancellation of Σ θ_k n_k. A wide clipped edge
/// with its exact normal n enters as θ n − W × (δ_{k+1} − δ_k) (the same sum, rearranged).
/// Needs splitWideEdges() first (k_k ≤ π/2 on the other edges). magnitude: the rounding scale of
/// N·F for a unit N; inPlane: that of F's part perpendicular to the unit t (the plane's normal),
/// smaller when the differences have small components along t.
template <typename T>
inline Vec3<T> polygonVectorIrradiance(const PolygonView<T>& pv, T* magnitude = nullptr,
  const Vec3<T>* t = nullptr, T* inPlane = nullptr)
{
  Vec3<T> twoF(0), tilt(0);
  T mag = 0, magT = 0;
  auto tc = [t](const Vec3<T>& x) { return t ? std::fabs(glm::dot(x, *t)) : T(0); };
  for (int k = 0; k < pv.Count; ++k)
  {
    const int j = (k + 1) % pv.Count;
    const Vec3<T> step = pv.Delta[j] - pv.Delta[k];
    const T dk = glm::length(pv.Delta[k]), dj = glm::length(pv.Delta[j]), ds = glm::length(step);
    if (pv.Normal[k] != Vec3<T>(0))
    {
      twoF += pv.Angle[k] * pv.Normal[k];
      tilt -= step;
      mag += pv.Angle[k] + ds;
      magT += pv.Angle[k] * (t ? glm::length(glm::cross(pv.Normal[k], *t)) : T(0)) + tc(pv.W) * ds +
        tc(step);
      continue;
    }
    const T k1 = T(1) + pv.KMinus1[k];
    twoF += k1 * glm::cross(pv.Delta[k], pv.Delta[j]);
    tilt += pv.KMinus1[k] * step;
    mag += k1 * dk * dj + pv.KMinus1[k] * ds;
    // In the plane, a product with a small normal component rounds by as little.
    magT += k1 * (tc(pv.Delta[k]) * dj + dk * tc(pv.Delta[j])) + pv.KMinus1[k] * tc(step);
  }
  const T tl = glm::length(tilt);
  if (magnitude)
  {
    *magnitude = T(0.5) * (mag + tl);
  }
  if (inPlane)
  {
    *inPlane = T(0.5) * (magT + tc(pv.W) * tl + tc(tilt));
  }
  return T(0.5) * (twoF + glm::cross(pv.W, tilt));
}

/// ∫_A (a·ω) dω (a unit, a·ω ≥ 0 on A) as the boundary's tail about a:
///   ½ [2π·[a ∈ A] − Σ_k (a·n_k) K_k],  K_k = ∫_edge c²/(1 − c²) ds,  c = a·ω,
/// (Lambert's Σ θ_k (a·n_k) minus the azimuths the edges sweep about a, which add up to 2π or 0
/// exactly). A long edge in closed form, with p = a·n_k, c and c' = a·v, a·t at its ends,
///   (a·n_k) K_k = sgn p [(1 − |p|) θ + E(end) − E(start)],  E = atan2(−(1−|p|) c c', |p| c² +
///   c'²),
/// 1 − |p| = (c² + c'²)/(1 + |p|), of the size of c² when the edge's great circle keeps near the
/// horizon (|p| ≈ 1); a short edge (θ < 0.1), whose two parts of size θ would cancel, by six
/// Gauss–Legendre points of the positive c²/(1 − c²). So a polygon near the horizon of a (a sliver
/// above N's horizon; a point near the source's plane, about its normal) is summed without the
/// cancellation of Lambert's O(1) terms into an O(c²) result. At a vertex on a clipping plane of
/// normal a, c is 0 exactly; about the plane's normal (planeDistance h > 0), c = h/|x|.
template <typename T>
inline Estimate<T> polygonHorizonFlux(
  const PolygonView<T>& pv, const Vec3<T>& a, T planeDistance = 0)
{
  static const long double gx[3] = { 0.2386191860831969086305017L, 0.6612093864662645136613996L,
    0.9324695142031520278123016L };
  static const long double gw[3] = { 0.4679139345726910473898703L, 0.3607615730481386075698335L,
    0.1713244923791703450402961L };
  auto cosine = [&](int k)
  {
    const int prev = (k + pv.Count - 1) % pv.Count;
    return planeDistance > T(0)
      ? planeDistance / glm::length(pv.Mean + pv.Rel[k])
      : (pv.Clip[k] == a || pv.Clip[prev] == a ? T(0) : glm::dot(a, pv.Unit[k]));
  };
  Estimate<T> r;
  bool inside = true;
  T sum = 0, mag = 0;
  for (int k = 0; k < pv.Count; ++k)
  {
    const int j = (k + 1) % pv.Count;
    const Vec3<T> c = glm::cross(pv.Unit[k], pv.Delta[j] - pv.Delta[k]);
    const T cl = glm::length(c), theta = pv.Angle[k];
    if (!(cl > T(0)))
    {
      continue;
    }
    const Vec3<T> nk = pv.Normal[k] != Vec3<T>(0) ? pv.Normal[k] : c / cl;
    const T p = glm::dot(a, nk), ap = std::fabs(p), sign = p < T(0) ? T(-1) : T(1);
    inside = inside && p > T(0);
    const T c0 = cosine(k), d0 = glm::dot(a, glm::cross(nk, pv.Unit[k]));
    T term = 0;
    if (theta < T(0.1))
    {
      for (int i = 0; i < 6; ++i)
      {
        const T sgl = T(0.5) * theta * (T(1) + (i < 3 ? T(-1) : T(1)) * T(gx[i % 3]));
        const T cs = c0 * std::cos(sgl) + d0 * std::sin(sgl);
        term += T(gw[i % 3]) * cs * cs / (T(1) - cs * cs);
      }
      term *= T(0.5) * theta * p;
      mag += std::fabs(term);
    }
    else
    {
      const T c1 = cosine(j), d1 = glm::dot(a, glm::cross(nk, pv.Unit[j]));
      const T om = (c0 * c0 + d0 * d0) / (T(1) + ap); // 1 − |p|
      const T e0 = std::atan2(-om * c0 * d0, ap * c0 * c0 + d0 * d0);
      const T e1 = std::atan2(-om * c1 * d1, ap * c1 * c1 + d1 * d1);
      term = sign * (om * theta + e1 - e0);
      // A great circle through a (p → 0) sweeps its azimuth at once: this form is not for it.
      mag += ap > T(1e-8) ? std::fabs(om * theta) + std::fabs(e1) + std::fabs(e0)
                          : std::numeric_limits<T>::infinity();
    }
    sum += term;
  }
  const T twoPi = T(2) * kPi<T>;
  r.Value = T(0.5) * ((inside ? twoPi : T(0)) - sum);
  r.Magnitude = T(0.5) * (mag + (inside ? twoPi : T(0)));
  return r;
}

/// The projected solid angle N·F of the polygon in the plane with unit normal towards
/// (pointing from the point to the plane), in the form whose rounding is smallest: Lambert's
/// sum of differences; its tail about N (a sliver above the horizon); or N's part along
/// towards by the tail about it plus the rest from the differences (a point near the plane,
/// the source seen edge-on: the differences hold the plane's directions, the tail the height).
template <typename T>
inline T polygonProjectedSolidAngle(
  const PolygonView<T>& pv, const Vec3<T>& n, const Vec3<T>& towards)
{
  T magF = 0, magInPlane = 0;
  const Vec3<T> f = polygonVectorIrradiance(pv, &magF, &towards, &magInPlane);
  const Estimate<T> aboutN = polygonHorizonFlux(pv, n);
  const Estimate<T> aboutPlane = polygonHorizonFlux(pv, towards, glm::dot(towards, pv.Mean));
  const T nt = glm::dot(n, towards);
  const T split = glm::dot(n - nt * towards, f) + nt * aboutPlane.Value;
  const T splitMag =
    glm::length(n - nt * towards) * magInPlane + std::fabs(nt) * aboutPlane.Magnitude;
  T best = glm::dot(n, f), bestMag = magF;
  if (aboutN.Magnitude < bestMag)
  {
    best = aboutN.Value;
    bestMag = aboutN.Magnitude;
  }
  return splitMag < bestMag ? split : best;
}

/// The solid angle, as the fan of triangles (W, v_k, v_{k+1}) by Van Oosterom and Strackee's
/// tan(Ω/2) = det(a,b,c) / (1 + a·b + b·c + c·a), det = W·(δ_k × δ_{k+1}) and the dot
/// products 1 − |difference|²/2: each to relative precision.
template <typename T>
inline T polygonSolidAngle(const PolygonView<T>& pv)
{
  T omega = 0;
  for (int k = 0; k < pv.Count; ++k)
  {
    const int j = (k + 1) % pv.Count;
    const Vec3<T> step = pv.Delta[j] - pv.Delta[k];
    const T det = glm::dot(pv.W, glm::cross(pv.Delta[k], pv.Delta[j]));
    const T den = T(4) -
      T(0.5) *
        (glm::dot(pv.Delta[k], pv.Delta[k]) + glm::dot(step, step) +
          glm::dot(pv.Delta[j], pv.Delta[j]));
    omega += T(2) * std::atan2(det, den);
  }
  return omega;
}

/// The projected solid angle ∫ max(N·ω, 0) dω of a sphere of radius r whose centre is at
/// distance d from the shaded point and at height z = N·(centre − point) above its tangent
/// plane. Wholly above the horizon (z ≥ r) it is π r² z / d³ (Lambert's point light); cut by
/// it (|z| < r), with f(x) = x − sin x cos x,
///   z ≥ 0:  f(γ) + (z/d)(r/d)² (π − f(ψ)),   z < 0:  f(γ) − (|z|/d)(r/d)² f(ψ),
///   γ = atan2(√(r² − z²), √(d² − r²)),  ψ = atan2(d √(r² − z²), |z| √(d² − r²)),
/// each term of the size of the result but for the z < 0 one (the cap's tip above the
/// horizon, which loses what its conditioning does). At or inside the sphere (d ≤ r): the value
/// at its surface, (π/2)(1 + z/d), and π/2 at the centre.
template <typename T>
inline T sphereProjectedSolidAngle(T z, T d, T r)
{
  const T pi = kPi<T>;
  if (!(d > r))
  {
    return d > T(0) ? T(0.5) * pi * (T(1) + std::max(T(-1), std::min(T(1), z / d))) : T(0.5) * pi;
  }
  if (z >= r)
  {
    return pi * r * r * z / (d * d * d);
  }
  if (z <= -r)
  {
    return T(0);
  }
  const T hr = std::sqrt((r - z) * (r + z)), q = std::sqrt((d - r) * (d + r));
  const T gamma = std::atan2(hr, q), psi = std::atan2(d * hr, std::fabs(z) * q);
  const T fGamma = T(0.5) * xMinusSin(T(2) * gamma), fPsi = T(0.5) * xMinusSin(T(2) * psi);
  const T s2 = (r / d) * (r / d);
  const T result = z >= T(0) ? fGamma + (z / d) * s2 * (pi - fPsi) : fGamma - (-z / d) * s2 * fPsi;
  return std::max(result, T(0));
}

} // namespace phong
