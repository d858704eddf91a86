// SPDX-License-Identifier: BSD-3-Clause
// The reference for TestLightShapes: the shapes' integrals by adaptive Gauss–Legendre quadrature
// in long double over the emitting surface itself (the rectangle's parameter square, the
// sphere's visible hemisphere in area measure), written independently of LightShapes.h: no
// closed form, no clipping of polygons, no direction-space parametrisation. Each region where
// the integrand has a kink (the horizon, the lobe's zero) is split along it analytically, so
// the pieces are smooth and the quadrature converges to long double's precision.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace ref
{
using LD = long double;
using V3 = glm::vec<3, LD, glm::defaultp>;
const LD kPi = 3.14159265358979323846264338327950288L;

/// 20-point Gauss–Legendre nodes on [−1, 1] by Newton's iteration on P_20 (not QUADPACK's
/// Kronrod table the header uses).
struct GaussLegendre
{
  static constexpr int N = 20;
  LD X[N], W[N];
  GaussLegendre()
  {
    for (int i = 0; i < N; ++i)
    {
      LD x = std::cos(kPi * (i + 0.75L) / (N + 0.5L)), dp = 1;
      for (int it = 0; it < 100; ++it)
      {
        LD p0 = 1, p1 = x;
        for (int k = 2; k <= N; ++k)
        {
          const LD p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (x * p1 - p0) / (x * x - 1);
        const LD dx = p1 / dp;
        x -= dx;
        if (std::fabs(dx) < 1e-21L)
        {
          break;
        }
      }
      X[i] = x;
      W[i] = 2 / ((1 - x * x) * dp * dp);
    }
  }
};

template <class F>
LD gaussLegendre(F& f, LD a, LD b)
{
  static const GaussLegendre gl;
  const LD c = (a + b) / 2, h = (b - a) / 2;
  LD s = 0;
  for (int i = 0; i < GaussLegendre::N; ++i)
  {
    s += gl.W[i] * f(c + h * gl.X[i]);
  }
  return s * h;
}

/// Global adaptive: each interval's value is the rule on its two halves, its error the
/// difference from the rule on the whole (a pessimistic estimate of the halves' error); the
/// worst interval is split until the errors sum to max(relTol·|total|, absTol).
template <class F>
LD integrate(F&& f, std::vector<LD> breaks, LD relTol, LD absTol = 0, int maxIntervals = 3000)
{
  struct Iv
  {
    LD A, B, Left, Right, Err;
    bool operator<(const Iv& o) const { return this->Err < o.Err; }
  };
  std::sort(breaks.begin(), breaks.end());
  std::priority_queue<Iv> q;
  LD total = 0, err = 0;
  auto make = [&](LD a, LD b, LD whole)
  {
    const LD m = (a + b) / 2;
    Iv iv{ a, b, gaussLegendre(f, a, m), gaussLegendre(f, m, b), 0 };
    iv.Err = std::fabs(iv.Left + iv.Right - whole);
    total += iv.Left + iv.Right;
    err += iv.Err;
    q.push(iv);
  };
  for (size_t i = 0; i + 1 < breaks.size(); ++i)
  {
    if (breaks[i + 1] > breaks[i])
    {
      make(breaks[i], breaks[i + 1], gaussLegendre(f, breaks[i], breaks[i + 1]));
    }
  }
  while (!q.empty() && err > std::max(relTol * std::fabs(total), absTol) &&
    static_cast<int>(q.size()) < maxIntervals)
  {
    const Iv w = q.top();
    q.pop();
    total -= w.Left + w.Right;
    err -= w.Err;
    const LD m = (w.A + w.B) / 2;
    make(w.A, m, w.Left);
    make(m, w.B, w.Right);
  }
  return total;
}

/// integrate() in local variables: each piece [b_i, b_{i+1}] is integrated as t ∈ [0, b_{i+1} −
/// b_i] and f called at the __float128 node b_i + t, so that a piece far narrower than its
/// distance from 0 (a strip 2e-9 wide at σ = 1) keeps its nodes exact (long double's grid
/// there, 1e-19, is 5e-11 of that strip, where the weights assume exact nodes).
template <class F>
LD integrateLocal(F&& f, std::vector<LD> breaks, LD relTol, LD absTol = 0, int maxIntervals = 3000)
{
  using Q = __float128;
  struct Iv
  {
    LD Base, A, B, Left, Right, Err;
    bool operator<(const Iv& o) const { return this->Err < o.Err; }
  };
  std::sort(breaks.begin(), breaks.end());
  std::priority_queue<Iv> q;
  LD total = 0, err = 0;
  auto make = [&](LD base, LD a, LD b, LD whole)
  {
    auto g = [&](LD t) { return f(Q(base) + Q(t)); };
    const LD m = (a + b) / 2;
    Iv iv{ base, a, b, gaussLegendre(g, a, m), gaussLegendre(g, m, b), 0 };
    iv.Err = std::fabs(iv.Left + iv.Right - whole);
    total += iv.Left + iv.Right;
    err += iv.Err;
    q.push(iv);
  };
  for (size_t i = 0; i + 1 < breaks.size(); ++i)
  {
    const LD base = breaks[i], w = breaks[i + 1] - breaks[i];
    if (w > 0)
    {
      auto g = [&](LD t) { return f(Q(base) + Q(t)); };
      make(base, 0, w, gaussLegendre(g, LD(0), w));
    }
  }
  while (!q.empty() && err > std::max(relTol * std::fabs(total), absTol) &&
    static_cast<int>(q.size()) < maxIntervals)
  {
    const Iv w = q.top();
    q.pop();
    total -= w.Left + w.Right;
    err -= w.Err;
    const LD m = (w.A + w.B) / 2;
    make(w.Base, w.A, m, w.Left);
    make(w.Base, m, w.B, w.Right);
  }
  return total;
}

/// What to integrate: the diffuse cosine, the solid angle, or a lobe (Phong: max(ω·R_V, 0)^n;
/// Blinn: max(N·H, 0)^n), all in long double from the double inputs.
struct Integrand
{
  enum Kind
  {
    Diffuse,
    SolidAngle,
    Phong,
    Blinn
  } What = Diffuse;
  V3 N{ 0, 0, 1 }, V{ 0, 0, 1 }, R{ 0, 0, 1 };
  LD Shininess = 1;
  /// x^n, by squaring for whole n (x87's powl is slow): 2·log2(n) products, each rounding
  /// by 1e-19 relative.
  LD power(LD x) const
  {
    if (this->Shininess == 0)
    {
      return 1;
    }
    if (x <= 0)
    {
      return 0;
    }
    if (this->Shininess != std::floor(this->Shininess) || this->Shininess > 1e6L)
    {
      return std::pow(x, this->Shininess);
    }
    LD r = 1;
    for (long e = static_cast<long>(this->Shininess); e > 0; e >>= 1, x *= x)
    {
      r = e & 1 ? r * x : r;
    }
    return r;
  }
  /// g(ω); nw, when known more precisely than N·ω rounds (near the horizon), is N·ω.
  LD operator()(const V3& w, LD nw = std::numeric_limits<LD>::quiet_NaN()) const
  {
    const LD cosine = std::isnan(nw) ? glm::dot(this->N, w) : nw;
    switch (this->What)
    {
      case Diffuse:
        return std::max(LD(0), cosine);
      case SolidAngle:
        return 1;
      case Phong:
        return this->power(glm::dot(w, this->R));
      default:
        return this->power((cosine + glm::dot(this->N, this->V)) / glm::length(w + this->V));
    }
  }
  /// The half-spaces m·(y − p) ≥ 0 that bound the smooth pieces: the horizon, and the lobe's
  /// zero for Phong.
  std::vector<V3> cuts() const
  {
    std::vector<V3> c{ this->N };
    if (this->What == Phong && this->Shininess > 0)
    {
      c.push_back(this->R);
    }
    return c;
  }
};

inline Integrand integrand(Integrand::Kind what, const V3& n, const V3& v, LD shininess)
{
  Integrand g;
  g.What = what;
  g.N = n;
  g.V = v;
  g.R = glm::normalize(2 * glm::dot(n, v) * n - v);
  g.Shininess = shininess;
  return g;
}

/// The reference's target: its error estimates (pessimistic: the rule on the whole against
/// the rule on the halves, whose error is far smaller) sum to at most 1e-14 of the result,
/// each meridian's to 1e-14 of its own.
const LD kRelTol = 1e-14L;

/// Breaks at centre and centre ± scale·4^k within (lo, hi), when a peak of width ~scale there is
/// narrow for the interval: the intervals near it are then no wider than their distance from it,
/// so the rule cannot step over it (a peak between the nodes of both the whole and the halves
/// would pass the error test unseen).
inline void graded(std::vector<LD>& breaks, LD centre, LD scale, LD lo, LD hi)
{
  if (!(scale > 0) || !(scale * 50 < hi - lo) || !std::isfinite(centre))
  {
    return;
  }
  auto add = [&](LD x)
  {
    if (x > lo && x < hi)
    {
      breaks.push_back(x);
    }
  };
  add(centre);
  for (LD s = scale; s < hi - lo; s *= 4)
  {
    add(centre - s);
    add(centre + s);
  }
}

/// The lobe's angular width, 1/√(n + 1) (0: no lobe).
inline LD lobeWidth(const Integrand& g)
{
  return (g.What == Integrand::Phong || g.What == Integrand::Blinn) && g.Shininess > 0
    ? 1 / std::sqrt(g.Shininess + 1)
    : 0;
}

/// m·(c + σu + τv) without cancellation: the products of the double inputs are exact in
/// __float128 (113 bits), so a point near the horizon keeps N·y to 1e-34 of its terms.
inline LD exactLinear(
  const V3& m, const V3& c, const V3& u, const V3& v, __float128 s, __float128 t)
{
  using Q = __float128;
  auto dot = [](const V3& a, const V3& b)
  { return Q(a.x) * Q(b.x) + Q(a.y) * Q(b.y) + Q(a.z) * Q(b.z); };
  return static_cast<LD>(dot(m, c) + s * dot(m, u) + t * dot(m, v));
}

/// A half-plane A0 + Ax x + Ay y ≥ 0 of rectangleNearPlane()'s plane coordinates.
struct Half
{
  LD A0, Ax, Ay;
};

/// The azimuths about the foot of the corners of the half-planes' intersection (θ is split
/// there), with ±π.
inline std::vector<LD> halfPlaneCorners(const std::vector<Half>& halves)
{
  std::vector<LD> breaks{ -kPi, kPi };
  for (size_t i = 0; i < halves.size(); ++i)
  {
    for (size_t j = i + 1; j < halves.size(); ++j)
    {
      const Half &a = halves[i], &b = halves[j];
      const LD det = a.Ax * b.Ay - a.Ay * b.Ax;
      if (det != 0)
      {
        const LD x = (a.Ay * b.A0 - a.A0 * b.Ay) / det, y = (a.A0 * b.Ax - a.Ax * b.A0) / det;
        bool corner = true;
        for (const Half& k : halves)
        {
          corner =
            corner && k.A0 + k.Ax * x + k.Ay * y >= -1e-15L * (1 + std::fabs(x) + std::fabs(y));
        }
        if (corner)
        {
          breaks.push_back(std::atan2(y, x));
        }
      }
    }
  }
  return breaks;
}

/// rectangle() for a point close to the plane (h ≪ the rectangle, where h/|y|³ peaks to 1/h²):
/// polar coordinates in the plane about the point's foot f, with ρ = h cot χ (χ the elevation
/// above the plane) so that dω = cos χ dχ dθ has no peak. Each half-plane (the four edges in σ, τ;
/// the cuts) is A0 + ρ a(θ) ≥ 0 along a ray; θ is split at the corners of their intersection.
inline LD rectangleNearPlane(const V3& c, const V3& u, const V3& v, const Integrand& g)
{
  const V3 nrm = glm::normalize(glm::cross(u, v));
  const LD h = -glm::dot(nrm, c);
  const V3 f = -h * nrm, down = -nrm;
  const V3 e1 = glm::normalize(u - glm::dot(u, nrm) * nrm), e2 = glm::cross(nrm, e1);
  const LD vol = glm::dot(glm::cross(u, v), nrm);
  const V3 du = glm::cross(v, nrm) / vol, dv = glm::cross(nrm, u) / vol; // σ = du·(y − c)
  std::vector<Half> halves;
  for (const V3& d : { du, dv })
  {
    const LD s0 = glm::dot(d, f - c), sx = glm::dot(d, e1), sy = glm::dot(d, e2);
    halves.push_back({ 1 - s0, -sx, -sy });
    halves.push_back({ 1 + s0, sx, sy });
  }
  for (const V3& m : g.cuts())
  {
    halves.push_back({ glm::dot(m, f), glm::dot(m, e1), glm::dot(m, e2) });
  }
  std::vector<LD> breaks = halfPlaneCorners(halves);
  const LD width = lobeWidth(g), down0 = glm::dot(g.R, down);
  const LD psiW = kPi / 2 - std::asin(std::max(LD(-1), std::min(LD(1), down0)));
  const LD thetaW = std::atan2(glm::dot(g.R, e2), glm::dot(g.R, e1));
  if (width > 0)
  {
    for (LD turn : { -2 * kPi, LD(0), 2 * kPi })
    {
      graded(breaks, thetaW + turn, width / std::max(std::sin(psiW), width), -kPi, kPi);
    }
  }
  auto outer = [&](LD theta)
  {
    const LD ct = std::cos(theta), st = std::sin(theta);
    LD lo = 0, hi = std::numeric_limits<LD>::infinity();
    for (const Half& k : halves)
    {
      const LD a = k.Ax * ct + k.Ay * st;
      if (a > 0)
      {
        lo = std::max(lo, -k.A0 / a);
      }
      else if (a < 0)
      {
        hi = std::min(hi, -k.A0 / a);
      }
      else if (k.A0 < 0)
      {
        return LD(0);
      }
    }
    if (!(lo < hi))
    {
      return LD(0);
    }
    // In the elevation χ = π/2 − ψ above the plane, exact for directions close to it.
    const V3 dir = ct * e1 + st * e2;
    auto inner = [&](LD chi)
    { return g(std::sin(chi) * down + std::cos(chi) * dir) * std::cos(chi); };
    std::vector<LD> ends{ std::atan2(h, hi), std::atan2(h, lo) };
    if (width > 0)
    {
      graded(ends, kPi / 2 - psiW, width, ends[0], ends[1]);
    }
    return integrate(inner, ends, kRelTol, 0, 400);
  };
  return integrate(outer, breaks, kRelTol) / (4 * glm::length(glm::cross(u, v)));
}

/// The cut lines m·y = A0 + A1 σ + A2 τ of the rectangle's parameter square, in __float128: a
/// line nearly parallel to τ across a thin strip (the horizon leaving a 1e-9 sliver, turned by
/// 1e-11) puts its τ at −(A0 + A1 σ)/A2 with A0 + A1 σ cancelling to 1e-9 of its terms and
/// A2 ~ 1e-11: in long double that is noise at 1e-8, which no adaptive rule converges on.
struct CutLines
{
  using Q = __float128;
  struct Line
  {
    Q A0, A1, A2;
  };
  std::vector<Line> Lines;

  CutLines(const V3& c, const V3& u, const V3& v, const Integrand& g)
  {
    auto dotQ = [](const V3& a, const V3& b)
    { return Q(a.x) * Q(b.x) + Q(a.y) * Q(b.y) + Q(a.z) * Q(b.z); };
    for (const V3& m : g.cuts())
    {
      this->Lines.push_back({ dotQ(m, c), dotQ(m, u), dotQ(m, v) });
    }
  }
  /// The σ where a line meets τ = ±1 or another line: the outer integral's kinks.
  void addBreaks(std::vector<LD>& breaks) const
  {
    auto add = [&](LD s)
    {
      if (s > -1 && s < 1)
      {
        breaks.push_back(s);
      }
    };
    for (size_t i = 0; i < this->Lines.size(); ++i)
    {
      const Line& a = this->Lines[i];
      for (Q t : { Q(-1), Q(1) })
      {
        add(a.A1 != 0 ? static_cast<LD>(-(a.A0 + a.A2 * t) / a.A1) : 2);
      }
      for (size_t j = i + 1; j < this->Lines.size(); ++j)
      {
        const Line& b = this->Lines[j];
        const Q det = a.A1 * b.A2 - a.A2 * b.A1;
        add(det != 0 ? static_cast<LD>((a.A2 * b.A0 - a.A0 * b.A2) / det) : 2);
      }
    }
  }
  /// The τ-interval the lines leave at σ (empty: false).
  bool interval(Q s, LD& lo, LD& hi) const
  {
    lo = -1;
    hi = 1;
    for (const Line& l : this->Lines)
    {
      const Q k = l.A0 + l.A1 * s;
      if (l.A2 > 0)
      {
        lo = std::max(lo, static_cast<LD>(-k / l.A2));
      }
      else if (l.A2 < 0)
      {
        hi = std::min(hi, static_cast<LD>(-k / l.A2));
      }
      else if (k < 0)
      {
        return false;
      }
    }
    return lo < hi;
  }
};

/// The breaks of rectangle()'s outer integral in σ: the cut lines' kinks, and the peaks — the
/// density h/|y|³ at the point's foot on the plane, the lobe where its axis meets the plane
/// (parameters from the Gram system of u, v) — graded.
inline std::vector<LD> rectangleBreaks(
  const V3& c, const V3& u, const V3& v, const Integrand& g, const CutLines& lines)
{
  const V3 nrm = glm::normalize(glm::cross(u, v));
  const LD h = -glm::dot(nrm, c), width = lobeWidth(g);
  const LD uu = glm::dot(u, u), uv = glm::dot(u, v), vv = glm::dot(v, v);
  auto sigma = [&](const V3& x)
  {
    const V3 b = x - c;
    return (glm::dot(b, u) * vv - glm::dot(b, v) * uv) / (uu * vv - uv * uv);
  };
  std::vector<LD> breaks{ -1, 1 };
  lines.addBreaks(breaks);
  graded(breaks, sigma(-h * nrm), h / std::sqrt(uu), -1, 1);
  const LD hit = glm::dot(nrm, c) / glm::dot(nrm, g.R);
  if (width > 0 && hit > 0)
  {
    graded(breaks, sigma(hit * g.R), hit * width / std::sqrt(uu), -1, 1);
  }
  return breaks;
}

/// Le ∫ g dω over the rectangle about c (relative to the point) with half-edges u, v, in its
/// parameters y = c + σu + τv, dω = h/|y|³ dA, Le = 1/(4|u × v|): for each σ the cuts leave
/// one τ-interval; σ is split where a cut line meets τ = ±1 or another cut line.
inline LD rectangle(const V3& c, const V3& u, const V3& v, const Integrand& g)
{
  using Q = __float128;
  const V3 nrm = glm::normalize(glm::cross(u, v));
  const LD h = -glm::dot(nrm, c);
  if (!(h > 0))
  {
    return 0;
  }
  if (h < 0.02L * std::min(glm::length(u), glm::length(v)))
  {
    return rectangleNearPlane(c, u, v, g);
  }
  const CutLines lines(c, u, v, g);
  const LD width = lobeWidth(g), vv = glm::dot(v, v);
  // Both variables in local form (integrateLocal): the parameters exact in __float128. (The
  // position y itself is rounded, harmlessly: only N·y, from the exact parameters, cancels.)
  auto outer = [&](Q sq)
  {
    const LD s = static_cast<LD>(sq);
    LD lo, hi;
    if (!lines.interval(sq, lo, hi))
    {
      return LD(0);
    }
    auto inner = [&](Q tq)
    {
      const LD t = static_cast<LD>(tq);
      const V3 y = c + s * u + t * v;
      const LD r2 = glm::dot(y, y), r = std::sqrt(r2);
      return g(y / r, exactLinear(g.N, c, u, v, sq, tq) / r) * h / (r2 * r);
    };
    // Along this line a + τv: the density peaks nearest the point, the lobe nearest its axis.
    const V3 a = c + s * u;
    std::vector<LD> ends{ lo, hi };
    const LD td = -glm::dot(a, v) / vv;
    graded(ends, td, glm::length(a + td * v) / std::sqrt(vv), lo, hi);
    const LD wa = glm::dot(g.R, a), wv = glm::dot(g.R, v), av = glm::dot(a, v);
    const LD tw = (wa * av - wv * glm::dot(a, a)) / (wv * av - wa * vv);
    if (width > 0 && glm::dot(g.R, a + tw * v) > 0)
    {
      graded(ends, tw, width * glm::length(a + tw * v) / std::sqrt(vv), lo, hi);
    }
    return integrateLocal(inner, ends, kRelTol, 0, 400);
  };
  return integrateLocal(outer, rectangleBreaks(c, u, v, g, lines), kRelTol) / 4;
}

} // namespace ref
