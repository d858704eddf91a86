// SPDX-License-Identifier: BSD-3-Clause
// Distributed lights (LightShapes.h) at their limits: shrinking to the point light (the sphere
// to the inverse-square point light, the rectangle to it times the emitter cosine), the sphere
// wholly above the horizon with ks = 0 (exactly the point light), a scene translated to
// coordinates of 1e8 (camera-relative inputs give the same bits), and Arvo's rounding bound
// against the reference. Each test prints what it measured ("measured:" lines).
#include "LightShapesCases.h"

#include <gtest/gtest.h>

using namespace lightcases;

namespace
{
/// The point light the shapes tend to: inverse-square (attenuation (0, 0, 1)), no cone.
phong::Light<double> pointLight(const V& position)
{
  phong::Light<double> l;
  l.Positional = true;
  l.Position = position;
  l.Color = V(0.9, 0.7, 0.5);
  l.Attenuation = V(0, 0, 1);
  return l;
}

double relDiff(double a, double b)
{
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

/// The relative distance of a shape's terms from the point light's (times `cosine`), per term:
/// diffuse, Phong n = 32, Blinn n = 32.
std::array<double, 3> fromThePoint(const phong::Light<double>& light,
  const phong::LightShape<double>& shape, const V& p, const V& n, const V& v, double cosine)
{
  const phong::LightShape<double> point;
  std::array<double, 3> d{};
  int i = 0;
  for (auto model : { phong::SpecularModel::Phong, phong::SpecularModel::BlinnPhong })
  {
    const phong::ShapeTerms<double> s = phong::shapeTerms(light, shape, p, n, v, model, 32.0);
    const phong::ShapeTerms<double> q = phong::shapeTerms(light, point, p, n, v, model, 32.0);
    EXPECT_EQ(s.Status, phong::ShapeStatus::Ok);
    if (i == 0)
    {
      d[i++] = relDiff(s.Diffuse.x, cosine * q.Diffuse.x);
    }
    d[i++] = relDiff(s.Specular.x, cosine * q.Specular.x);
  }
  return d;
}

/// Shrinking a source by 10 at each step: the distance from the point light falls as the size
/// squared (the first-order Taylor term integrates to zero over a centrally symmetric source),
/// i.e. by at least 50 a step, down to the quadrature's tolerance.
void expectSecondOrder(const char* what, const std::vector<std::array<double, 3>>& steps)
{
  const char* term[3] = { "diffuse", "Phong 32", "Blinn 32" };
  for (int t = 0; t < 3; ++t)
  {
    std::string line = std::string("measured: ") + what + ", " + term[t] + ": |shape/point − 1|";
    for (size_t k = 0; k < steps.size(); ++k)
    {
      char cell[32];
      std::snprintf(cell, sizeof cell, " %.1e", steps[k][t]);
      line += cell;
      const double floor = 4e-10; // the quadrature's 1e-10, with room
      if (k > 0 && steps[k - 1][t] > 100 * floor)
      {
        EXPECT_LE(steps[k][t], steps[k - 1][t] / 50 + floor)
          << what << ", " << term[t] << ", step " << k;
      }
    }
    EXPECT_LE(steps.back()[t], 1e-9) << what << ", " << term[t];
    std::printf("%s\n", line.c_str());
  }
}
} // namespace

TEST(LightShapeLimits, SphereShrinksToThePointLight)
{
  const V position(0.3, -0.2, 1.4);
  const phong::Light<double> light = pointLight(position);
  const V n = glm::normalize(V(0.1, 0.2, 1)), l = glm::normalize(position);
  const V v = glm::normalize(2 * glm::dot(n, l) * n - l + V(0.05, 0, 0)); // highlight near it
  std::vector<std::array<double, 3>> steps;
  for (double s = 0.3; s > 2e-7; s /= 10)
  {
    phong::LightShape<double> ball;
    ball.Kind = phong::LightShapeKind::Sphere;
    ball.Radius = s * glm::length(position);
    steps.push_back(fromThePoint(light, ball, V(0), n, v, 1));
  }
  expectSecondOrder("sphere r/d 0.3 to 3e-7 (by 10)", steps);
}

TEST(LightShapeLimits, RectangleShrinksToThePointLightTimesItsCosine)
{
  const V position(0.3, -0.2, 1.4);
  const phong::Light<double> light = pointLight(position);
  const V n = glm::normalize(V(0.1, 0.2, 1)), l = glm::normalize(position);
  const V v = glm::normalize(2 * glm::dot(n, l) * n - l + V(0.05, 0, 0));
  // Tilted 30° from facing the point: the emitter cosine n_e·(p − P)/|p − P| is cos 30°.
  const V ne = glm::normalize(-l + 0.57735 * glm::normalize(glm::cross(l, V(0, 1, 0))));
  const V a = glm::normalize(glm::cross(ne, V(0, 1, 0))), b = glm::cross(ne, a); // a × b = ne
  const double cosine = std::max(glm::dot(ne, -position) / glm::length(position), 0.0);
  std::vector<std::array<double, 3>> steps;
  for (double s = 0.3; s > 2e-7; s /= 10)
  {
    phong::LightShape<double> panel;
    panel.Kind = phong::LightShapeKind::Rectangle;
    panel.AxisU = s * glm::length(position) * a;
    panel.AxisV = 0.5 * s * glm::length(position) * b;
    steps.push_back(fromThePoint(light, panel, V(0), n, v, cosine));
  }
  std::printf(
    "measured: rectangle's emitter cosine %.6f (one-sided: π·Ip in all, the point 4π·Ip)\n",
    cosine);
  expectSecondOrder("rectangle size/d 0.3 to 3e-7 (by 10)", steps);
  // Facing away: nothing.
  phong::LightShape<double> away;
  away.Kind = phong::LightShapeKind::Rectangle;
  away.AxisU = 0.1 * b;
  away.AxisV = 0.1 * a;
  const phong::ShapeTerms<double> t =
    phong::shapeTerms(light, away, V(0), n, v, phong::SpecularModel::Phong, 32.0);
  EXPECT_EQ(t.Diffuse.x, 0);
  EXPECT_EQ(t.Specular.x, 0);
}

TEST(LightShapeLimits, SphereWhollyAboveTheHorizonIsThePointLight)
{
  // ks = 0, the cap wholly above the horizon (z ≥ r): Lambert over the cap is π r² z/d³, so
  // the sphere's diffuse term is the point light's, for any radius below the distance.
  reseed(31);
  phong::ShapeOptions<double> diffuseOnly;
  diffuseOnly.Specular = false;
  double worst = 0, worstRef = 0;
  int count = 0;
  for (double ratio : { 1e-9, 1e-6, 1e-3, 0.1, 0.5, 0.9, 0.99, 0.999 })
  {
    for (int i = 0; i < 8; ++i)
    {
      const V c = logUniform(1e-3, 1e3) * unitVector();
      const double d = glm::length(c), r = ratio * d;
      // N within the angle that keeps z = N·c ≥ r: cos β ≥ r/d.
      const double beta = uniform(0, 0.999) * std::acos(ratio);
      const V side = glm::normalize(glm::cross(c, unitVector()));
      const V n = std::cos(beta) * (c / d) + std::sin(beta) * side;
      phong::LightShape<double> ball;
      ball.Kind = phong::LightShapeKind::Sphere;
      ball.Radius = r;
      const phong::Light<double> light = pointLight(c);
      const auto s =
        phong::shapeTerms(light, ball, V(0), n, n, phong::SpecularModel::Phong, 8.0, diffuseOnly);
      const auto q = phong::shapeTerms(light, phong::LightShape<double>(), V(0), n, n,
        phong::SpecularModel::Phong, 8.0, diffuseOnly);
      const double rel = relDiff(s.Diffuse.x, q.Diffuse.x);
      EXPECT_LE(rel, 1e-13) << "r/d " << ratio << " #" << i;
      worst = std::max(worst, rel);
      ++count;
      if (i == 0 && ratio >= 1e-3) // and against the reference (per unit Ip)
      {
        const LD truth = reference(sphere(c, r, n, n), Kind::Diffuse, 0);
        const double e = relError(s.Diffuse.x / light.Color.x, truth);
        EXPECT_LE(e, 1e-13) << "r/d " << ratio;
        worstRef = std::max(worstRef, e);
      }
    }
  }
  std::printf("measured: sphere wholly above the horizon, ks = 0, r/d 1e-9 to 0.999: %d cases, "
              "max |shape/point − 1| %.1e, max vs the reference %.1e\n",
    count, worst, worstRef);
}

TEST(LightShapeLimits, TranslatedSceneGivesTheSameBits)
{
  // The scene about the origin, and the same moved to coordinates of 1e8 (rounded there, to
  // 1.5e-8): given camera-relative (their differences from a point of the scene, exact by
  // Sterbenz's lemma), the terms are those of the rounded scene bit for bit, as given absolute;
  // only P − p enters. Against the reference the translated scene's own geometry is held to the
  // usual bounds.
  const V shift(1e8, -3e8, 2e8), eye(0.2, 0.1, 3);
  int checks = 0;
  double worst = 0;
  for (int shape = 0; shape < 2; ++shape)
  {
    Config k = shape == 0 ? rectangle(V(0.3, -0.2, 1.4), V(0.4, 0, 0.1), V(0, -0.3, 0), V(0), V(0))
                          : sphere(V(0.3, -0.2, 1.4), 0.25, V(0), V(0));
    const V point(0.05, 0.1, -0.02);
    k.N = glm::normalize(V(0.1, 0.2, 1));
    k.View = glm::normalize(eye - point);
    Config far = k, relative = k;
    far.P = k.P + shift;
    far.Point = point + shift;
    const V farEye = eye + shift;
    relative.P = far.P - farEye;
    relative.Point = far.Point - farEye;
    for (auto model : { phong::SpecularModel::Phong, phong::SpecularModel::BlinnPhong })
    {
      for (double n : { 1.0, 32.0, 1000.0 })
      {
        const phong::ShapeFactors<double> a = evaluate(far, model, n),
                                          b = evaluate(relative, model, n);
        EXPECT_EQ(a.Diffuse, b.Diffuse);
        EXPECT_EQ(a.Specular, b.Specular);
        const Kind what = model == phong::SpecularModel::Phong ? Kind::Phong : Kind::Blinn;
        const LD truth = reference(far, what, n);
        const Bound bound = boundFor(far, what, n, truth, specularTarget(a));
        EXPECT_LE(absError(a.Specular, truth), bound.Value);
        worst = std::max(worst, relError(a.Specular, truth));
        ++checks;
      }
    }
    const LD dt = reference(far, Kind::Diffuse, 0);
    EXPECT_LE(absError(evaluate(far, phong::SpecularModel::Phong, 1).Diffuse, dt),
      boundFor(far, Kind::Diffuse, 0, dt, kClosedForm).Value);
  }
  std::printf("measured: scene at 1e8: %d terms bit-identical given camera-relative, max rel err "
              "vs the reference %.1e\n",
    checks, worst);
}

TEST(LightShapeLimits, ArvoRoundingBoundHolds)
{
  // Arvo's closed form reports its rounding bound 8u·Σ|terms|·(1 + √n/8) (SpecularError); held
  // against the reference for the method's own R_V (so that R_V's rounding, the lobe's
  // conditioning, is not counted: the bound is the sums' and the polygon's).
  reseed(32);
  double worst = 0;
  int closed = 0, total = 0;
  for (double n : { 2.0, 3.0, 8.0, 33.0, 128.0, 1000.0, 10000.0 })
  {
    for (int i = 0; i < (n < 1000 ? 10 : 5); ++i)
    {
      Config k = randomRectangle();
      aimLobe(k);
      const phong::ShapeFactors<double> f = evaluate(k, phong::SpecularModel::Phong, n);
      ++total;
      if (f.Method != phong::SpecularMethod::ClosedForm)
      {
        continue;
      }
      ++closed;
      // The method's R_V (unit to within u: normalised again in long double, as the lobe
      // (1 − |ω − R_V|²/2)^n the method evaluates is, to first order, where (ω·R_V)^n would
      // carry |R_V|^n = 1 + n·u).
      ref::Integrand g = ref::integrand(Kind::Phong, L(k.N), L(k.View), n);
      g.R = glm::normalize(L(phong::safeNormalize(2 * glm::dot(k.N, k.View) * k.N - k.View)));
      const LD truth = ref::rectangle(L(k.P) - L(k.Point), L(k.Shape.AxisU), L(k.Shape.AxisV), g);
      const double err = absError(f.Specular, truth);
      EXPECT_LE(err, f.SpecularError) << "n " << n << " #" << i;
      worst = std::max(worst, err / f.SpecularError);
    }
  }
  std::printf("measured: Arvo's rounding bound: %d of %d random rectangles (highlight on them) in "
              "closed form, max error/bound %.2f\n",
    closed, total, worst);
}

TEST(LightShapeLimits, ConditioningBoundsTheChangeFromOneRounding)
{
  // The bounds' conditioning term u·A (LightShapesConditioning.h) against the change the
  // reference itself shows when every input moves by δ = 1e-11 relative in a random direction
  // (then |Δ|/δ is the first-order sensitivity A estimates): A must not be below it. On stiff
  // and random cases, diffuse and Phong 128.
  reseed(33);
  std::vector<Config> cases{ rectangle(V(1 + 1e-9, 0, -1e-9), V(1, 0, 0), V(0, 1, 0),
                               glm::normalize(V(0.2, 0, -1)), glm::normalize(V(0.1, 0.3, -1))),
    rectangle(V(0, 0, -1), V(0.5, 0, 0), V(0, 0.5, 0), glm::normalize(V(1, 0, 0.5 - 1e-9)),
      glm::normalize(V(0.3, 0.1, 1))),
    sphere(V(0, 0, 1), 0.3, V(std::sqrt(1 - 0.09 * (1 - 1e-6) * (1 - 1e-6)), 0, -0.3 * (1 - 1e-6)),
      glm::normalize(V(0.2, 0.1, 1))),
    randomRectangle(), randomSphere() };
  double worst = 0;
  const double delta = 1e-11;
  for (const Config& k : cases)
  {
    for (auto term : { std::pair<Kind, double>{ Kind::Diffuse, 0.0 }, { Kind::Phong, 128.0 } })
    {
      const LD truth = reference(k, term.first, term.second);
      const ref::Integrand g = ref::integrand(term.first, L(k.N), L(k.View), term.second);
      const LD a =
        lightcond::sensitivity(k.Shape.Kind == phong::LightShapeKind::Sphere, L(k.P) - L(k.Point),
          k.Shape.Radius, L(k.Shape.AxisU), L(k.Shape.AxisV), g, std::max(truth, LD(0)));
      double seen = 0;
      for (int i = 0; i < 3; ++i)
      {
        Config q = k;
        q.P = k.P + delta * glm::length(k.P) * unitVector();
        q.Shape.AxisU = k.Shape.AxisU + delta * glm::length(k.Shape.AxisU) * unitVector();
        q.Shape.AxisV = k.Shape.AxisV + delta * glm::length(k.Shape.AxisV) * unitVector();
        q.Shape.Radius = k.Shape.Radius * (1 + delta * uniform(-1, 1));
        q.N = glm::normalize(k.N + delta * unitVector());
        q.View = glm::normalize(k.View + delta * unitVector());
        seen = std::max(seen,
          static_cast<double>(std::fabs(reference(q, term.first, term.second) - truth) / delta));
      }
      EXPECT_LE(seen, static_cast<double>(a)) << "case " << &k - &cases[0] << " n " << term.second;
      worst = std::max(worst, seen / static_cast<double>(a));
    }
  }
  std::printf("measured: conditioning: the reference's change for δ = 1e-11 of every input, "
              "per δ, at most %.2f of A (5 cases × 2 terms × 3 directions)\n",
    worst);
}

TEST(LightShapeLimits, LobeZeroEdgeInWorldCoordinates)
{
  // A rectangle clipped along the lobe's zero (w·ω = 0): that edge's great circle has w as its
  // pole, where w's "foot" on it is rounding noise. Taken for the point nearest the lobe it once
  // turned the quadrature's axis 45° off the source: 0.062 in world coordinates against the
  // 1.1e-31 of the same scene relative to the eye (found by the filter's tests).
  const V eye(0.4, -2.2, 2.0), light(0.1, 0.2, 0.45), n(0, 0, 1);
  const V p(double(-0.7916666865348816f), double(0.2083333283662796f), 0);
  const V view = glm::normalize(eye - p);
  Config k = rectangle(light, V(0.25, 0.05, 0), V(0.03, -0.15, 0.02), n, view);
  k.Point = p;
  const double truth = static_cast<double>(reference(k, Kind::Phong, 32)); // Le ∫ lobe dω
  phong::LightShape<double> s = k.Shape;
  for (const V& origin : { V(0), eye })
  {
    const phong::ShapeFactors<double> f = phong::shapeFactors(
      s, light - origin, p - origin, n, view, phong::SpecularModel::Phong, 32.0);
    EXPECT_LE(relDiff(f.Specular, truth), 1e-9) << f.Specular << " against " << truth;
  }
}
