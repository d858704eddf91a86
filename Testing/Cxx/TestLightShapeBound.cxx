// SPDX-License-Identifier: BSD-3-Clause
// LightShapeBound.h: the bound of |shape − point| is never below the truth (shapeFactors(),
// checked against a long-double reference in TestLightShapes.cxx) over thousands of random
// configurations per shape, model, n, near and far, horizon or not, points and regions; the
// lemmas under its constants, by finite differences; and its use: within a stated factor of the
// truth far from a small source, falling as s². "measured:" lines: docs/light-shape-bound.md.
#include "LightShapeBound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace // everything here is local to this file (TestLightShapes links three)
{
using V = phong::Vec3<double>;
using phong::SpecularModel;
const double kInf = std::numeric_limits<double>::infinity();
const double kExponents[] = { 1, 2, 8, 32, 128, 1000 };

struct Random
{
  std::mt19937_64 Engine;
  explicit Random(unsigned seed)
    : Engine(20250325 + seed)
  {
  }
  double uniform(double a, double b) { return std::uniform_real_distribution<>(a, b)(Engine); }
  double logUniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
  int pick(int count) { return static_cast<int>(this->uniform(0, count)) % count; }
  V unit()
  {
    for (;;)
    {
      const V x(this->uniform(-1, 1), this->uniform(-1, 1), this->uniform(-1, 1));
      const double l = glm::length(x);
      if (l > 0.1 && l <= 1)
      {
        return x / l;
      }
    }
  }
  V inBall(double radius) { return radius * std::cbrt(this->uniform(0, 1)) * this->unit(); }
};

/// A shaped light seen from the origin: Position, the shape, its size (r or circumradius).
struct Config
{
  phong::LightShape<double> Shape;
  V Light{ 0 };
  double Size = 1;
};

/// The distance from the origin to the nearest point of the source.
double nearestDistance(const Config& k)
{
  if (k.Shape.Kind == phong::LightShapeKind::Sphere)
  {
    return glm::length(k.Light) - k.Shape.Radius;
  }
  const V u = k.Shape.AxisU, v = k.Shape.AxisV, ne = glm::normalize(glm::cross(u, v));
  const double h = glm::dot(ne, k.Light);
  const V e = -k.Light + h * ne; // the origin in the plane, relative to the centre
  const double planar = phong::pointbound::parallelogramDistance(e, u, v);
  return std::sqrt(h * h + planar * planar);
}

/// A random sphere or rectangle at distance ratio × its size, in a random direction and at a
/// random scale; the rectangle's emitting side faces the origin, its edges at least 17° apart.
Config randomConfig(Random& rng, phong::LightShapeKind kind, double ratioLo, double ratioHi)
{
  Config k;
  k.Shape.Kind = kind;
  const double scale = rng.logUniform(1e-2, 1e2);
  if (kind == phong::LightShapeKind::Sphere)
  {
    k.Shape.Radius = scale;
    k.Size = scale;
  }
  else
  {
    V u = rng.logUniform(0.2, 1) * scale * rng.unit(), v;
    do
    {
      v = rng.logUniform(0.2, 1) * scale * rng.unit();
    } while (glm::length(glm::cross(glm::normalize(u), glm::normalize(v))) < 0.3);
    k.Shape.AxisU = u;
    k.Shape.AxisV = v;
    k.Size = std::sqrt(glm::dot(u, u) + glm::dot(v, v) + 2 * std::fabs(glm::dot(u, v)));
  }
  k.Light = rng.logUniform(ratioLo, ratioHi) * k.Size * rng.unit();
  if (kind == phong::LightShapeKind::Rectangle &&
    glm::dot(glm::cross(k.Shape.AxisU, k.Shape.AxisV), k.Light) > 0)
  {
    k.Shape.AxisV = -k.Shape.AxisV; // the origin on the emitting side
  }
  return k;
}

/// A normal at q: towards the source (mostly above the horizon), cutting its horizon through
/// the source, or uniform.
V randomNormal(Random& rng, const Config& k, const V& q)
{
  const V to = k.Light - q;
  const double d = glm::length(to);
  const V w = to / d;
  switch (rng.pick(3))
  {
    case 0:
      return glm::normalize(rng.unit() + 1.5 * w);
    case 1:
    {
      const V perp = glm::normalize(glm::cross(w, rng.unit()));
      const double t = rng.uniform(-1.5, 1.5) * std::min(1.0, k.Size / d);
      return glm::normalize(perp + t * w);
    }
    default:
      return rng.unit();
  }
}

/// A view vector: the lobe aimed at a point of the source (half the time), else uniform;
/// Blinn's on the normal's side (the bound's assumption for it).
V randomView(Random& rng, const Config& k, const V& q, const V& n, SpecularModel model)
{
  V view = rng.unit();
  if (rng.pick(2) == 0)
  {
    const V target = k.Light + 0.5 * k.Size * rng.inBall(1) - q;
    const V l = glm::normalize(target);
    view = glm::normalize(2 * glm::dot(n, l) * n - l); // R_V = l
  }
  if (model == SpecularModel::BlinnPhong && glm::dot(view, n) < 0)
  {
    view = view - 2 * glm::dot(view, n) * n;
  }
  return view;
}

/// |shape − point| at q for one normal and view, from shapeFactors() and shapePointFactors(),
/// with the slack the computed truth needs: its quadrature's error estimate plus 1e-9 of the
/// factors (the closed forms hold 1e-12, the quadrature 1e-10: TestLightShapes.cxx).
struct Truth
{
  double Diffuse = 0, Specular = 0, SlackDiffuse = 0, SlackSpecular = 0;
  phong::ShapeFactors<double> Shape, Point;
};

Truth truth(const Config& k, const V& q, const V& n, const V& view, SpecularModel model,
  double shininess, bool specular)
{
  phong::ShapeOptions<double> o;
  o.Specular = specular;
  const phong::ShapeFactors<double> f =
    phong::shapeFactors(k.Shape, k.Light, q, n, view, model, shininess, o);
  const phong::ShapeFactors<double> g =
    phong::shapePointFactors(k.Shape, k.Light, q, n, view, model, shininess, specular);
  EXPECT_EQ(f.Status, phong::ShapeStatus::Ok);
  EXPECT_EQ(g.Status, phong::ShapeStatus::Ok);
  Truth t;
  t.Shape = f;
  t.Point = g;
  t.Diffuse = std::fabs(f.Diffuse - g.Diffuse);
  t.Specular = std::fabs(f.Specular - g.Specular);
  t.SlackDiffuse = 1e-9 * (f.Diffuse + g.Diffuse) + 1e-300;
  t.SlackSpecular = 1e-9 * (f.Specular + g.Specular) + 4 * f.SpecularError + 1e-300;
  return t;
}

/// Checks one bound against one truth and keeps the largest truth/bound seen.
struct Tally
{
  std::string Name;
  int Checks = 0, Finite = 0, Zero = 0, SlackOnly = 0; // SlackOnly: bound < truth ≤ bound + slack
  double Worst = 0; // max over checks of truth / bound (≤ 1 passes)
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  void check(double bound, double diff, double slack, const char* term)
  {
    ++this->Checks;
    this->Finite += std::isfinite(bound) ? 1 : 0;
    this->Zero += bound == 0 ? 1 : 0;
    EXPECT_GE(bound, 0) << this->Name << " " << term;
    EXPECT_LE(diff, bound + slack) << this->Name << " #" << this->Checks << " " << term;
    this->SlackOnly += diff > bound && bound > 0 ? 1 : 0;
    if (bound > 0 && std::isfinite(bound))
    {
      this->Worst = std::max(this->Worst, diff / bound);
    }
  }
  ~Tally()
  {
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - this->Start)
        .count();
    std::printf("measured: %s: %d checks, %d finite bounds (%d zero), max truth/bound %.3f, "
                "%d nonzero bounds passed by the truth's slack only (%.0f ms)\n",
      this->Name.c_str(), this->Checks, this->Finite, this->Zero, this->Worst, this->SlackOnly, ms);
  }
};

/// A unit vector within `kappa` of the unit vector `axis`.
V withinCone(Random& rng, const V& axis, double kappa)
{
  const V perp = glm::normalize(glm::cross(axis, rng.unit()));
  const double t = kappa * std::sqrt(rng.uniform(0, 1));
  return std::cos(t) * axis + std::sin(t) * perp;
}

/// One random configuration, one of five ways (by turns): a point with its normal, a point
/// without one (random normals), a region with a normal, a region without one (points and
/// normals sampled in it), and a region or a point with a cone of normals
/// (shapePointBoundCone); the diffuse factor and a random (model, n) specular one.
void checkConfig(Random& rng, const Config& k, int mode, Tally& tally)
{
  const bool region = mode == 2 || mode == 3 || (mode == 4 && rng.pick(2) == 0);
  const bool withNormal = mode == 0 || mode == 2;
  const double reach = region ? rng.logUniform(1e-3, 0.9) * nearestDistance(k) : 0;
  const double kappa = mode == 4 ? rng.uniform(0, 1.2) : 0;
  const V n0 = randomNormal(rng, k, V(0));
  const SpecularModel model = rng.pick(2) == 0 ? SpecularModel::Phong : SpecularModel::BlinnPhong;
  const double shininess = kExponents[rng.pick(6)];
  const phong::ShapePointBound<double> b = mode == 4
    ? phong::shapePointBoundCone(k.Shape, k.Light, V(0), reach, &n0, kappa, model, shininess, true)
    : phong::shapePointBound(
        k.Shape, k.Light, V(0), reach, withNormal ? &n0 : nullptr, model, shininess, true);
  for (int sample = 0; sample < (region ? 2 : 1); ++sample)
  {
    const V q = region ? (sample == 0 ? reach * rng.unit() : rng.inBall(reach)) : V(0);
    const V n =
      mode == 4 ? withinCone(rng, n0, kappa) : (withNormal ? n0 : randomNormal(rng, k, q));
    const Truth t = truth(k, q, n, randomView(rng, k, q, n, model), model, shininess, true);
    tally.check(b.Diffuse, t.Diffuse, t.SlackDiffuse, "diffuse");
    tally.check(
      b.Specular, t.Specular, t.SlackSpecular, model == SpecularModel::Phong ? "Phong" : "Blinn");
  }
}

void neverBelow(phong::LightShapeKind kind, const char* name, unsigned seed, int count)
{
  Random rng(seed);
  for (const bool isNear : { true, false })
  {
    Tally tally{ std::string(name) +
      (isNear ? ", near (d/size 1.02 to 20)" : ", far (d/size 20 to 1000)") };
    for (int i = 0; i < count; ++i)
    {
      const Config k = randomConfig(rng, kind, isNear ? 1.02 : 20, isNear ? 20 : 1000);
      checkConfig(rng, k, i % 5, tally);
    }
  }
}

double median(std::vector<double> x)
{
  if (x.empty())
  {
    return 0;
  }
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}
} // namespace

// ---------------------------------------------------------------------------------------------
// The lemmas: Phong's and Blinn's lobes along great circles, by finite differences in long
// double, never above the constants lobeSmoothness() uses (docs §3), and Phong's reached.

TEST(LightShapeBound, LobeConstantsHoldAlongGreatCircles)
{
  using LD = long double;
  using VL = phong::Vec3<LD>;
  Random rng(1);
  for (const SpecularModel model : { SpecularModel::Phong, SpecularModel::BlinnPhong })
  {
    for (const double n : { 1.0, 2.0, 3.0, 8.0, 32.0, 128.0, 1000.0 })
    {
      const double lowest = model == SpecularModel::Phong ? 0.3 : rng.uniform(0.05, 1.2);
      const phong::pointbound::Elevation<double> e{ std::sin(lowest), std::cos(lowest), 1 };
      const phong::pointbound::Smoothness<double> s =
        phong::pointbound::lobeSmoothness(e, model, n);
      double worst1 = 0, worst2 = 0;
      for (int i = 0; i < 4000; ++i)
      {
        const V nd = rng.unit();
        V vd = rng.unit();
        vd = glm::dot(vd, nd) < 0 ? vd - 2 * glm::dot(vd, nd) * nd : vd; // N·V ≥ 0
        const VL N(nd), Vw(vd), R = LD(2) * glm::dot(N, Vw) * N - Vw;
        // ω near the lobe's peak half the time; every stencil point above the elevation.
        V w = i % 2 == 0 ? glm::normalize(V(R) + rng.uniform(0, 0.5) * rng.unit()) : rng.unit();
        const V tau = glm::normalize(glm::cross(w, rng.unit()));
        auto at = [&](LD t) { return std::cos(t) * VL(w) + std::sin(t) * VL(tau); };
        auto lobe = [&](LD t)
        {
          const LD c = model == SpecularModel::Phong ? glm::dot(at(t), R)
                                                     : glm::dot(N, glm::normalize(at(t) + Vw));
          return std::pow(std::max(c, LD(0)), LD(n));
        };
        const LD h = 2e-4L, sinLowest = std::sin(LD(lowest));
        if (!(glm::dot(at(-h), N) > sinLowest && glm::dot(at(h), N) > sinLowest))
        {
          continue; // every stencil point above the elevation (the arc is short)
        }
        const LD d1 = (lobe(h) - lobe(-h)) / (2 * h);
        const LD d2 = (lobe(h) - 2 * lobe(0) + lobe(-h)) / (h * h);
        worst1 = std::max(worst1, static_cast<double>(std::fabs(d1)) / s.L1);
        if (n >= 2)
        {
          worst2 = std::max(worst2, static_cast<double>(std::fabs(d2)) / s.K2);
        }
      }
      const char* m = model == SpecularModel::Phong ? "Phong" : "Blinn";
      std::printf("measured: lobe lemma %s n = %g: max |g'|/L1 %.3f, max |g''|/K2 %.3f\n", m, n,
        worst1, worst2);
      EXPECT_LE(worst1, 1 + 1e-6) << m << " n = " << n;
      EXPECT_LE(worst2, 1 + 1e-3) << m << " n = " << n;
      if (model == SpecularModel::Phong && n >= 2)
      {
        EXPECT_GE(worst2, 0.9) << "Phong's sup |g''| = n is reached at the axis";
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Never below the truth.

TEST(LightShapeBound, SphereNeverBelowTruth)
{
  neverBelow(phong::LightShapeKind::Sphere, "sphere", 2, 1000);
}

TEST(LightShapeBound, RectangleNeverBelowTruth)
{
  neverBelow(phong::LightShapeKind::Rectangle, "rectangle", 3, 1000);
}

// ---------------------------------------------------------------------------------------------
// Useful: tight far from a small source, falling as s², and exact where it says so.

namespace
{
/// View vectors the bound must cover at q: the lobe aimed at the source's centre and at
/// points of it, at the horizon on the far side of the source (Blinn's worst), and random.
std::vector<V> probeViews(Random& rng, const Config& k, const V& q, const V& n, SpecularModel model)
{
  const V w = glm::normalize(k.Light - q);
  std::vector<V> views{ glm::normalize(2 * glm::dot(n, w) * n - w) };
  const V across = w - glm::dot(w, n) * n;
  if (glm::length(across) > 0)
  {
    views.push_back(-glm::normalize(across));
    views.push_back(glm::normalize(-glm::normalize(across) + 0.2 * n));
  }
  while (views.size() < 8)
  {
    views.push_back(randomView(rng, k, q, n, model));
  }
  return views;
}

/// bound/true at single points with their normal, far from the source (d/size 20 to 200),
/// the source wholly above the horizon: the truth the larger of the lobe aimed at the
/// source's centre ("aimed") and the largest over probeViews() ("probed": the bound holds for
/// every view vector, so that is the comparison). Asserts the probed median within the factor
/// stated for each term (docs/light-shape-bound.md §7).
void tightness(phong::LightShapeKind kind, const char* name, unsigned seed, double diffuseFactor,
  double phongFactor, double blinnFactor)
{
  Random rng(seed);
  const bool sphere = kind == phong::LightShapeKind::Sphere;
  for (int term = 0; term < 3; ++term)
  {
    const SpecularModel model = term == 2 ? SpecularModel::BlinnPhong : SpecularModel::Phong;
    for (const double n : { 2.0, 8.0, 32.0, 1000.0 })
    {
      if (term == 0 && (n != 2 || sphere))
      {
        continue; // the diffuse factor once; the sphere's is exactly the point (below)
      }
      std::vector<double> aimed, probed;
      while (probed.size() < (term == 0 ? 400u : 24u))
      {
        const Config k = randomConfig(rng, kind, 20, 200);
        const V n0 = glm::normalize(rng.unit() + 1.2 * glm::normalize(k.Light)); // N·ĉ > 0.55
        const phong::ShapePointBound<double> b =
          phong::shapePointBound(k.Shape, k.Light, V(0), 0.0, &n0, model, n, term != 0);
        const double bound = term == 0 ? b.Diffuse : b.Specular;
        const std::vector<V> views = probeViews(rng, k, V(0), n0, model); // [0]: aimed
        auto diffAt = [&](std::size_t j)
        {
          const Truth t = truth(k, V(0), n0, views[j], model, n, term != 0);
          return term == 0 ? t.Diffuse : t.Specular;
        };
        double worst = diffAt(0);
        aimed.push_back(bound / worst);
        for (std::size_t j = 1; j < (term == 0 ? 1 : views.size()); ++j) // diffuse: V unused
        {
          worst = std::max(worst, diffAt(j));
        }
        probed.push_back(bound / worst);
      }
      const double med = median(probed);
      const char* what = term == 0 ? "diffuse" : (term == 1 ? "Phong" : "Blinn");
      const std::string label = term == 0 ? "" : " n = " + std::to_string(static_cast<int>(n));
      std::printf("measured: tightness %s %s%s: bound/true median %.2f (aimed lobe %.2f), "
                  "min %.2f, max %.3g\n",
        name, what, label.c_str(), med, median(aimed),
        *std::min_element(probed.begin(), probed.end()),
        *std::max_element(probed.begin(), probed.end()));
      EXPECT_LE(med, term == 0 ? diffuseFactor : (term == 1 ? phongFactor : blinnFactor))
        << name << " " << what << label;
    }
  }
}

/// Regions without a normal: the bound against the largest truth found over 40 sampled
/// points, normals (a third cutting the horizon through the source) and views in the ball.
void regionTightness(phong::LightShapeKind kind, const char* name, unsigned seed)
{
  Random rng(seed);
  std::vector<double> diffuse, specular;
  for (int i = 0; i < 8; ++i)
  {
    const Config k = randomConfig(rng, kind, 20, 200);
    const double reach = 0.3 * nearestDistance(k);
    const phong::ShapePointBound<double> b = phong::shapePointBound(
      k.Shape, k.Light, V(0), reach, nullptr, SpecularModel::Phong, 8.0, true);
    double worstD = 0, worstS = 0;
    for (int s = 0; s < 40; ++s)
    {
      const V q = rng.inBall(reach), n = randomNormal(rng, k, q);
      const Truth t = truth(
        k, q, n, randomView(rng, k, q, n, SpecularModel::Phong), SpecularModel::Phong, 8.0, true);
      worstD = std::max(worstD, t.Diffuse);
      worstS = std::max(worstS, t.Specular);
    }
    diffuse.push_back(b.Diffuse / worstD);
    specular.push_back(b.Specular / worstS);
  }
  std::printf("measured: region (reach 0.3 of the distance, no normal) %s: bound / largest "
              "sampled truth, median diffuse %.1f, Phong n = 8 %.1f\n",
    name, median(diffuse), median(specular));
}

/// The bound and the truth as the source shrinks by halves about a fixed point and normal.
void shrinking(phong::LightShapeKind kind, const char* name, SpecularModel model, double n)
{
  Random rng(7);
  Config k = randomConfig(rng, kind, 4, 4);
  const V w = glm::normalize(k.Light), n0 = glm::normalize(V(0.3, -0.2, 0.1) + w);
  const V view = glm::normalize(2 * glm::dot(n0, w) * n0 - w);
  double previous = 0, prevTruth = 0, pointValue = 0;
  std::string line;
  for (int level = 0; level < 8; ++level)
  {
    const phong::ShapePointBound<double> b =
      phong::shapePointBound(k.Shape, k.Light, V(0), 0.0, &n0, model, n, true);
    const Truth t = truth(k, V(0), n0, view, model, n, true);
    const double bound =
      kind == phong::LightShapeKind::Sphere ? b.Specular : b.Diffuse + b.Specular;
    const double diff = kind == phong::LightShapeKind::Sphere ? t.Specular : t.Diffuse + t.Specular;
    if (level >= 5)
    {
      EXPECT_NEAR(previous / bound, 4, 0.3) << name << " level " << level;
      EXPECT_NEAR(prevTruth / diff, 4, 0.3) << name << " level " << level;
    }
    char cell[64];
    std::snprintf(cell, sizeof cell, " %.2f", bound / diff);
    line += cell;
    previous = bound;
    prevTruth = diff;
    pointValue = t.Point.Diffuse + t.Point.Specular;
    k.Shape.Radius /= 2;
    k.Shape.AxisU /= 2.0;
    k.Shape.AxisV /= 2.0;
  }
  // shapePointFactors() is the limit: at d/size 512 the two agree to ~n·(1/512)².
  EXPECT_LT(prevTruth, 1e-4 * pointValue) << name;
  std::printf("measured: shrinking %s by halves from d/size 4: bound/true%s (each halving "
              "divides both by 4)\n",
    name, line.c_str());
}
} // namespace

TEST(LightShapeBound, TightFarFromASmallSource)
{
  tightness(phong::LightShapeKind::Rectangle, "rectangle", 4, 5, 5, 15);
  tightness(phong::LightShapeKind::Sphere, "sphere", 5, 0, 3.5, 15);
  regionTightness(phong::LightShapeKind::Rectangle, "rectangle", 6);
  regionTightness(phong::LightShapeKind::Sphere, "sphere", 7);
}

TEST(LightShapeBound, FallsAsTheSquareOfTheSize)
{
  shrinking(
    phong::LightShapeKind::Rectangle, "rectangle, diffuse + Phong n = 8", SpecularModel::Phong, 8);
  shrinking(phong::LightShapeKind::Sphere, "sphere, Blinn n = 32", SpecularModel::BlinnPhong, 32);
}

TEST(LightShapeBound, SphereAboveTheHorizonIsThePointExactly)
{
  // Lambert over a sphere wholly above the horizon: the bound is 0 and the two agree to
  // 1e-13 relative, for r from 1e-9·d to 0.999·d.
  Random rng(8);
  for (int i = 0; i < 200; ++i)
  {
    Config k;
    k.Shape.Kind = phong::LightShapeKind::Sphere;
    const double d = rng.logUniform(1e-3, 1e3);
    k.Shape.Radius = d * rng.logUniform(1e-9, 0.999);
    k.Light = d * rng.unit();
    const V n = rng.unit();
    if (glm::dot(n, k.Light) > k.Shape.Radius) // wholly above the horizon
    {
      const phong::ShapePointBound<double> b =
        phong::shapePointBound(k.Shape, k.Light, V(0), 0.0, &n, SpecularModel::Phong, 1.0, false);
      EXPECT_EQ(b.Diffuse, 0);
      EXPECT_EQ(b.Specular, 0);
      EXPECT_LE(truth(k, V(0), n, n, SpecularModel::Phong, 1.0, false).Diffuse,
        1e-13 * glm::dot(n, k.Light) / (d * d * d));
    }
  }
}

namespace
{
/// The specular bound of the default rectangle 8 below the origin, in T.
template <typename T>
double rectangleSpecularBound()
{
  phong::LightShape<T> r;
  r.Kind = phong::LightShapeKind::Rectangle;
  const phong::Vec3<T> n(0, 0, 1);
  return static_cast<double>(phong::shapePointBound(
    r, phong::Vec3<T>(0, 0, -8), phong::Vec3<T>(0), T(0), &n, SpecularModel::Phong, T(8), true)
                               .Specular);
}
} // namespace

TEST(LightShapeBound, EdgesOfTheDomain)
{
  phong::LightShape<double> sphere, rect, point;
  sphere.Kind = phong::LightShapeKind::Sphere;
  sphere.Radius = 1;
  rect.Kind = phong::LightShapeKind::Rectangle; // u = (0.5, 0, 0), v = (0, 0.5, 0): emits +z
  const V n(0, 0, 1), down(0, 0, -1);
  auto bound = [&](const phong::LightShape<double>& s, const V& light, double reach,
                 const V* normal, double shininess = 8)
  {
    return phong::shapePointBound(
      s, light, V(0), reach, normal, SpecularModel::Phong, shininess, true);
  };
  // The region touching the source: no finite bound.
  EXPECT_EQ(bound(sphere, V(0, 0, 3), 2.0, &n).Diffuse, kInf);
  EXPECT_EQ(bound(rect, V(0, 0, -1), 1.0, nullptr).Specular, kInf);
  // Behind the rectangle, or the source below every horizon: both factors vanish, bound 0.
  EXPECT_EQ(bound(rect, V(0, 0, 1), 0.5, nullptr).Diffuse, 0);
  EXPECT_EQ(bound(sphere, V(0, 0, 5), 1.0, &down).Specular, 0);
  // A point shape, and a specular factor not asked for.
  EXPECT_EQ(bound(point, V(0, 0, 5), 1.0, nullptr).Diffuse, 0);
  EXPECT_EQ(
    phong::shapePointBound(sphere, V(0, 0, 5), V(0), 0.0, &n, SpecularModel::Phong, 8.0, false)
      .Specular,
    0);
  // Invalid input: infinity (the exact path reports the status).
  phong::LightShape<double> flat = rect;
  flat.AxisV = flat.AxisU;
  EXPECT_EQ(bound(flat, V(0, 0, -5), 0.0, &n).Diffuse, kInf);
  EXPECT_EQ(bound(sphere, V(0, 0, 5), std::nan(""), &n).Diffuse, kInf);
  EXPECT_EQ(bound(sphere, V(0, 0, 5), 0.0, &n, -1).Diffuse, kInf);
  EXPECT_EQ(
    phong::shapePointFactors(flat, V(0, 0, -5), V(0), n, n, SpecularModel::Phong, 8.0, true).Status,
    phong::ShapeStatus::Degenerate);
  // n = 0 over a sphere above the horizon: the bound is the cap's excess tan²(α/2)/d², exact.
  const V far(0, 0, 5);
  const double excess = bound(sphere, far, 0.0, &n, 0).Specular;
  const Truth t = truth(Config{ sphere, far, 1 }, V(0), n, n, SpecularModel::Phong, 0, true);
  EXPECT_NEAR(excess, t.Specular, 1e-9 * t.Specular);
  // The normal cone: half-angle 0 is the normal itself, π every normal.
  const phong::ShapePointBound<double> one = bound(rect, V(0, 0, -8), 0.0, &n);
  const phong::ShapePointBound<double> cone0 = phong::shapePointBoundCone(
    rect, V(0, 0, -8), V(0), 0.0, &n, 0.0, SpecularModel::Phong, 8.0, true);
  const phong::ShapePointBound<double> coneAll = phong::shapePointBoundCone(
    rect, V(0, 0, -8), V(0), 0.0, &n, 3.2, SpecularModel::Phong, 8.0, true);
  const phong::ShapePointBound<double> none = bound(rect, V(0, 0, -8), 0.0, nullptr);
  EXPECT_EQ(one.Specular, cone0.Specular);
  EXPECT_EQ(coneAll.Specular, none.Specular);
  EXPECT_LT(one.Specular, none.Specular);
  // float and long double: the same bound to their precision.
  EXPECT_NEAR(rectangleSpecularBound<float>(), one.Specular, 1e-5 * one.Specular);
  EXPECT_NEAR(rectangleSpecularBound<long double>(), one.Specular, 1e-12 * one.Specular);
}
