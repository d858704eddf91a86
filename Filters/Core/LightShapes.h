// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file LightShapes.h
 * \brief Distributed light sources, sphere and rectangle, for the Phong equation of
 *        PhongLighting.h, in plain C++17 + GLM (no VTK). docs/distributed-lights.md derives it.
 *
 * Each emitting point acts as a point light; integrated over the part of the source the shaded
 * point sees (emitting side only, no occlusion), with radiance Le = Ip / A (A = 4|u × v| for the
 * rectangle, π r² for the sphere: the far field of the point light of the same Ip on the axis):
 *
 *   diffuse  = kd·Cd · Le ∫ max(N·ω, 0) dω,    specular = ks·Cs · Le ∫ [N·ω > 0] spec(ω) dω,
 *
 * spec the equation's own lobe, max(R_ω·V, 0)^n = max(ω·R_V, 0)^n with R_V = 2(N·V)N − V
 * (Phong) or max(N·H, 0)^n (Blinn). shapeFactors() gives the two integrals times Le / Ip;
 * shapeTerms() multiplies by the light's Ip, for the caller to weight by kd·Cd and ks·Cs as
 * shade() does its point lights. Fall-off is in the solid angle: the light's Attenuation and
 * cone play no part.
 *
 * Exact where a closed form exists: the diffuse terms always (Lambert's polygon formula after
 * clipping to the horizon, in the form whose rounding is smallest; the sphere's cap cut by the
 * horizon), the rectangle's Phong lobe for a whole n when Arvo's moments (LightShapeMoments.h)
 * hold the tolerance by their running rounding bound (they cancel when the lobe's axis is far
 * outside the source). The rest (the sphere's lobes, Blinn, n not whole) by adaptive
 * Gauss–Kronrod over the visible directions (LightShapeQuadrature.h, LightShapeRegions.h), to
 * ShapeOptions::Tolerance relative; or, on the bounded-absolute path a renderer may take
 * (ShapeOptions::AbsoluteTolerance > 0), to that fraction of Le·Ω, some ten times faster.
 *
 * Templates on the scalar type (float, double, long double; not Float4 lanes: the clipping and
 * the adaptive quadrature branch per point). Inputs are in one frame, N and V unit vectors
 * (others are normalised; zero stays zero); pass camera-relative positions: only P − p is used,
 * so a translated scene gives the same bits when the difference is exact. The scene is scaled
 * by a power of two before anything is squared, so every finite input gives finite factors
 * (saturated at the largest finite value where the true one exceeds it), and a status instead
 * of NaN: u ∥ v, r ≤ 0 (Degenerate), NaN or Inf (NotFinite), n < 0 or NaN (BadShininess).
 */
#pragma once

#include "LightShapeGeometry.h"
#include "LightShapeMoments.h"
#include "LightShapeQuadrature.h"
#include "LightShapeRegions.h"
#include "PhongLighting.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{

enum class ShapeStatus
{
  Ok,
  Degenerate,  ///< r ≤ 0, a zero half-edge, or u ∥ v (|û × v̂| ≤ 64 ε): no light
  NotFinite,   ///< a NaN or an infinity among the inputs (or P − p overflows): no light
  Directional, ///< a shaped light must be positional (shapeTerms() only): no light
  BadShininess ///< n < 0 or NaN: no light
};

/// How the specular factor was obtained.
enum class SpecularMethod
{
  None,       ///< not asked for, or nothing visible
  PointLight, ///< the shape is a point
  ClosedForm, ///< Arvo's moments (rectangle, Phong, whole n), Lambert's for n = 1, the solid
              ///< angle for n = 0
  Quadrature  ///< adaptive Gauss–Kronrod over the visible directions
};

template <typename T>
struct ShapeOptions
{
  /// Target relative error of the quadrature: its error estimate (QUADPACK's) is held within
  /// this; the stated bound, tested against the reference in TestLightShapes.
  T Tolerance = std::max(T(1e-10), T(1024) * std::numeric_limits<T>::epsilon());
  /// Arvo's closed form is used when its running rounding bound (polygonAxialMoment's Error:
  /// the recurrence's step-by-step error and the final sum's cancellation) is within this
  /// fraction of the moment; otherwise the quadrature.
  T ClosedFormTolerance = std::max(T(1e-13), T(64) * std::numeric_limits<T>::epsilon());
  /// The bounded-absolute path (0: off, the default): a specular factor may be off by up to
  /// this fraction of Le·Ω, Ω the source's solid angle (the sphere's whole cap, the
  /// rectangle's part above the horizon) — of what the shape adds at most with spec ≡ 1, about
  /// Ip/d² for a source at distance d. The quadrature then stops at this or at Tolerance
  /// relative, whichever is larger, and Arvo's closed form is taken whenever its rounding bound
  /// is within it: a renderer's choice (1e-4 of a full highlight is far below a 1/255 step),
  /// some ten times faster where the lobe misses the source. Diffuse factors are exact either way.
  T AbsoluteTolerance = 0;
  bool Specular = true; ///< false: the diffuse factor only (ks = 0)
};

/// The two integrals of a shape, per unit Ip: Diffuse = Le/Ip ∫ max(N·ω,0) dω,
/// Specular = Le/Ip ∫ [N·ω > 0] spec(ω) dω.
template <typename T>
struct ShapeFactors
{
  ShapeStatus Status = ShapeStatus::Ok;
  T Diffuse = 0;
  T Specular = 0;
  SpecularMethod Method = SpecularMethod::None;
  T SpecularError = 0; ///< the quadrature's error estimate, or the closed form's rounding bound
  int Evaluations = 0; ///< lobe evaluations (the quadrature's cost)
};

/// The specular lobe as a function of the incoming direction ω (unit), for one shaded point.
/// Near its axis the lobe is exp(n·log1p(−|ω − axis|²/2)): the cosine's distance from 1 is
/// kept exactly, so the lobe is as accurate at n = 1e4 as at n = 1 (cos^n itself would carry
/// n times the cosine's rounding).
template <typename T>
struct ShapeLobe
{
  SpecularModel Model = SpecularModel::Phong;
  T Shininess = 1;
  Vec3<T> N{ 0, 0, 1 }, V{ 0, 0, 1 };
  Vec3<T> Axis{ 0, 0, 1 }; ///< Phong: R_V = 2(N·V)N − V, normalised (zero when V is)

  ShapeLobe(SpecularModel model, T shininess, const Vec3<T>& n, const Vec3<T>& v)
    : Model(model)
    , Shininess(shininess)
    , N(n)
    , V(v)
    , Axis(safeNormalize(T(2) * glm::dot(n, v) * n - v))
  {
  }
  /// Whole n ≤ 2^16 by squaring (1 − h) instead (the bounded-absolute path: a relative error
  /// of n·u, 7e-12 at n = 1e4, for a third of the cost).
  int Squarings = 0;

  /// exp(n·log1p(−h)) for the cosine 1 − h; 0 for a cosine ≤ 0 (n = 0: 1, as pow(0, 0)).
  T power(T h) const
  {
    if (this->Shininess == T(0))
    {
      return T(1);
    }
    if (!(h < T(1)))
    {
      return T(0);
    }
    if (this->Squarings > 0)
    {
      T x = T(1) - h, r = T(1);
      for (int e = this->Squarings; e > 0; e >>= 1, x *= x)
      {
        r = (e & 1) ? r * x : r;
      }
      return r;
    }
    return std::exp(this->Shininess * std::log1p(-h));
  }
  T operator()(const Vec3<T>& w) const
  {
    if (this->Model == SpecularModel::Phong)
    {
      const Vec3<T> d = w - this->Axis;
      return this->Axis == Vec3<T>(0) ? this->power(T(1)) : this->power(T(0.5) * glm::dot(d, d));
    }
    const Vec3<T> s = w + this->V;
    const T l = glm::length(s);
    const Vec3<T> d = (l > T(0) ? s / l : Vec3<T>(0)) - this->N;
    return l > T(0) ? this->power(T(0.5) * glm::dot(d, d)) : this->power(T(1));
  }
};

/// The largest |component|.
template <typename T>
inline T maxAbs(const Vec3<T>& a)
{
  return std::max(std::fabs(a.x), std::max(std::fabs(a.y), std::fabs(a.z)));
}

/// Whether the shape is usable; Ok or why not. A rectangle's axes are compared by direction
/// (each divided by its largest component first), so that axes of any finite size are judged
/// alike: u ∥ v when |û × v̂| ≤ 64ε.
template <typename T>
inline ShapeStatus checkShape(const LightShape<T>& s)
{
  using std::isfinite;
  switch (s.Kind)
  {
    case LightShapeKind::Sphere:
      return !isfinite(s.Radius) ? ShapeStatus::NotFinite
                                 : (s.Radius > T(0) ? ShapeStatus::Ok : ShapeStatus::Degenerate);
    case LightShapeKind::Rectangle:
    {
      const Vec3<T>&u = s.AxisU, &v = s.AxisV;
      if (!isfinite(u.x) || !isfinite(u.y) || !isfinite(u.z) || !isfinite(v.x) || !isfinite(v.y) ||
        !isfinite(v.z))
      {
        return ShapeStatus::NotFinite;
      }
      const T mu = maxAbs(u), mv = maxAbs(v);
      if (!(mu > T(0) && mv > T(0)))
      {
        return ShapeStatus::Degenerate;
      }
      const Vec3<T> a = u / mu, b = v / mv;
      const T cross = glm::length(glm::cross(a, b)), eps = std::numeric_limits<T>::epsilon();
      return cross > T(64) * eps * glm::length(a) * glm::length(b) ? ShapeStatus::Ok
                                                                   : ShapeStatus::Degenerate;
    }
    default:
      return ShapeStatus::Ok;
  }
}

/// The inverse-square point light at c (relative to the shaded point): what the shapes tend to
/// as they shrink. Diffuse max(N·L,0)/d², specular spec(L)/d² where N·L > 0.
template <typename T>
inline ShapeFactors<T> pointFactors(
  const Vec3<T>& c, const Vec3<T>& n, const Vec3<T>& v, SpecularModel model, T shininess, bool spec)
{
  ShapeFactors<T> f;
  const T d = glm::length(c);
  if (!(d > T(0)))
  {
    return f; // the point sits on the light
  }
  const Vec3<T> l = c / d;
  const T NoL = glm::dot(n, l);
  if (!(NoL > T(0)))
  {
    return f;
  }
  const T att = T(1) / (d * d); // distanceAttenuation() with (0, 0, 1)
  f.Diffuse = att * NoL;
  if (spec)
  {
    f.Specular = att *
      (model == SpecularModel::Phong ? phongSpecular(n, l, v, NoL, shininess)
                                     : blinnPhongSpecular(n, l, v, shininess));
    f.Method = SpecularMethod::PointLight;
  }
  return f;
}

/// The sphere of radius r about c (relative to the shaded point).
template <typename T>
inline ShapeFactors<T> sphereFactors(
  T r, const Vec3<T>& c, const Vec3<T>& n, const ShapeLobe<T>& lobe, const ShapeOptions<T>& o)
{
  ShapeFactors<T> f;
  const T d = glm::length(c), z = glm::dot(n, c), area = kPi<T> * r * r;
  // Wholly above the horizon: exactly the point light's expression (π r² z/d³ / π r²).
  f.Diffuse = d > r && z >= r ? glm::dot(n, c / d) * (T(1) / (d * d))
                              : sphereProjectedSolidAngle(z, d, r) / area;
  if (!o.Specular || !(z > -r))
  {
    return f; // below the horizon: nothing (z ≤ −r)
  }
  Vec3<T> e1, e2;
  completeFrame(n, e1, e2);
  const Vec3<T> axis = d > T(0) ? c / d : e1; // at the centre: in the tangent plane (z/d = 0)
  const T alpha = d > r ? std::atan2(r, std::sqrt((d - r) * (d + r))) : kPi<T> / T(2);
  const bool lobeBound = lobe.Model == SpecularModel::Phong && lobe.Shininess > T(0);
  const ConeRegion<T> region = sphereCone(axis, alpha, n, lobe.Axis, lobeBound, lobe.Shininess);
  const T halfSine = std::sin(alpha / T(2)), cap = T(4) * kPi<T> * halfSine * halfSine;
  const Quadrature<T> q = integrateCone(region, lobe, o.Tolerance, o.AbsoluteTolerance * cap);
  f.Specular = q.Value / area;
  f.SpecularError = q.Error / area;
  f.Evaluations = q.Evaluations;
  f.Method = SpecularMethod::Quadrature;
  return f;
}

/// The quadrature's factors over a (clipped) polygon.
template <typename T>
inline void polygonQuadrature(const PolygonView<T>& pv, const Vec3<T>& towardsPlane, T area,
  const ShapeLobe<T>& lobe, const ShapeOptions<T>& o, T absTol, ShapeFactors<T>& f)
{
  const ConeRegion<T> region = polygonCone(pv, towardsPlane, lobe.Axis, lobe.Shininess, lobe.N);
  const Quadrature<T> q = integrateCone(region, lobe, o.Tolerance, absTol);
  f.Specular = q.Value / area;
  f.SpecularError = q.Error / area;
  f.Evaluations = q.Evaluations;
  f.Method = SpecularMethod::Quadrature;
}

/// The rectangle's Phong factor for a whole n: Arvo's moment over the part of the source on
/// the lobe's side, when its rounding bound holds the tolerance (absTol: the bounded-absolute
/// path's, per unit Le); else the quadrature.
template <typename T>
inline void rectanglePhong(const ConvexPolygon<T>& lit, const Vec3<T>& towardsPlane, T area,
  const ShapeLobe<T>& lobe, const ShapeOptions<T>& o, T absTol, ShapeFactors<T>& f)
{
  const PolygonView<T> pv = viewPolygon(splitWideEdges(clipPolygon(lit, lobe.Axis)));
  if (pv.Count == 0 || lobe.Axis == Vec3<T>(0))
  {
    return; // the source is behind the lobe
  }
  const T n = lobe.Shininess;
  if (n == T(1))
  {
    // ∫ (w·ω) dω is Lambert's projected solid angle about w: its stable forms (a sliver above
    // the lobe's zero, a point near the plane) where Arvo's sum cancels.
    f.Specular = std::max(T(0), polygonProjectedSolidAngle(pv, lobe.Axis, towardsPlane)) / area;
    f.Method = SpecularMethod::ClosedForm;
    return;
  }
  if (n == std::floor(n) && n <= T(1e6))
  {
    // The bounded-absolute path takes the powers as running products (counted in the bound).
    const bool products = absTol > T(0);
    const Moment<T> m = polygonAxialMoment(pv, lobe.Axis, static_cast<int>(n), products);
    const T bound = m.Error;
    if ((m.Value > T(0) && bound <= o.ClosedFormTolerance * m.Value) ||
      (absTol > T(0) && bound <= absTol))
    {
      f.Specular = std::max(T(0), m.Value) / area;
      f.SpecularError = bound / area;
      f.Method = SpecularMethod::ClosedForm;
      return;
    }
  }
  polygonQuadrature(pv, towardsPlane, area, lobe, o, absTol, f);
}

/// The rectangle about c (relative to the shaded point) with half-edges u, v.
template <typename T>
inline ShapeFactors<T> rectangleFactors(const Vec3<T>& u, const Vec3<T>& v, const Vec3<T>& c,
  const Vec3<T>& n, const ShapeLobe<T>& lobe, const ShapeOptions<T>& o)
{
  ShapeFactors<T> f;
  const Vec3<T> uv = glm::cross(u, v);
  const T area = T(4) * glm::length(uv);
  const Vec3<T> normal = uv / glm::length(uv);
  // In the source's plane or behind it: nothing. "In" includes the rounding of the height
  // (a few ulps of the sizes), where a corner could sit on the point itself.
  const T planeSlack =
    T(16) * std::numeric_limits<T>::epsilon() * (maxAbs(c) + maxAbs(u) + maxAbs(v));
  if (!(glm::dot(normal, c) < -planeSlack))
  {
    return f;
  }
  const ConvexPolygon<T> lit = clipPolygon(parallelogram(c, u, v), n);
  const PolygonView<T> pv = viewPolygon(splitWideEdges(lit));
  if (pv.Count == 0)
  {
    return f; // below the horizon
  }
  f.Diffuse = std::max(T(0), polygonProjectedSolidAngle(pv, n, -normal)) / area;
  if (!o.Specular)
  {
    return f;
  }
  if (lobe.Shininess == T(0))
  {
    f.Specular = polygonSolidAngle(pv) / area; // spec ≡ 1 for both models
    f.Method = SpecularMethod::ClosedForm;
  }
  else
  {
    const T absTol =
      o.AbsoluteTolerance > T(0) ? o.AbsoluteTolerance * polygonSolidAngle(pv) : T(0);
    if (lobe.Model == SpecularModel::Phong)
    {
      rectanglePhong(lit, -normal, area, lobe, o, absTol, f);
    }
    else
    {
      polygonQuadrature(pv, -normal, area, lobe, o, absTol, f);
    }
  }
  return f;
}

template <typename T>
inline bool finite3(const Vec3<T>& a)
{
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

/// A power of two within a factor 2 of m > 0 (1 for m = 0): scaling by it is exact.
template <typename T>
inline T powerOfTwoNear(T m)
{
  int e = 0;
  std::frexp(m, &e);
  return m > T(0) ? std::ldexp(T(1), e) : T(1);
}

/// Below this size relative to its distance a source is its point limit (the shapes' terms
/// differ from it by (size/d)²·(1 + n²), nothing at any n that double can hold).
template <typename T>
constexpr T kPointLimit = T(1e-140);

/// The factors scale as 1/length²: evaluated for the scene divided by s, a power of two near
/// its largest length (exact), then divided by s² and saturated at the largest finite value, so
/// that no area or squared distance under- or overflows for any finite scene (a sphere of
/// radius 1e-200, a point 1e-200 from a source: the true factor then exceeds double's range).
/// A source below kPointLimit of its distance is its point limit (the rectangle's times its
/// emitter cosine).
template <typename T>
inline ShapeFactors<T> scaledFactors(const LightShape<T>& shape, const Vec3<T>& c, const Vec3<T>& n,
  const Vec3<T>& v, const ShapeLobe<T>& lobe, const ShapeOptions<T>& o)
{
  T m = maxAbs(c);
  m = shape.Kind == LightShapeKind::Sphere ? std::max(m, shape.Radius) : m;
  m = shape.Kind == LightShapeKind::Rectangle
    ? std::max(m, std::max(maxAbs(shape.AxisU), maxAbs(shape.AxisV)))
    : m;
  const T s = powerOfTwoNear(m);
  const Vec3<T> cs = c / s, us = shape.AxisU / s, vs = shape.AxisV / s;
  const T d = glm::length(cs), rs = shape.Radius / s;
  ShapeFactors<T> f;
  if (shape.Kind == LightShapeKind::Sphere && !(rs < kPointLimit<T> * d))
  {
    f = sphereFactors(rs, cs, n, lobe, o);
  }
  else if (shape.Kind == LightShapeKind::Rectangle &&
    !(glm::length(us) * glm::length(vs) < kPointLimit<T> * d * d))
  {
    f = rectangleFactors(us, vs, cs, n, lobe, o);
  }
  else
  {
    f = pointFactors(cs, n, v, lobe.Model, lobe.Shininess, o.Specular);
    if (shape.Kind == LightShapeKind::Rectangle) // one-sided: times the emitter cosine
    {
      const Vec3<T> ne = safeNormalize(glm::cross(us / maxAbs(us), vs / maxAbs(vs)));
      const T cosine = d > T(0) ? std::max(-glm::dot(ne, cs) / d, T(0)) : T(0);
      f.Diffuse *= cosine;
      f.Specular *= cosine;
    }
  }
  const T big = std::numeric_limits<T>::max();
  f.Diffuse = std::min(f.Diffuse / s / s, big);
  f.Specular = std::min(f.Specular / s / s, big);
  f.SpecularError = std::min(f.SpecularError / s / s, big);
  return f;
}

/// The checks shapeFactors() makes of its inputs, in the same order: Ok or why not.
template <typename T>
inline ShapeStatus shapeInputStatus(const LightShape<T>& shape, const Vec3<T>& lightPosition,
  const Vec3<T>& p, const Vec3<T>& n, const Vec3<T>& v, T shininess)
{
  ShapeStatus s = checkShape(shape);
  if (s == ShapeStatus::Ok &&
    !(finite3(lightPosition) && finite3(p) && finite3(n) && finite3(v) &&
      finite3(lightPosition - p)))
  {
    s = ShapeStatus::NotFinite;
  }
  if (s == ShapeStatus::Ok && !(shininess >= T(0)))
  {
    s = std::isnan(shininess) || shininess < T(0) ? ShapeStatus::BadShininess
                                                  : ShapeStatus::NotFinite;
  }
  if (s == ShapeStatus::Ok && !std::isfinite(shininess))
  {
    s = ShapeStatus::NotFinite;
  }
  return s;
}

/// The shape's diffuse and specular factors at point p with unit normal n and unit view
/// vector v (towards the eye), for a light at lightPosition: multiply by Ip·kd·Cd and Ip·ks·Cs.
template <typename T>
inline ShapeFactors<T> shapeFactors(const LightShape<T>& shape, const Vec3<T>& lightPosition,
  const Vec3<T>& p, const Vec3<T>& n, const Vec3<T>& v, SpecularModel model, T shininess,
  const ShapeOptions<T>& options = ShapeOptions<T>())
{
  ShapeFactors<T> f;
  f.Status = shapeInputStatus(shape, lightPosition, p, n, v, shininess);
  if (f.Status != ShapeStatus::Ok)
  {
    return f;
  }
  const Vec3<T> c = lightPosition - p; // camera-relative inputs: exact for nearby points
  // N and V are unit vectors; others are made so (zero stays zero), so that any finite input
  // gives finite factors (a zero V: Phong has no lobe axis, R_V = 0, and no highlight).
  const T eps = std::numeric_limits<T>::epsilon();
  const Vec3<T> nu = std::fabs(glm::dot(n, n) - T(1)) > T(8) * eps
    ? safeNormalize(n / std::max(maxAbs(n), std::numeric_limits<T>::min()))
    : n;
  const Vec3<T> vu = std::fabs(glm::dot(v, v) - T(1)) > T(8) * eps
    ? safeNormalize(v / std::max(maxAbs(v), std::numeric_limits<T>::min()))
    : v;
  if (nu == Vec3<T>(0))
  {
    return f; // no normal (a zero-area face, a point in no face): no light, as N·L = 0 gives
  }
  ShapeLobe<T> lobe(model, shininess, nu, vu);
  if (options.AbsoluteTolerance > T(0) && shininess == std::floor(shininess) &&
    shininess <= T(65536))
  {
    lobe.Squarings = static_cast<int>(shininess);
  }
  return scaledFactors(shape, c, nu, vu, lobe, options);
}

/// A light's diffuse and specular contributions at a point, Ip times shapeFactors(), for the
/// caller to weight: kd·Cd·Diffuse + ks·Cs·Specular. A point shape is the light as the point
/// equation sees it (its attenuation and cone, directional or not), so lights of every kind
/// go through one call; a shaped light must be positional.
template <typename T>
struct ShapeTerms
{
  ShapeStatus Status = ShapeStatus::Ok;
  Vec3<T> Diffuse{ 0 }, Specular{ 0 };
};

template <typename T>
inline ShapeTerms<T> shapeTerms(const Light<T>& light, const LightShape<T>& shape, const Vec3<T>& p,
  const Vec3<T>& n, const Vec3<T>& v, SpecularModel model, T shininess,
  const ShapeOptions<T>& options = ShapeOptions<T>())
{
  ShapeTerms<T> t;
  if (shape.Kind == LightShapeKind::Point)
  {
    Vec3<T> l;
    const T att = incidentLight(light, p, l);
    const T NoL = glm::dot(n, l);
    if (att > T(0) && NoL > T(0))
    {
      t.Diffuse = att * NoL * light.Color;
      const T spec = !options.Specular  ? T(0)
        : model == SpecularModel::Phong ? phongSpecular(n, l, v, NoL, shininess)
                                        : blinnPhongSpecular(n, l, v, shininess);
      t.Specular = att * spec * light.Color;
    }
    return t;
  }
  if (!light.Positional)
  {
    t.Status = ShapeStatus::Directional;
    return t;
  }
  const ShapeFactors<T> f = shapeFactors(shape, light.Position, p, n, v, model, shininess, options);
  t.Status = f.Status;
  t.Diffuse = f.Diffuse * light.Color;
  t.Specular = f.Specular * light.Color;
  return t;
}

} // namespace phong
