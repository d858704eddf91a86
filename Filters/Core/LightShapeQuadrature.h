// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file LightShapeQuadrature.h
 * \brief The quadrature of the distributed lights (LightShapes.h), no VTK: global adaptive
 *        Gauss–Kronrod (7, 15) or (3, 7) in one dimension, and the iterated integral over a
 *        region of directions bounded by a cone and by great circles, in polar coordinates
 *        about an axis (in ζ from it, or in the elevation above its rim). LightShapeRegions.h
 *        builds the regions of the sphere and the polygon.
 *
 * A region {ω : angle(ω, axis) ≤ α ≤ 90°, m_k·ω ≥ 0} meets each meridian from the axis in one
 * interval of polar angle ζ (a great circle crosses a quarter meridian at most once), so
 *   ∫ g dω = ∫_0^{2π} dφ ∫_{lo(φ)}^{hi(φ)} g(ω(ζ, φ)) sin ζ dζ,
 * with lo and hi smooth between the azimuths of the region's corners, where the outer integral
 * is split. Each meridian's bound comes from m·ω = A cos ζ + B(φ) sin ζ with A = m·axis given
 * by the caller, so that a small region is bounded to its own relative precision.
 */
#pragma once

#include "LightShapeGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{

/// A value with QUADPACK's error estimate and the number of integrand evaluations.
template <typename T>
struct Quadrature
{
  T Value = 0;
  T Error = 0;
  int Evaluations = 0;
  bool Converged = true;
};

/// A Gauss–Kronrod rule's value and QUADPACK's error estimate from its sums on [−1, 1] (Kronrod,
/// Gauss, and asc = Σ w|f − mean|), scaled by the half-width.
template <typename T>
inline Quadrature<T> kronrodEstimate(T kronrod, T gauss, T asc, T half, int evaluations)
{
  Quadrature<T> q;
  q.Value = kronrod * half;
  q.Evaluations = evaluations;
  asc *= std::fabs(half);
  T err = std::fabs((kronrod - gauss) * half);
  if (asc != T(0) && err != T(0))
  {
    const T ratio = std::min(T(1), T(200) * err / asc);
    err = asc * ratio * std::sqrt(ratio); // QUADPACK's (200 |K − G| / asc)^1.5
  }
  q.Error = std::max(err, T(50) * std::numeric_limits<T>::epsilon() * std::fabs(q.Value));
  return q;
}

/// One Gauss–Kronrod (7, 15) rule on [a, b] (Piessens et al., QUADPACK's qk15): the Kronrod
/// value and the error estimate resasc·min(1, (200|K − G|/resasc)^1.5).
template <typename T, typename F>
inline Quadrature<T> gaussKronrod15(F& f, T a, T b)
{
  static const long double xgk[8] = { 0.991455371120812639206854697526329L,
    0.949107912342758524526189684047851L, 0.864864423359769072789712788640926L,
    0.741531185599394439863864773280788L, 0.586087235467691130294144845693013L,
    0.405845151377397166906606412076961L, 0.207784955007898467600689403773245L, 0.0L };
  static const long double wgk[8] = { 0.022935322010529224963732008058970L,
    0.063092092629978553290700663189204L, 0.104790010322250183839876322541518L,
    0.140653259715525918745189590510238L, 0.169004726639267902826583426598550L,
    0.190350578064785409913256402421014L, 0.204432940075298892414161999234649L,
    0.209482141084727828012999174891714L };
  static const long double wg[4] = { 0.129484966168869693270611432679082L,
    0.279705391489276667901467771423780L, 0.381830050505118944950369775488975L,
    0.417959183673469387755102040816327L };
  const T centre = T(0.5) * (a + b), half = T(0.5) * (b - a);
  T fv[15];
  fv[7] = f(centre);
  for (int j = 0; j < 7; ++j)
  {
    const T dx = half * T(xgk[j]);
    fv[j] = f(centre - dx);
    fv[14 - j] = f(centre + dx);
  }
  T kronrod = T(wgk[7]) * fv[7], gauss = T(wg[3]) * fv[7];
  for (int j = 0; j < 7; ++j)
  {
    kronrod += T(wgk[j]) * (fv[j] + fv[14 - j]);
    if (j % 2 == 1)
    {
      gauss += T(wg[j / 2]) * (fv[j] + fv[14 - j]); // the Gauss nodes are xgk[1], [3], [5], 0
    }
  }
  const T mean = T(0.5) * kronrod;
  T asc = T(wgk[7]) * std::fabs(fv[7] - mean);
  for (int j = 0; j < 7; ++j)
  {
    asc += T(wgk[j]) * (std::fabs(fv[j] - mean) + std::fabs(fv[14 - j] - mean));
  }
  return kronrodEstimate(kronrod, gauss, asc, half, 15);
}

/// The (3, 7) Gauss–Kronrod pair, the bounded-absolute path's rule (ShapeOptions::
/// AbsoluteTolerance): seven evaluations a piece, where a few digits will do; the same error
/// estimate as gaussKronrod15().
template <typename T, typename F>
inline Quadrature<T> gaussKronrod7(F& f, T a, T b)
{
  static const long double xk[3] = { 0.9604912687080202834235070926290800L,
    0.7745966692414833770358530799564799L, 0.4342437493468025580020715028446278L };
  static const long double wk[4] = { 0.1046562260264672651938238571920730L,
    0.2684880898683334407285692806667096L, 0.4013974147759622229050518186184319L,
    0.4509165386584741423451100870455709L };
  const T centre = T(0.5) * (a + b), half = T(0.5) * (b - a);
  T fv[7];
  fv[3] = f(centre);
  for (int j = 0; j < 3; ++j)
  {
    const T dx = half * T(xk[j]);
    fv[j] = f(centre - dx);
    fv[6 - j] = f(centre + dx);
  }
  T kronrod = T(wk[3]) * fv[3];
  for (int j = 0; j < 3; ++j)
  {
    kronrod += T(wk[j]) * (fv[j] + fv[6 - j]);
  }
  const T gauss = T(8.0L / 9.0L) * fv[3] + T(5.0L / 9.0L) * (fv[1] + fv[5]);
  const T mean = T(0.5) * kronrod;
  T asc = T(wk[3]) * std::fabs(fv[3] - mean);
  for (int j = 0; j < 3; ++j)
  {
    asc += T(wk[j]) * (std::fabs(fv[j] - mean) + std::fabs(fv[6 - j] - mean));
  }
  return kronrodEstimate(kronrod, gauss, asc, half, 7);
}

constexpr int kMaxQuadratureIntervals = 200;

/// ∫ f over the pieces [breaks_0, breaks_1], …, [breaks_{n−2}, breaks_{n−1}], globally
/// adaptive: the interval of largest estimated error is halved until the estimates sum to at
/// most max(relTol·|value|, absTol), or maxIntervals intervals exist. Each piece by the (7, 15)
/// pair, or the (3, 7) one when `coarse`.
template <typename T, typename F>
inline Quadrature<T> integrateAdaptive(
  F& f, const T* breaks, int nBreaks, T relTol, T absTol, int maxIntervals, bool coarse = false)
{
  auto rule = [&f, coarse](T a, T b)
  { return coarse ? gaussKronrod7(f, a, b) : gaussKronrod15(f, a, b); };
  struct Interval // no initialisers: the array is not zeroed on every call
  {
    T A, B, Value, Error;
  };
  Interval iv[kMaxQuadratureIntervals];
  const int cap = std::min(maxIntervals, kMaxQuadratureIntervals);
  int count = 0, evaluations = 0;
  auto set = [&](int i, T a, T b)
  {
    const Quadrature<T> q = rule(a, b);
    iv[i] = { a, b, q.Value, q.Error };
    evaluations += q.Evaluations;
  };
  for (int i = 0; i + 1 < nBreaks && count < cap; ++i)
  {
    set(count++, breaks[i], breaks[i + 1]);
  }
  Quadrature<T> total;
  for (;;)
  {
    T value = 0, error = 0;
    int worst = -1;
    for (int i = 0; i < count; ++i)
    {
      value += iv[i].Value;
      error += iv[i].Error;
      worst = worst < 0 || iv[i].Error > iv[worst].Error ? i : worst;
    }
    total.Value = value;
    total.Error = error;
    if (!(error > std::max(relTol * std::fabs(value), absTol)) || worst < 0)
    {
      break;
    }
    const Interval w = iv[worst];
    const T mid = T(0.5) * (w.A + w.B);
    if (count >= cap || !(mid > w.A && mid < w.B))
    {
      total.Converged = false; // no room left, or the interval is one ulp wide
      break;
    }
    set(worst, w.A, mid);
    set(count++, mid, w.B);
  }
  total.Evaluations = evaluations;
  return total;
}

/// m·ω ≥ C in the region's polar frame, m·ω = A cos ζ + (Bx cos φ + By sin φ) sin ζ: a great
/// circle (C = 0) or a cap of half-angle α about m (C = cos α, S = sin α).
template <typename T>
struct ConeBound
{
  T A = 0, Bx = 0, By = 0, C = 0, S = 0;
};

constexpr int kMaxConeBounds = kMaxPolygonVertices + 3;
constexpr int kMaxConeBreaks = 2 * kMaxConeBounds + 24;

/// The directions within CapAngle (≤ π/2) of Axis that satisfy every bound; Breaks are the
/// azimuths (about Axis, from E1 towards E2) of its corners, where lo(φ), hi(φ) have kinks.
template <typename T>
struct ConeRegion
{
  Vec3<T> Axis{ 0, 0, 1 }, E1{ 1, 0, 0 }, E2{ 0, 1, 0 };
  T CapAngle = kPi<T> / T(2);
  /// The inner variable is the elevation ε = π/2 − ζ above the rim of Axis's hemisphere (then
  /// CapAngle is π/2): for regions that hug that rim (a point near the source's plane, a sliver
  /// above the horizon), whose ends in ζ would round by an ulp of π/2 each.
  bool Elevation = false;
  /// A narrow lobe's axis and angular width (0: none): each meridian's interval gets graded
  /// breaks at its point nearest the axis, where the lobe peaks along it.
  Vec3<T> Peak{ 0 };
  T PeakWidth = 0;
  ConeBound<T> Bounds[kMaxConeBounds];
  int NumberOfBounds = 0;
  T Breaks[kMaxConeBreaks] = {};
  int NumberOfBreaks = 0;

  /// m·ω ≥ c (s = √(1 − c²) for c ≠ 0); a = m·Axis, which callers may give more precisely.
  void addBound(const Vec3<T>& m, T a, T c = 0, T s = 0)
  {
    if (this->NumberOfBounds < kMaxConeBounds)
    {
      this->Bounds[this->NumberOfBounds++] = { a, glm::dot(m, this->E1), glm::dot(m, this->E2), c,
        s };
    }
  }
  void addBreakAngle(T phi)
  {
    if (this->NumberOfBreaks < kMaxConeBreaks)
    {
      this->Breaks[this->NumberOfBreaks++] = phi;
    }
  }
  /// Breaks at φ and φ ± scale·4^k up to a half turn: the intervals next to a peak of width
  /// ~scale in azimuth (a narrow lobe seen from an axis beside it) are no wider than their
  /// distance from it, so the rule cannot step over it.
  void addGradedBreaks(T phi, T scale)
  {
    if (!(scale > T(0)) || !(scale < T(0.5)))
    {
      return;
    }
    this->addBreakAngle(phi);
    for (T s = scale; s < kPi<T> && this->NumberOfBreaks + 2 <= kMaxConeBreaks; s *= T(4))
    {
      this->addBreakAngle(phi - s);
      this->addBreakAngle(phi + s);
    }
  }
  void addBreak(const Vec3<T>& direction)
  {
    const T x = glm::dot(direction, this->E1), y = glm::dot(direction, this->E2);
    if (x != T(0) || y != T(0))
    {
      this->addBreakAngle(std::atan2(y, x));
    }
  }
  /// Where a bound through the axis turns from admitting the meridians to excluding them
  /// (B(φ) = 0): kinks of lo and hi when the axis is on the region's boundary.
  void addAxisBreaks(T tolerance)
  {
    for (int k = 0; k < this->NumberOfBounds; ++k)
    {
      const ConeBound<T>& b = this->Bounds[k];
      if (std::fabs(b.A - b.C) <= tolerance && (b.Bx != T(0) || b.By != T(0)))
      {
        const T phi = std::atan2(b.By, b.Bx);
        this->addBreakAngle(phi + kPi<T> / T(2));
        this->addBreakAngle(phi - kPi<T> / T(2));
      }
    }
  }
};

/// An orthonormal pair completing the unit vector a to a right-handed frame (e1 × e2 = a).
template <typename T>
inline void completeFrame(const Vec3<T>& a, Vec3<T>& e1, Vec3<T>& e2)
{
  const Vec3<T> helper = std::fabs(a.x) < T(0.6)
    ? Vec3<T>(1, 0, 0)
    : (std::fabs(a.y) < T(0.6) ? Vec3<T>(0, 1, 0) : Vec3<T>(0, 0, 1));
  e1 = glm::normalize(glm::cross(helper, a));
  e2 = glm::cross(a, e1);
}

/// The meridian at azimuth φ meets the region in [lo, hi] (empty: lo ≥ hi), in ζ, or in the
/// elevation ε = π/2 − ζ when r.Elevation. A great circle m·ω = A cos ζ + B sin ζ ≥ 0 with
/// A ≥ 0 holds up to ζ = atan2(A, −B) (from ε = atan2(−B, A)) when B < 0; with A < 0 from
/// ζ = atan2(−A, B) (up to ε = atan2(B, −A)) when B > 0, and nowhere otherwise. A cap meets
/// the meridian's plane in the arc about atan2(B, A) (ε: atan2(A, B)) of half-width
/// atan2(√(S² − D²), C), D = m·(Axis × e(φ)): no cos α near 1 is inverted. Each end comes
/// from one atan2 of two products, so that in the variable that is small at it (ε next to
/// the rim) it keeps its relative precision.
template <typename T>
inline void meridianInterval(const ConeRegion<T>& r, T cphi, T sphi, T& lo, T& hi)
{
  lo = 0;
  hi = r.Elevation ? kPi<T> / T(2) : r.CapAngle;
  // Great circles: each end is atan(t) of a ratio t ≥ 0 (atan2 of a positive pair), so the
  // bounds compare by their ratios and one arctangent per end is taken, at the end.
  const T inf = std::numeric_limits<T>::infinity();
  T tLo = 0, tHi = inf;
  bool empty = false;
  for (int k = 0; k < r.NumberOfBounds && !empty; ++k)
  {
    const ConeBound<T>& b = r.Bounds[k];
    const T bphi = b.Bx * cphi + b.By * sphi;
    if (b.C != T(0))
    {
      const T dperp = std::fabs(b.By * cphi - b.Bx * sphi);
      const T s2 = (b.S - dperp) * (b.S + dperp);
      const T half = std::atan2(std::sqrt(std::max(s2, T(0))), b.C);
      const T centre = r.Elevation ? std::atan2(b.A, bphi) : std::atan2(bphi, b.A);
      empty = !(s2 >= T(0));
      lo = std::max(lo, centre - half);
      hi = std::min(hi, centre + half);
    }
    else if (r.Elevation)
    {
      // A sin ε + B cos ε ≥ 0: from ε = atan(−B/A) (A > 0), up to atan(B/−A) (A < 0).
      if (b.A > T(0))
      {
        tLo = bphi < T(0) ? std::max(tLo, -bphi / b.A) : tLo;
      }
      else
      {
        empty = b.A < T(0) ? !(bphi > T(0)) : bphi < T(0);
        tHi = b.A < T(0) ? std::min(tHi, bphi / -b.A) : tHi;
      }
    }
    else if (b.A >= T(0))
    {
      tHi = bphi < T(0) ? std::min(tHi, b.A / -bphi) : tHi; // A cos ζ + B sin ζ ≥ 0
    }
    else
    {
      empty = !(bphi > T(0));
      tLo = std::max(tLo, -b.A / bphi);
    }
  }
  if (empty)
  {
    hi = lo;
    return;
  }
  lo = tLo > T(0) ? std::max(lo, std::atan(tLo)) : lo;
  hi = tHi < inf ? std::min(hi, std::atan(tHi)) : hi;
}

constexpr int kMaxMeridianBreaks = 24;

/// A meridian's pieces [lo, …, hi]: when a lobe of width w < (hi − lo)/8 is set (Peak), graded
/// breaks at ζ* ± w·4^k about the meridian's point nearest the lobe's axis (clamped to the
/// interval), so that no rule steps over the peak (a Kronrod rule can miss a peak far narrower
/// than its nodes' spacing and report a small error). Returns the number of breaks.
template <typename T>
inline int meridianBreaks(const ConeRegion<T>& r, const Vec3<T>& e, T lo, T hi, T* ends)
{
  int count = 0;
  ends[count++] = lo;
  const T w = r.PeakWidth;
  if (w > T(0) && T(8) * w < hi - lo)
  {
    const T px = glm::dot(r.Peak, e), pa = glm::dot(r.Peak, r.Axis);
    const T at = std::min(hi, std::max(lo, r.Elevation ? std::atan2(pa, px) : std::atan2(px, pa)));
    T below[kMaxMeridianBreaks / 2];
    int nb = 0;
    for (T s = w; at - s > lo && nb < kMaxMeridianBreaks / 2 - 1; s *= T(4))
    {
      below[nb++] = at - s;
    }
    for (int i = nb - 1; i >= 0; --i)
    {
      ends[count++] = below[i];
    }
    if (at > lo && at < hi)
    {
      ends[count++] = at;
    }
    for (T s = w; at + s < hi && count < kMaxMeridianBreaks - 1; s *= T(4))
    {
      ends[count++] = at + s;
    }
  }
  ends[count++] = hi;
  return count;
}

/// ∫_region g(ω) dω to the relative tolerance relTol or the absolute absTol > 0 (then by the
/// (3, 7) rule), whichever is larger (the outer integral's estimate plus each meridian's: g ≥ 0, so
/// the errors add to at most that much of the result). g must be smooth inside the region. In
/// elevation the inner integral is ∫ g(sin ε·Axis + cos ε·e(φ)) cos ε dε.
template <typename T, typename G>
inline Quadrature<T> integrateCone(const ConeRegion<T>& r, G& g, T relTol, T absTol = T(0))
{
  T breaks[kMaxConeBreaks + 1];
  int nb = 0;
  const T twoPi = T(2) * kPi<T>;
  for (int i = 0; i < r.NumberOfBreaks; ++i)
  {
    const T b = r.Breaks[i] < T(0) ? r.Breaks[i] + twoPi : r.Breaks[i];
    breaks[nb++] = std::min(std::max(b, T(0)), twoPi);
  }
  std::sort(breaks, breaks + nb);
  if (nb == 0)
  {
    breaks[nb++] = 0;
  }
  breaks[nb] = breaks[0] + twoPi; // the pieces wrap around once
  ++nb;
  int inner = 0;
  // Each meridian to a quarter of the tolerance: its absolute share is absTol/(4·2π) per
  // radian of azimuth, which the outer integral adds up to absTol/4. With an absolute
  // tolerance, the (3, 7) rule.
  const T innerAbs = absTol / (T(4) * twoPi);
  const bool coarse = absTol > T(0);
  auto meridian = [&](T phi)
  {
    const T cphi = std::cos(phi), sphi = std::sin(phi);
    T lo, hi;
    meridianInterval(r, cphi, sphi, lo, hi);
    if (!(lo < hi))
    {
      return T(0);
    }
    const Vec3<T> e = cphi * r.E1 + sphi * r.E2;
    auto radial = [&](T zeta)
    {
      const T s = std::sin(zeta), c = std::cos(zeta);
      return r.Elevation ? g(s * r.Axis + c * e) * c : g(c * r.Axis + s * e) * s;
    };
    T ends[kMaxMeridianBreaks];
    const int ne = meridianBreaks(r, e, lo, hi, ends);
    const Quadrature<T> q =
      integrateAdaptive(radial, ends, ne, relTol / T(4), innerAbs, 60, coarse);
    inner += q.Evaluations;
    return q.Value;
  };
  Quadrature<T> q =
    integrateAdaptive(meridian, breaks, nb, relTol / T(2), absTol / T(2), 120, false);
  q.Evaluations = inner;
  return q;
}

} // namespace phong
