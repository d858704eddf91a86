// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file LightShapeRegions.h
 * \brief The regions the quadrature of the distributed lights (LightShapes.h) integrates over,
 *        no VTK: the visible part of a polygon (the clipped rectangle) or of a sphere's cap, as
 *        a ConeRegion (LightShapeQuadrature.h) whose polar axis suits it — its centre; the
 *        point nearest a narrow lobe's axis; the surface normal or the source's normal, in
 *        elevation, for a sliver along their rims — with its bounds and its breaks (corners,
 *        and graded breaks at a narrow lobe). docs/distributed-lights.md, "The quadrature".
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

/// Where the lobe decays within less than 1/kNeedleRatio of the region's extent (seen from the
/// region's point q nearest the lobe's axis w), the region's polar axis moves to q. There the
/// lobe peaks at ζ = 0 on every meridian (the distance from w grows along every arc from the
/// nearest point of a convex region), so no narrow peak can fall between the rule's nodes;
/// elsewhere the axis stays central, where a small region keeps its relative precision.
template <typename T>
constexpr T kNeedleRatio = T(8);

/// The lobe's decay length (radians) at q: its width 1/√(n + 1) when q is the axis w itself,
/// else the e-folding length t/(n √(1 − t²)) of t^n, t = w·q.
template <typename T>
inline T lobeDecay(T n, T t, bool atAxis)
{
  return atAxis ? T(1) / std::sqrt(n + T(1))
                : t / (n * std::sqrt(std::max(T(1) - t * t, std::numeric_limits<T>::min())));
}

/// The angle between unit vectors, exact for small and large ones.
template <typename T>
inline T angleBetween(const Vec3<T>& a, const Vec3<T>& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

/// A point of a polygon's plane: its direction from the shaded point and its offset from the
/// vertices' mean (in which it is precise).
template <typename T>
struct PlanePoint
{
  Vec3<T> Direction{ 0 };
  Vec3<T> Offset{ 0 };
  bool AtAxis = false; ///< the lobe's axis itself (inside the polygon)
};

/// The point of the convex polygon nearest the unit vector w: w when inside, else the nearest of
/// its vertices and of w's feet on its edges (when within the edge); towardsPlane and h (the
/// plane's unit normal towards it and its distance) place it in the plane.
template <typename T>
inline PlanePoint<T> nearestOnPolygon(
  const PolygonView<T>& pv, const Vec3<T>& w, const Vec3<T>& towardsPlane, T h)
{
  bool inside = true;
  PlanePoint<T> best{ pv.Unit[0], pv.Rel[0] };
  for (int k = 0; k < pv.Count; ++k)
  {
    const int j = (k + 1) % pv.Count;
    const Vec3<T>&a = pv.Unit[k], &b = pv.Unit[j];
    const Vec3<T> m = pv.Normal[k] != Vec3<T>(0)
      ? pv.Normal[k]
      : safeNormalize(glm::cross(a, pv.Delta[j] - pv.Delta[k]));
    inside = inside && glm::dot(m, w) >= T(0);
    best = glm::dot(w, a) > glm::dot(w, best.Direction) ? PlanePoint<T>{ a, pv.Rel[k] } : best;
    // With w (nearly) the pole of the edge's great circle, every point of the circle is as
    // far from w and the foot is rounding noise, any direction: the vertices suffice.
    const Vec3<T> toFoot = w - glm::dot(w, m) * m;
    const bool defined = glm::length(toFoot) > T(64) * std::numeric_limits<T>::epsilon();
    const Vec3<T> foot = safeNormalize(toFoot);
    const bool within = defined && glm::dot(glm::cross(a, foot), m) >= T(0) &&
      glm::dot(glm::cross(foot, b), m) >= T(0);
    if (within && glm::dot(w, foot) > glm::dot(w, best.Direction))
    {
      // foot ∥ x_k + t·(x_j − x_k): t = −((x_k × foot)·(D × foot)) / |D × foot|².
      const Vec3<T> xk = pv.Mean + pv.Rel[k], edge = pv.Rel[j] - pv.Rel[k];
      const Vec3<T> df = glm::cross(edge, foot);
      const T t =
        glm::dot(df, df) > T(0) ? -glm::dot(glm::cross(xk, foot), df) / glm::dot(df, df) : T(0);
      best = { foot, pv.Rel[k] + std::min(T(1), std::max(T(0), t)) * edge };
    }
  }
  if (inside)
  {
    best = { w, w * (h / glm::dot(w, towardsPlane)) - pv.Mean, true };
  }
  return best;
}

/// A region is a sliver along the rim of an axis's hemisphere when its highest elevation above
/// that rim is below this fraction of its angular radius: it is then integrated in elevation
/// about that axis (the surface normal for a sliver above the horizon, the source's normal for
/// a point near its plane), where polar coordinates about its centre would meet it in
/// intervals spanning many orders of magnitude (a thin region seen from its middle).
template <typename T>
constexpr T kSliverRatio = T(0.25);

/// The polar axis polygonCone() integrates about (see there), and how.
template <typename T>
struct PolygonAxis
{
  PlanePoint<T> Point;
  bool Elevation = false, OnNormal = false, Needle = false;
};

template <typename T>
inline PolygonAxis<T> choosePolygonAxis(const PolygonView<T>& pv, const Vec3<T>& towardsPlane,
  const Vec3<T>& w, T n, const Vec3<T>& normal)
{
  const T h = glm::dot(towardsPlane, pv.Mean);
  bool central = true;
  T radius = 0;
  for (int k = 0; k < pv.Count; ++k)
  {
    central = central && glm::dot(pv.W, pv.Unit[k]) > T(0);
    radius = std::max(radius, angleBetween(pv.W, pv.Unit[k]));
  }
  const PlanePoint<T> foot{ towardsPlane, h * towardsPlane - pv.Mean };
  PolygonAxis<T> a;
  a.Point = central ? PlanePoint<T>{ pv.W, Vec3<T>(0) } : foot;
  a.Elevation = !central;
  // The highest elevations above the two rims (at the points nearest each axis).
  const T eT = std::asin(std::min(
    T(1), glm::dot(towardsPlane, nearestOnPolygon(pv, towardsPlane, towardsPlane, h).Direction)));
  const T eN = std::asin(std::max(T(-1),
    std::min(T(1), glm::dot(normal, nearestOnPolygon(pv, normal, towardsPlane, h).Direction))));
  const bool sliverT = eT < kSliverRatio<T> * radius, sliverN = eN < kSliverRatio<T> * radius;
  if (sliverT || sliverN)
  {
    a.OnNormal = sliverN && (!sliverT || eN < eT);
    a.Elevation = true;
    a.Point = a.OnNormal ? PlanePoint<T>{ normal, Vec3<T>(0) } : foot;
  }
  else if (n > T(0) && w != Vec3<T>(0))
  {
    const PlanePoint<T> q = nearestOnPolygon(pv, w, towardsPlane, h);
    T size = 0;
    bool nearAxis = true;
    for (int k = 0; k < pv.Count; ++k)
    {
      size = std::max(size, angleBetween(q.Direction, pv.Unit[k]));
      nearAxis = nearAxis && glm::dot(q.Direction, pv.Unit[k]) > T(0);
    }
    a.Needle =
      nearAxis && size > kNeedleRatio<T> * lobeDecay(n, glm::dot(w, q.Direction), q.AtAxis);
    a.Elevation = a.Needle ? false : a.Elevation;
    a.Point = a.Needle ? q : a.Point;
  }
  return a;
}

/// The polygon's directions as a cone region. Its polar axis is: in elevation, the surface
/// normal N (a sliver above the horizon) or the plane's normal t (a sliver along the plane:
/// the point near it), whichever the polygon hugs more closely when either is a sliver; else
/// the point nearest the lobe's axis w when the lobe is narrow there (and the polygon lies
/// within 90° of it); else the vertices' mean when all vertices lie within 90° of it; else t in
/// elevation (a polygon filling most of the hemisphere). The bounds are its edges' great
/// circles: a clipped edge's from its exact normal; the others from the plane's offsets g (the
/// plane at distance h), about a point x_a of the plane
///   A = det(x_k, x_{k+1}, x_a)/(|x_k × x_{k+1}||x_a|) = h t·((g_{k+1} − g_k) × (g_a − g_k))/…,
/// so that a small or thin polygon's bounds keep its own precision. The breaks are its vertices
/// and, about an axis beside a narrow lobe, graded breaks at the lobe's azimuth.
template <typename T>
inline ConeRegion<T> polygonCone(const PolygonView<T>& pv, const Vec3<T>& towardsPlane,
  const Vec3<T>& w, T n, const Vec3<T>& normal)
{
  const T h = glm::dot(towardsPlane, pv.Mean);
  const PolygonAxis<T> a = choosePolygonAxis(pv, towardsPlane, w, n, normal);
  const PlanePoint<T>& axis = a.Point;
  ConeRegion<T> r;
  r.Axis = axis.Direction;
  r.Elevation = a.Elevation;
  completeFrame(r.Axis, r.E1, r.E2);
  const T xa = glm::length(pv.Mean + axis.Offset);
  for (int k = 0; k < pv.Count; ++k)
  {
    const int j = (k + 1) % pv.Count;
    const Vec3<T> edge = pv.Rel[j] - pv.Rel[k];
    const Vec3<T> c = glm::cross(pv.Mean + pv.Rel[k], edge);
    const T cl = glm::length(c);
    if (pv.Clip[k] != Vec3<T>(0))
    {
      r.addBound(pv.Clip[k], glm::dot(pv.Clip[k], r.Axis)); // in its clipping plane: exact
    }
    else if (cl > T(0))
    {
      const T det = h * glm::dot(towardsPlane, glm::cross(edge, axis.Offset - pv.Rel[k]));
      r.addBound(c / cl, a.OnNormal ? glm::dot(c / cl, normal) : det / (cl * xa));
    }
    // About a point of the plane (x_a ⊥ E1, E2) the offsets give the azimuth.
    r.addBreak(a.OnNormal ? pv.Unit[k] : pv.Rel[k] - axis.Offset);
  }
  if (n > T(0) && w != Vec3<T>(0))
  {
    r.Peak = w;
    r.PeakWidth = T(1) / std::sqrt(n + T(1));
  }
  if (a.Needle)
  {
    r.addAxisBreaks(T(1e-9));
  }
  else if (a.Elevation && r.PeakWidth > T(0))
  {
    // A narrow lobe seen from the axis: its width in azimuth is its width over cos(elevation).
    const T wx = glm::dot(w, r.E1), wy = glm::dot(w, r.E2), flat = std::hypot(wx, wy);
    if (flat > T(0))
    {
      r.addGradedBreaks(std::atan2(wy, wx), r.PeakWidth / std::max(flat, r.PeakWidth));
    }
  }
  return r;
}

/// The corners of cap(c, α) ∩ {n·ω ≥ 0} ∩ {w·ω ≥ 0} (w optional): where each great circle crosses
/// the rim (n·c cos α + β cos(φ − φ_n) sin α = 0) and where the two cross inside the cap.
template <typename T>
inline int capCorners(const Vec3<T>& c, T alpha, const Vec3<T>& n, const Vec3<T>* w, Vec3<T>* out)
{
  Vec3<T> e1, e2;
  completeFrame(c, e1, e2);
  const T ca = std::cos(alpha), sa = std::sin(alpha);
  int count = 0;
  for (const Vec3<T>* m : { &n, w })
  {
    const T bx = m ? glm::dot(*m, e1) : T(0), by = m ? glm::dot(*m, e2) : T(0);
    const T beta = std::hypot(bx, by);
    const T arg = beta > T(0) ? -glm::dot(*m, c) * ca / (beta * sa) : T(2);
    for (T side : { T(1), T(-1) })
    {
      if (std::fabs(arg) <= T(1))
      {
        const T phi = std::atan2(by, bx) + side * std::acos(arg);
        out[count++] = ca * c + sa * (std::cos(phi) * e1 + std::sin(phi) * e2);
      }
    }
  }
  const Vec3<T> x = w ? safeNormalize(glm::cross(n, *w)) : Vec3<T>(0);
  for (const Vec3<T>& corner : { x, -x })
  {
    if (corner != Vec3<T>(0) && glm::dot(corner, c) >= ca)
    {
      out[count++] = corner;
    }
  }
  return count;
}

/// The point of cap(c, α) ∩ {n·ω ≥ 0} (∩ {w·ω ≥ 0} when bounded) nearest the lobe's axis w:
/// w itself, the rim's point towards w, w's foot on the horizon, or a corner.
template <typename T>
inline Vec3<T> nearestOnCap(const Vec3<T>& c, T alpha, const Vec3<T>& n, const Vec3<T>& w,
  bool lobeBound, const Vec3<T>* corners, int nCorners)
{
  const T ca = std::cos(alpha), sa = std::sin(alpha), slack = T(1e-12);
  auto valid = [&](const Vec3<T>& x)
  {
    return x != Vec3<T>(0) && glm::dot(x, c) >= ca - slack && glm::dot(n, x) >= -slack &&
      (!lobeBound || glm::dot(w, x) >= -slack);
  };
  // w's feet on the rim and on the horizon; where w is (nearly) the circle's pole its foot is
  // rounding noise: any point of the rim serves (all are as far), none of the horizon's.
  const T tiny = T(64) * std::numeric_limits<T>::epsilon();
  const Vec3<T> toRim = w - glm::dot(w, c) * c, toHorizon = w - glm::dot(w, n) * n;
  Vec3<T> e1, e2;
  completeFrame(c, e1, e2);
  const Vec3<T> rim = ca * c + sa * (glm::length(toRim) > tiny ? safeNormalize(toRim) : e1);
  Vec3<T> candidates[8] = { w, rim,
    glm::length(toHorizon) > tiny ? safeNormalize(toHorizon) : Vec3<T>(0) };
  int count = 3;
  for (int k = 0; k < nCorners && count < 8; ++k)
  {
    candidates[count++] = corners[k];
  }
  Vec3<T> best(0);
  for (int k = 0; k < count; ++k)
  {
    const bool better = best == Vec3<T>(0) || glm::dot(w, candidates[k]) > glm::dot(w, best);
    best = valid(candidates[k]) && better ? candidates[k] : best;
  }
  return best;
}

/// The sphere's visible directions, cap(c, α) cut by the horizon and (lobeBound) the lobe's zero,
/// as a cone region: about the cap's centre, or about the point nearest the lobe's axis when
/// the lobe is narrow across the cap (the cap then a bound of its own, C = cos α).
template <typename T>
inline ConeRegion<T> sphereCone(
  const Vec3<T>& c, T alpha, const Vec3<T>& n, const Vec3<T>& w, bool lobeBound, T shininess)
{
  Vec3<T> corners[6];
  const int nc = capCorners(c, alpha, n, lobeBound ? &w : nullptr, corners);
  const T ca = std::cos(alpha), sa = std::sin(alpha);
  const Vec3<T> q = w != Vec3<T>(0) ? nearestOnCap(c, alpha, n, w, lobeBound, corners, nc) : w;
  // The whole cap within 90° of q, so that every meridian from q crosses each bound once.
  const bool needle = q != Vec3<T>(0) && shininess > T(0) && glm::dot(q, c) >= sa &&
    angleBetween(q, c) + alpha > kNeedleRatio<T> * lobeDecay(shininess, glm::dot(w, q), q == w);
  ConeRegion<T> r;
  r.Axis = needle ? q : c;
  completeFrame(r.Axis, r.E1, r.E2);
  r.CapAngle = needle ? kPi<T> / T(2) : alpha;
  r.addBound(n, glm::dot(n, r.Axis));
  if (lobeBound)
  {
    r.addBound(w, glm::dot(w, r.Axis));
  }
  if (needle)
  {
    r.addBound(c, glm::dot(c, r.Axis), ca, sa);
    r.addAxisBreaks(T(1e-9));
  }
  if (shininess > T(0) && w != Vec3<T>(0))
  {
    r.Peak = w;
    r.PeakWidth = T(1) / std::sqrt(shininess + T(1));
  }
  for (int k = 0; k < nc; ++k)
  {
    r.addBreak(corners[k]);
  }
  return r;
}

} // namespace phong
