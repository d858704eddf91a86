// SPDX-License-Identifier: BSD-3-Clause
// The torus intersection (Apps/Report/AnalyticTruth.h) against a brute-force long-double
// march along each ray, and stiff cases with closed-form answers.
#include "AnalyticTruth.h"
#include "TruthTestUtil.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

using namespace phong::truth;
using namespace truthtest;

namespace
{
/// The torus as the march sees it: the double ToWorld read in long double, inverted by its
/// transpose; F1 = (ρ − R)² + z² − r² has the sign of f (F2 > 0 for R > r).
struct TorusLD
{
  LMat Q;
  LVec Shift;
  LD R, r;
  explicit TorusLD(const Torus& t)
    : Q(glm::dmat3(t.ToWorld))
    , Shift(L(glm::dvec3(t.ToWorld[3])))
    , R(t.R)
    , r(t.r)
  {
  }
  LVec local(const LVec& world) const { return glm::transpose(this->Q) * (world - this->Shift); }
  LD F1(const LVec& p) const
  {
    const LD u = std::sqrt(p.x * p.x + p.y * p.y) - this->R;
    return u * u + p.z * p.z - this->r * this->r;
  }
  LD f(const LVec& p) const
  {
    const LD A = glm::dot(p, p) + this->R * this->R - this->r * this->r;
    return A * A - 4 * this->R * this->R * (p.x * p.x + p.y * p.y);
  }
};

/// The minimum of fn on [a, b] by golden section (fn unimodal there): its place, fmin its value.
template <typename F>
LD goldenMin(const F& fn, LD a, LD b, LD& fmin)
{
  const LD g = (std::sqrt(LD(5)) - 1) / 2;
  LD c = b - g * (b - a), d = a + g * (b - a), fc = fn(c), fd = fn(d);
  for (int it = 0; it < 120; ++it)
  {
    if (fc < fd) // the minimum is in [a, d]
    {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = fn(c);
    }
    else
    {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = fn(d);
    }
  }
  fmin = std::min(fc, fd);
  return fc < fd ? c : d;
}

/// The sign change of fn in [a, b] by bisection, to long double precision.
template <typename F>
LD bisect(const F& fn, LD a, LD b)
{
  const bool lowA = fn(a) <= 0;
  for (LD m = (a + b) / 2; m > a && m < b; m = (a + b) / 2)
  {
    ((fn(m) <= 0) == lowA ? a : b) = m;
  }
  return (a + b) / 2;
}

/// The march's first event along a local ray: a clear crossing (the ray gets more than tau
/// inside, between samples or in a dip whose golden-section minimum is below −tau) or an
/// ambiguous tangent (a crossing or dip within ±tau: grazing, either answer is right).
struct MarchEvent
{
  enum Kind
  {
    None,
    Crossing,
    Tangent
  } What = None;
  LD T = 0;
};

MarchEvent march(const TorusLD& tor, const LVec& o, const LVec& d, LD tau)
{
  // 4000 samples of F1 over the chord of the (widened) bounding sphere.
  const LD Rb = tor.R + tor.r, tca = -glm::dot(o, d);
  const LD h2 = Rb * Rb * LD(1.0001) - glm::dot(o + tca * d, o + tca * d);
  const LD t0 = std::max<LD>(0, tca - std::sqrt(std::max<LD>(h2, 0))),
           t1 = tca + std::sqrt(std::max<LD>(h2, 0));
  if (h2 <= 0 || t1 <= t0)
  {
    return {};
  }
  const auto F = [&](LD t) { return tor.F1(o + t * d); };
  const int N = 4000;
  const LD h = (t1 - t0) / N;
  std::vector<LD> v(N + 1);
  for (int k = 0; k <= N; ++k)
  {
    v[k] = F(t0 + k * h);
  }
  const auto clearFrom = [&](int k) { // deeper than tau in the inside run starting at sample k
    int deepest = k;
    for (int j = k; j <= N && v[j] <= 0; ++j)
    {
      deepest = v[j] < v[deepest] ? j : deepest;
    }
    LD fmin = v[deepest];
    if (fmin >= -tau && deepest > 0 && deepest < N)
    {
      goldenMin(F, t0 + (deepest - 1) * h, t0 + (deepest + 1) * h, fmin);
    }
    return std::min(fmin, v[deepest]) < -tau;
  };
  for (int k = 1; k <= N; ++k)
  {
    const LD a = t0 + (k - 1) * h, b = t0 + k * h;
    if ((v[k - 1] <= 0) != (v[k] <= 0))
    {
      const bool clear = clearFrom(v[k - 1] <= 0 ? 0 : k);
      return { clear ? MarchEvent::Crossing : MarchEvent::Tangent, bisect(F, a, b) };
    }
    if (k < N && v[k] > 0 && v[k] <= v[k - 1] && v[k] <= v[k + 1]) // a dip: refine its minimum
    {
      LD fmin;
      const LD tm = goldenMin(F, a, b + h, fmin);
      if (fmin <= tau)
      {
        return fmin < -tau ? MarchEvent{ MarchEvent::Crossing, bisect(F, a, tm) }
                           : MarchEvent{ MarchEvent::Tangent, tm };
      }
    }
  }
  return {};
}

LVec randomUnit(std::mt19937& rng)
{
  std::normal_distribution<double> n;
  return glm::normalize(LVec(n(rng), n(rng), n(rng)));
}

/// A local ray (o, d) of one of the stiff families on torus (R, r).
void makeRay(int family, LD R, LD r, std::mt19937& rng, LVec& o, LVec& d)
{
  std::uniform_real_distribution<double> u(0, 1);
  const LD Rb = R + r, far = (1.5 + 2.5 * u(rng)) * Rb, phi = 2 * M_PI * u(rng),
           th = 2 * M_PI * u(rng);
  const LVec radial(std::cos(phi), std::sin(phi), 0), along(-std::sin(phi), std::cos(phi), 0);
  const LVec n = std::cos(th) * radial + std::sin(th) * LVec(0, 0, 1); // normal at (phi, th)
  const LVec surface = R * radial + r * n;
  // ±10^-3 .. ±10^-13, or 0 one time in ten
  const LD tiny =
    (u(rng) < 0.5 ? -1 : 1) * std::pow(10.0, -3 - 10 * u(rng)) * (u(rng) < 0.1 ? 0 : 1);
  const LD side = u(rng) < 0.5 ? -1 : 1;
  switch (family)
  {
    case 0: // aimed at a point near the surface from anywhere
      d = randomUnit(rng);
      o = surface + LD(0.3 * u(rng)) * r * randomUnit(rng) - far * d;
      break;
    case 1: // near-grazing: along a tangent of the surface, offset by ±tiny·r along the normal
      d = glm::normalize(glm::cross(n, randomUnit(rng)));
      o = surface + tiny * r * n - far * d;
      break;
    case 2: // through the hole: along the axis skimming the inner rim, or aimed into the hole
      d = LVec(0, 0, side);
      o = (R - r + tiny * r) * radial - far * d;
      if (u(rng) < 0.5)
      {
        o = LVec(0.5 * (R - r) * (u(rng) - 0.5), 0.5 * (R - r) * (u(rng) - 0.5), side * far);
        d = glm::normalize(
          LD((R - r) * (0.95 + 0.07 * u(rng)) * (u(rng) < 0.3 ? u(rng) : 1)) * radial - o);
      }
      break;
    case 3: // in a plane z = ±r(1 + tiny), which touches the torus along its top or bottom circle
      d = LVec(std::cos(th), std::sin(th), 0);
      o = LD(0.3 + 0.9 * u(rng)) * R * radial - far * d + LVec(0, 0, side * r * (1 + tiny));
      break;
    case 4: // from inside the hole or inside the tube, some nearly parallel to the equator plane
      o = u(rng) < 0.5 ? LD((R - r) * 0.9 * u(rng)) * radial + LVec(0, 0, r * (u(rng) - 0.5))
                       : surface - LD(0.9 * u(rng)) * r * n;
      d = randomUnit(rng);
      d = u(rng) < 0.5 ? glm::normalize(LVec(d.x, d.y, d.z * tiny)) : d;
      break;
    default: // tangent to the outer equator (where the torus touches its bounding sphere), tilted
      d = glm::normalize(along + tiny * LVec(0, 0, 1));
      o = Rb * (1 + tiny) * radial - far * d;
      break;
  }
}
} // namespace

TEST(AnalyticTruthTorus, RandomRaysAgainstLongDoubleMarch)
{
  const char* names[] = { "aimed", "grazing", "hole/rim", "top plane", "inside", "outer equator" };
  const int perFamily[] = { 1500, 1500, 1000, 800, 600, 600 };
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0, 1);
  int totalDisagree = 0, totalBad = 0;
  for (int family = 0; family < 6; ++family)
  {
    int hits = 0, crossings = 0, rootBefore = 0, missed = 0, ambiguous = 0, stepped = 0, bad = 0;
    double worstF = 0, worstDist = 0, worstN = 0, worstT = 0;
    for (int k = 0; k < perFamily[family]; ++k)
    {
      // R in [0.3, 3], r/R in [0.05, 0.9], a random rotation and a translation up to 10.
      const double R = 0.3 + 2.7 * u(rng), r = R * (0.05 + 0.85 * u(rng));
      const LVec axis = randomUnit(rng);
      Torus torus;
      torus.R = R, torus.r = r;
      torus.ToWorld = glm::translate(glm::dmat4(1.0),
                        glm::dvec3(20 * u(rng) - 10, 20 * u(rng) - 10, 20 * u(rng) - 10)) *
        glm::rotate(glm::dmat4(1.0), 2 * M_PI * u(rng), glm::dvec3(axis.x, axis.y, axis.z));
      const TorusLD tor(torus);
      LVec lo, ld;
      makeRay(family, R, r, rng, lo, ld);
      const LVec wo = tor.Q * lo + tor.Shift, wd = tor.Q * ld;
      const Ray ray{ glm::dvec3(wo), glm::normalize(glm::dvec3(wd)) };
      // The march runs on exactly this (double) ray, in long double.
      const LVec o = tor.local(L(ray.Origin)),
                 d = glm::normalize(glm::transpose(tor.Q) * L(ray.Direction));
      const LD scale = R + r;
      const LD tau = 1e-12L * r * (scale + glm::length(L(ray.Origin)) + glm::length(tor.Shift));
      const MarchEvent ev = march(tor, o, d, tau);
      crossings += ev.What == MarchEvent::Crossing;
      Hit hit;
      const bool found = intersect(torus, ray, 0, hit);
      const LD tolT = 1e-7L * scale;
      if (!found)
      {
        missed += ev.What == MarchEvent::Crossing;
        ambiguous += ev.What == MarchEvent::Tangent;
        continue;
      }
      ++hits;
      // On the surface: f / (R + r)^4, the torus' own scale of f (f is quartic in length), and
      // the distance to the surface |dist(p, core) − r| / (R + r).
      const LVec p = tor.local(L(hit.Point));
      const double fRel = static_cast<double>(std::abs(tor.f(p)) / std::pow(scale, 4));
      const LD rho = std::sqrt(p.x * p.x + p.y * p.y);
      const double dist =
        static_cast<double>(std::abs(std::hypot(rho - tor.R, p.z) - tor.r) / scale);
      const LVec grad = LD(4) * (glm::dot(p, p) + tor.R * tor.R - tor.r * tor.r) * p -
        LD(8) * tor.R * tor.R * LVec(p.x, p.y, 0);
      const double nErr =
        static_cast<double>(glm::length(tor.Q * glm::normalize(grad) - L(hit.Normal)));
      worstF = std::max(worstF, fRel), worstDist = std::max(worstDist, dist),
      worstN = std::max(worstN, nErr);
      bad += fRel > 1e-9 || dist > 1e-12 || nErr > 1e-9;
      if (ev.What != MarchEvent::None && ev.T < hit.T - tolT)
      {
        (ev.What == MarchEvent::Crossing ? rootBefore : ambiguous) += 1; // a root before T
      }
      else if (ev.What == MarchEvent::None || ev.T > hit.T + tolT)
      {
        ++stepped; // a grazing root between the march's samples; on the surface (checked above)
      }
      else if (ev.What == MarchEvent::Crossing)
      {
        worstT = std::max(worstT, static_cast<double>(std::abs(hit.T - ev.T) / scale));
      }
    }
    std::printf(
      "torus %-13s %5d rays: %5d hits (%5d march crossings); disagreements: %d root "
      "before T, %d missed crossings; %d ambiguous tangents, %d grazing hits between march "
      "samples; worst |f|/(R+r)^4 %.2g, dist/(R+r) %.2g, normal %.2g, |T - T_march|/(R+r) %.2g\n",
      names[family], perFamily[family], hits, crossings, rootBefore, missed, ambiguous, stepped,
      worstF, worstDist, worstN, worstT);
    EXPECT_EQ(rootBefore, 0) << names[family];
    EXPECT_EQ(missed, 0) << names[family];
    EXPECT_EQ(bad, 0) << names[family];
    EXPECT_LE(worstT, 1e-8) << names[family];
    totalDisagree += rootBefore + missed;
    totalBad += bad;
  }
  std::printf(
    "torus: %d disagreements with the march, %d hits off the surface\n", totalDisagree, totalBad);
}

TEST(AnalyticTruthTorus, StiffCasesHaveTheClosedFormAnswer)
{
  // R = 1, r = 1/4, axis z (all exact in binary): answers known in closed form.
  const double R = 1, r = 0.25;
  struct Case
  {
    const char* Name;
    glm::dvec3 O, D;
    bool Hit;
    double T, Tol;
  };
  const double rimHit = 5 - std::sqrt(2 * r * 1e-9 - 1e-18); // ρ = R − r + 1e-9
  const double topDip = 5 - R - r * std::sqrt(2e-9 - 1e-18); // z = r(1 − 1e-9)
  const Case cases[] = {
    { "axis through the hole", { 0, 0, 5 }, { 0, 0, -1 }, false, 0, 0 },
    { "equator through the centre", { -5, 0, 0 }, { 1, 0, 0 }, true, 5 - R - r, 1e-14 },
    { "from the centre", { 0, 0, 0 }, { 1, 0, 0 }, true, R - r, 1e-14 },
    { "from inside the tube", { R, 0, 0 }, { 1, 0, 0 }, true, r, 1e-14 },
    { "skims inside the inner rim", { R - r + 1e-9, 0, 5 }, { 0, 0, -1 }, true, rimHit, 1e-11 },
    { "passes inside the hole by 1e-9", { R - r - 1e-9, 0, 5 }, { 0, 0, -1 }, false, 0, 0 },
    { "tangent to the top circle", { -5, 0, r }, { 1, 0, 0 }, true, 5 - R, 1e-7 },
    { "dips 1e-9 r into the top", { -5, 0, r * (1 - 1e-9) }, { 1, 0, 0 }, true, topDip, 1e-11 },
    { "1e-9 r above the top", { -5, 0, r * (1 + 1e-9) }, { 1, 0, 0 }, false, 0, 0 },
    { "tangent to the outer equator", { -5, R + r, 0 }, { 1, 0, 0 }, true, 5, 1e-7 },
    { "1e-9 outside the equator", { -5, (R + r) * (1 + 1e-9), 0 }, { 1, 0, 0 }, false, 0, 0 },
    { "grazes the inner equator from the hole", { 0, 0, 0 }, { 0, 1, 0 }, true, R - r, 1e-14 },
  };
  for (const double degrees : { 0.0, 37.0 }) // and the same rigidly moved
  {
    const Torus torus = tiltedTorus(R, r, degrees, { 0.3, -2, 7 });
    for (const Case& c : cases)
    {
      const glm::dmat3 rot(torus.ToWorld);
      const Ray ray{ rot * c.O + glm::dvec3(torus.ToWorld[3]), glm::normalize(rot * c.D) };
      Hit hit;
      const bool found = intersect(torus, ray, 0, hit);
      EXPECT_EQ(found, c.Hit) << c.Name << " at " << degrees;
      if (found && c.Hit)
      {
        EXPECT_NEAR(hit.T, c.T, c.Tol * (degrees == 0 ? 1 : 100)) << c.Name << " at " << degrees;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Camera
