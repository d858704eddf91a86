// SPDX-License-Identifier: BSD-3-Clause
// The conditioning of the shapes' integrals, for the bounds TestLightShapes holds them to: the
// first-order change of Le ∫ g dω when every input (c, u, v, r, N, V) moves by one rounding,
// a relative u in norm (docs/distributed-lights.md, "Conditioning"). A computation in double
// that is backward stable (its result exact for inputs within a few u of the given ones) is
// within a few times this of the truth; nothing in double does better for a scene in a general
// frame, where the inputs themselves are known to u. In long double, test-side, independent of
// LightShapes.h: the visible region's boundary and its solid angle, each a one-dimensional
// integral by 8-point Gauss–Legendre on pieces split at its kinks and graded at its peaks (a
// bound needs a few digits, not the reference's 14).
#pragma once

#include "LightShapesReferenceSphere.h"

#include <cmath>
#include <vector>

namespace lightcond
{
using ref::LD;
using ref::V3;
const LD kU = LD(1.1102230246251565e-16L); // double's unit roundoff

/// ∫ f over the sorted pieces of `breaks` by 8-point Gauss–Legendre each: a bound needs a few
/// digits, and the breaks (the kinks, graded at the peaks) make each piece smooth.
template <typename F>
auto roughIntegrate(F&& f, std::vector<LD> breaks) -> decltype(f(LD(0)))
{
  static const LD x[4] = { 0.1834346424956498049394761L, 0.5255324099163289858177390L,
    0.7966664774136267395915539L, 0.9602898564975362316835609L };
  static const LD w[4] = { 0.3626837833783619829651504L, 0.3137066458778872873379622L,
    0.2223810344533744705443560L, 0.1012285362903762591525314L };
  std::sort(breaks.begin(), breaks.end());
  decltype(f(LD(0))) sum = LD(0) * f(breaks[0]);
  for (size_t i = 0; i + 1 < breaks.size(); ++i)
  {
    const LD c = (breaks[i] + breaks[i + 1]) / 2, h = (breaks[i + 1] - breaks[i]) / 2;
    for (int k = 0; k < 4 && h > 0; ++k)
    {
      sum += h * w[k] * (f(c - h * x[k]) + f(c + h * x[k]));
    }
  }
  return sum;
}

/// The lobe's cosine at ω: R·ω (Phong), N·H (Blinn); 1 otherwise.
inline LD lobeCosine(const ref::Integrand& g, const V3& w)
{
  using K = ref::Integrand::Kind;
  return g.What == K::Phong
    ? glm::dot(g.R, w)
    : (g.What == K::Blinn ? (glm::dot(g.N, w) + glm::dot(g.N, g.V)) / glm::length(w + g.V) : LD(1));
}

/// Le ∫ g over the region's boundary, each piece weighted by how far one rounding of the inputs
/// moves it (an angle per u), and the region's solid angle; the sensitivity is their sum with
/// the interior term (interiorTerm()).
struct Parts
{
  LD Boundary = 0;
  LD SolidAngle = 0;
  LD MinCosine = 1; ///< the least lobe cosine on the region (its boundary, where it lies)
  LD MinHalf = 2;   ///< the least |ω + V| there (Blinn's half vector turns by u/|ω + V|)
  LD MaxCosine = 0; ///< the largest lobe cosine there (1 when the region holds R_V)
  void see(const ref::Integrand& g, const V3& w)
  {
    const LD c = std::max(LD(0), lobeCosine(g, w));
    this->MinCosine = std::min(this->MinCosine, c);
    this->MaxCosine = std::max(this->MaxCosine, c);
    this->MinHalf = std::min(this->MinHalf, glm::length(w + g.V));
  }
};

/// The interior term per u: N turned by u changes N·ω by at most u on the region (diffuse:
/// Ω); the lobe's axis R_V = 2(N·V)N − V turns by at most 5u, Blinn's half vector by at most
/// u(1 + 2/min|ω + V|) (its least value on the region's boundary), and the lobe c^n by n c^{n−1}
/// sin θ times that: at most n tan θ_max c^n over a region where c ≥ c_min > 0 (tan θ_max = √(1 −
/// c_min²)/c_min), and in any case at most √3 n c^n where c ≥ 1/2 plus n c₀^{n−1} where c < c₀ =
/// min(1/2, c_max) (for n < 1: the integral over c < 1/2 is at most 2π 2^{−n}).
inline LD interiorTerm(
  const ref::Integrand& g, LD truth, LD omega, LD le, LD minCosine, LD minHalf, LD maxCosine)
{
  using K = ref::Integrand::Kind;
  if (g.What == K::Diffuse)
  {
    return le * omega;
  }
  const LD n = g.Shininess;
  if (g.What == K::SolidAngle || n == 0)
  {
    return 0;
  }
  const LD turn = g.What == K::Phong ? 5 : 1 + 2 / std::max(minHalf, LD(1e-300));
  const LD tail = n >= 1 ? n * std::pow(std::min(LD(0.5), maxCosine), n - 1) * le * omega
                         : 2 * ref::kPi * std::pow(LD(0.5), n) * le;
  LD term = std::sqrt(LD(3)) * n * truth + tail;
  if (minCosine > 0)
  {
    term =
      std::min(term, n * std::sqrt(1 - std::min(LD(1), minCosine * minCosine)) / minCosine * truth);
  }
  return turn * term;
}

/// ∫_0^1 Le g(ω(t)) w(y(t)) |dω/dt| dt along the segment y(t) = a + t(b − a), graded at the
/// foot of the point's perpendicular (|dω/dt| peaks there, with width ρ/|b − a|) and at the
/// direction of the segment's great circle nearest the lobe's axis (the lobe's peak).
template <typename W>
auto segmentTerm(const V3& a, const V3& b, const ref::Integrand& g, LD le, W&& weight)
  -> decltype(weight(LD(1)))
{
  const V3 e = b - a;
  const LD ee = glm::dot(e, e);
  if (!(ee > 0))
  {
    return LD(0) * weight(LD(1));
  }
  auto f = [&](LD t)
  {
    const V3 y = a + t * e;
    const LD yl2 = glm::dot(y, y), yl = std::sqrt(yl2);
    return le * g(y / yl) * weight(yl) * glm::length(glm::cross(y, e)) / yl2;
  };
  std::vector<LD> ends{ 0, 1 };
  const LD t0 = -glm::dot(a, e) / ee, rho = glm::length(glm::cross(a, e)) / std::sqrt(ee);
  ref::graded(ends, t0, rho / std::sqrt(ee), 0, 1);
  const LD width = ref::lobeWidth(g);
  const V3 m = glm::cross(a, e);
  if (width > 0 && glm::dot(m, m) > 0)
  {
    const V3 mn = glm::normalize(m), q = g.R - glm::dot(g.R, mn) * mn; // R's foot on the circle
    const V3 ef = glm::cross(e, q);
    if (glm::dot(ef, ef) > 0)
    {
      const LD t = -glm::dot(glm::cross(a, q), ef) / glm::dot(ef, ef);
      const V3 y = a + t * e;
      ref::graded(ends, t, width * glm::dot(y, y) / glm::length(glm::cross(y, e)), 0, 1);
    }
  }
  return roughIntegrate(f, ends);
}

/// The rectangle's visible polygon (its corners clipped to N·y ≥ 0 and, for Phong, R·y ≥ 0,
/// Sutherland–Hodgman), each edge tagged: a side of the source or a clipping chord. A side's
/// great circle moves by (δ·m)/|y| at y when its line moves by δ (m its outward normal):
/// rounding c moves the whole source rigidly, by δc (|δc| ≤ u|c|), which changes the result
/// by δc·Σ m_e ∫_e Le g/|y| ds, a signed sum (a small source far away barely changes when it
/// moves); rounding u and v deforms it, its sides by at most u(|u| + |v|). A chord moves by u
/// when N turns (R_V's chord adds nothing, the lobe being 0 there).
inline Parts rectangleParts(const V3& c, const V3& u, const V3& v, const ref::Integrand& g)
{
  struct P
  {
    V3 Y;
    bool SideAfter; ///< the edge from this vertex to the next is a side of the source
  };
  std::vector<P> poly{ { c + u + v, true }, { c + u - v, true }, { c - u - v, true },
    { c - u + v, true } };
  const LD spread = glm::length(u) + glm::length(v);
  for (const V3& m : g.cuts())
  {
    std::vector<P> out;
    for (size_t j = 0; j < poly.size(); ++j)
    {
      const P &a = poly[j], &b = poly[(j + 1) % poly.size()];
      const LD sa = glm::dot(m, a.Y), sb = glm::dot(m, b.Y);
      if (sa >= 0)
      {
        out.push_back(a);
      }
      if ((sa >= 0) != (sb >= 0))
      {
        const V3 x = a.Y + (sa / (sa - sb)) * (b.Y - a.Y);
        out.push_back({ x, sa >= 0 ? false : a.SideAfter }); // leaving: the chord follows
      }
    }
    poly = out;
  }
  Parts p;
  const LD le = 1 / (4 * glm::length(glm::cross(u, v)));
  const V3 nrm = glm::normalize(glm::cross(u, v));
  if (poly.size() < 3 || !(glm::dot(nrm, c) < 0))
  {
    return p;
  }
  V3 centre(0);
  for (const P& q : poly)
  {
    centre += glm::normalize(q.Y);
  }
  V3 rigid(0);
  LD deform = 0, chords = 0;
  for (size_t j = 0; j < poly.size(); ++j)
  {
    const P &a = poly[j], &b = poly[(j + 1) % poly.size()];
    for (int i = 0; i < 16; ++i) // the vertex and samples along the edge
    {
      p.see(g, glm::normalize(a.Y + (i / LD(16)) * (b.Y - a.Y)));
    }
    if (a.SideAfter)
    {
      V3 m = glm::normalize(glm::cross(a.Y, b.Y - a.Y));
      m = glm::dot(m, centre) > 0 ? -m : m; // outward
      const LD side = segmentTerm(a.Y, b.Y, g, le, [](LD yl) { return 1 / yl; });
      rigid += side * m;
      deform += spread * side;
    }
    else
    {
      chords += segmentTerm(a.Y, b.Y, g, le, [](LD) { return LD(1); });
    }
    if (j >= 1 && j + 1 < poly.size()) // the fan from vertex 0, Van Oosterom–Strackee
    {
      const V3 x = poly[0].Y, y = a.Y, z = b.Y;
      const LD lx = glm::length(x), ly = glm::length(y), lz = glm::length(z);
      const LD det = std::fabs(glm::dot(x, glm::cross(y, z)));
      const LD den = lx * ly * lz + glm::dot(x, y) * lz + glm::dot(y, z) * lx + glm::dot(z, x) * ly;
      p.SolidAngle += 2 * std::atan2(det, den);
    }
  }
  p.Boundary = glm::length(c) * glm::length(rigid) + deform + chords;
  bool holds = true; // R_V inside the polygon: on the inner side of every edge's great circle
  for (size_t j = 0; j < poly.size(); ++j)
  {
    const V3 m = glm::cross(poly[j].Y, poly[(j + 1) % poly.size()].Y);
    holds = holds && glm::dot(m, g.R) * glm::dot(m, centre) >= 0;
  }
  p.MaxCosine = holds ? LD(1) : p.MaxCosine;
  return p;
}

/// The sphere's visible directions: the cap about ĉ of half-angle α = asin(r/d) (on or inside
/// the sphere, the hemisphere facing the centre) cut by the horizon and, for Phong, the lobe's
/// zero, with a frame (b1, b2) about ĉ and the azimuths where a cut crosses the rim.
struct Cap
{
  V3 A, B1, B2;
  LD Alpha = 0, Cos = 1, Sin = 0;
  std::vector<V3> Cuts;
  std::vector<LD> Breaks;

  Cap(const V3& c, LD r, const ref::Integrand& g)
    : Cuts(g.cuts())
  {
    const LD d = glm::length(c);
    this->A = c / d;
    this->Alpha = d > r ? std::asin(r / d) : ref::kPi / 2;
    this->Cos = std::cos(this->Alpha);
    this->Sin = std::sin(this->Alpha);
    ref::frame(this->A, this->B1, this->B2);
    this->Breaks = { 0, 2 * ref::kPi };
    for (const V3& m : this->Cuts)
    {
      const LD bx = glm::dot(m, this->B1), by = glm::dot(m, this->B2), beta = std::hypot(bx, by);
      const LD arg = beta > 0 ? -glm::dot(m, this->A) * this->Cos / (beta * this->Sin) : 2;
      for (LD s : { LD(-1), LD(1) })
      {
        if (std::fabs(arg) <= 1)
        {
          const LD phi = std::atan2(by, bx) + s * std::acos(arg);
          this->Breaks.push_back(std::fmod(phi + 4 * ref::kPi, 2 * ref::kPi));
        }
      }
    }
  }
  V3 azimuth(LD phi) const { return std::cos(phi) * this->B1 + std::sin(phi) * this->B2; }
  V3 rim(LD phi) const { return this->Cos * this->A + this->Sin * this->azimuth(phi); }
  bool visible(const V3& w) const
  {
    bool in = true;
    for (const V3& m : this->Cuts)
    {
      in = in && glm::dot(m, w) >= 0;
    }
    return in;
  }
};

/// The rim's term: rounding c turns ĉ by θ, |θ| ≤ u, which moves the rim at azimuth φ by
/// θ·e(φ), the signed θ·∫ Le g e(φ) sin α dφ; rounding c and r changes α by at most 2u tan α,
/// uniformly (none on the surface). Also samples the rim for the lobe's extremes.
inline LD capRimTerm(const Cap& cap, const ref::Integrand& g, LD le, bool outside, Parts& p)
{
  for (int i = 0; i < 256; ++i)
  {
    const V3 w = cap.rim(2 * ref::kPi * i / 256);
    if (cap.visible(w))
    {
      p.see(g, w);
    }
  }
  for (LD phi : cap.Breaks)
  {
    p.see(g, cap.rim(phi));
  }
  const LD width = ref::lobeWidth(g);
  std::vector<LD> breaks = cap.Breaks;
  if (width > 0)
  {
    const LD phiR = std::atan2(glm::dot(g.R, cap.B2), glm::dot(g.R, cap.B1));
    for (LD turn : { LD(0), 2 * ref::kPi })
    {
      ref::graded(breaks, phiR + turn, width / cap.Sin, 0, 2 * ref::kPi);
    }
  }
  auto along = [&](LD phi)
  {
    const V3 w = cap.rim(phi);
    return cap.visible(w) ? le * g(w) * cap.Sin : LD(0);
  };
  const V3 turn = roughIntegrate([&](LD phi) { return along(phi) * cap.azimuth(phi); }, breaks);
  const LD grow = outside ? 2 * std::tan(cap.Alpha) : 0;
  return glm::length(turn) + grow * roughIntegrate(along, breaks);
}

/// The visible solid angle: ∫ (cos lo − cos hi) dφ about ĉ, each meridian cut by the cuts.
inline LD capSolidAngle(const Cap& cap)
{
  return roughIntegrate(
    [&](LD phi)
    {
      const V3 e = cap.azimuth(phi);
      LD lo = 0, hi = cap.Alpha;
      for (const V3& m : cap.Cuts)
      {
        const LD ma = glm::dot(m, cap.A), me = glm::dot(m, e);
        if (ma >= 0)
        {
          hi = me < 0 ? std::min(hi, std::atan2(ma, -me)) : hi;
        }
        else
        {
          lo = me > 0 ? std::max(lo, std::atan2(-ma, me)) : hi;
        }
      }
      return lo < hi ? std::cos(lo) - std::cos(hi) : LD(0);
    },
    cap.Breaks);
}

/// The horizon's chord, N's great circle within the cap (and on the lobe's side): moved by u
/// when N turns; split where the lobe's zero crosses it, graded at the lobe.
inline LD capChordTerm(const Cap& cap, const ref::Integrand& g, LD le, Parts& p)
{
  V3 h1, h2;
  ref::frame(g.N, h1, h2);
  const LD cx = glm::dot(cap.A, h1), cy = glm::dot(cap.A, h2), cl = std::hypot(cx, cy);
  if (!(cl > cap.Cos))
  {
    return 0;
  }
  const LD t0 = std::atan2(cy, cx), half = std::acos(cap.Cos / cl), kPi = ref::kPi;
  auto at = [&](LD t) { return std::cos(t) * h1 + std::sin(t) * h2; };
  for (int i = 0; i <= 64; ++i)
  {
    const V3 w = at(t0 - half + 2 * half * i / 64);
    if (cap.visible(w))
    {
      p.see(g, w);
    }
  }
  std::vector<LD> ends{ t0 - half, t0 + half };
  const LD width = ref::lobeWidth(g);
  if (width > 0)
  {
    ref::graded(
      ends, std::atan2(glm::dot(g.R, h2), glm::dot(g.R, h1)), width, t0 - half, t0 + half);
  }
  for (const V3& m : cap.Cuts)
  {
    const V3 x = glm::cross(g.N, m);
    for (LD sgn : { LD(-1), LD(1) })
    {
      const LD t = std::atan2(sgn * glm::dot(x, h2), sgn * glm::dot(x, h1));
      for (LD turn : { -2 * kPi, LD(0), 2 * kPi })
      {
        if (t + turn > t0 - half && t + turn < t0 + half)
        {
          ends.push_back(t + turn);
        }
      }
    }
  }
  return roughIntegrate([&](LD t) { return cap.visible(at(t)) ? le * g(at(t)) : LD(0); }, ends);
}

/// The sphere's parts: the rim's and the horizon's chord's terms, the visible solid angle, and
/// the lobe's extremes (1 when R_V is inside the visible cap).
inline Parts sphereParts(const V3& c, LD r, const ref::Integrand& g)
{
  const Cap cap(c, r, g);
  const LD le = 1 / (ref::kPi * r * r);
  Parts p;
  p.Boundary = capRimTerm(cap, g, le, glm::length(c) > r, p) + capChordTerm(cap, g, le, p);
  p.SolidAngle = capSolidAngle(cap);
  p.MaxCosine = glm::dot(g.R, cap.A) >= cap.Cos && cap.visible(g.R) ? LD(1) : p.MaxCosine;
  return p;
}

/// The sensitivity per u of Le ∫ g dω (truth: its value), as the sum of the three terms.
inline LD sensitivity(
  bool sphere, const V3& c, LD r, const V3& u, const V3& v, const ref::Integrand& g, LD truth)
{
  const Parts p = sphere ? sphereParts(c, r, g) : rectangleParts(c, u, v, g);
  const LD le = sphere ? 1 / (ref::kPi * r * r) : 1 / (4 * glm::length(glm::cross(u, v)));
  return p.Boundary + interiorTerm(g, truth, p.SolidAngle, le, p.MinCosine, p.MinHalf, p.MaxCosine);
}

} // namespace lightcond
