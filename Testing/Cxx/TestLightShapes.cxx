// SPDX-License-Identifier: BSD-3-Clause
// Distributed lights (LightShapes.h) against an independent long-double quadrature over the
// emitting surface (LightShapesReference.h): random configurations per shape, both specular
// models, shininess 0 to 1e4, the stiff cases by name and the error results. Each test prints
// what it measured ("measured:" lines; docs/distributed-lights.md quotes them). The limits,
// the translated scene and Arvo's rounding bound: TestLightShapeLimits.cxx.
#include "LightShapesCases.h"

#include <gtest/gtest.h>

using namespace lightcases;

TEST(LightShapes, GaussKronrodIsExactForPolynomials)
{
  // K15 integrates degree 22 exactly, G7 degree 13 (then the error estimate is rounding only):
  // every digit of the tables counts.
  for (int p = 0; p <= 22; ++p)
  {
    auto f = [p](long double x) { return std::pow(x, p); };
    const phong::Quadrature<long double> q = phong::gaussKronrod15<long double>(f, -1.0L, 1.0L);
    const long double exact = p % 2 == 1 ? 0.0L : 2.0L / (p + 1);
    EXPECT_NEAR(static_cast<double>(q.Value), static_cast<double>(exact), 1e-18) << p;
    if (p <= 13)
    {
      EXPECT_LE(static_cast<double>(q.Error), 1e-16) << p;
    }
  }
}

TEST(LightShapes, RectangleDiffuseRandom)
{
  reseed(1);
  Tally t{ "rectangle diffuse (Lambert, clipped), random" };
  for (int i = 0; i < 60; ++i)
  {
    checkDiffuse(t, randomRectangle());
  }
}

TEST(LightShapes, SphereDiffuseRandom)
{
  reseed(2);
  Tally t{ "sphere diffuse (cap cut by the horizon), random" };
  for (int i = 0; i < 60; ++i)
  {
    checkDiffuse(t, randomSphere());
  }
}

TEST(LightShapes, RectanglePhongRandom)
{
  reseed(3);
  randomSpecular("rectangle", randomRectangle, phong::SpecularModel::Phong,
    { 1, 2, 3, 8, 33, 128, 1000, 10000 }, 10);
}

TEST(LightShapes, RectangleBlinnRandom)
{
  reseed(4);
  randomSpecular(
    "rectangle", randomRectangle, phong::SpecularModel::BlinnPhong, { 1, 8, 128, 1000, 10000 }, 8);
}

TEST(LightShapes, SpherePhongRandom)
{
  reseed(5);
  randomSpecular(
    "sphere", randomSphere, phong::SpecularModel::Phong, { 1, 8, 128, 1000, 10000 }, 8);
}

TEST(LightShapes, SphereBlinnRandom)
{
  reseed(6);
  randomSpecular("sphere", randomSphere, phong::SpecularModel::BlinnPhong, { 1, 8, 128, 10000 }, 6);
}

TEST(LightShapes, ShininessNotWholeAndZero)
{
  reseed(7);
  randomSpecular(
    "rectangle", randomRectangle, phong::SpecularModel::Phong, { 0, 0.5, 7.25, 300.5 }, 3);
  randomSpecular("sphere", randomSphere, phong::SpecularModel::Phong, { 0, 1.5, 7.25, 300.5 }, 3);
}

// ---------------------------------------------------------------------------------------------
// The stiff cases, each a row of docs/distributed-lights.md's table: every term against the
// reference, relative error (C: closed form, Q: quadrature), within the bounds above.

namespace
{
V mirror(const V& l, const V& n)
{
  return glm::normalize(2 * glm::dot(n, l) * n - l);
}

/// One row of the table: each term's relative error against the reference, its method (C
/// closed form, Q quadrature), and the bound's relative size (target + 4·u·A/truth, where
/// κu = u·A/truth is the conditioning, printed when above 1e-13).
void stiffRow(const std::string& name, const Config& k,
  std::initializer_list<double> exponents = { 1.0, 128.0, 10000.0 })
{
  std::string line = "measured: stiff | " + name + " |";
  auto record =
    [&](const char* term, double value, LD truth, const Bound& bound, phong::SpecularMethod m)
  {
    EXPECT_LE(absError(value, truth), bound.Value)
      << name << ", " << term << ": " << value << " vs " << static_cast<double>(truth);
    char cell[128], kappa[32] = "";
    const double rel =
      static_cast<double>(bound.Value / std::max(truth, LD(std::numeric_limits<double>::min())));
    if (bound.Conditioning > 1e-13)
    {
      std::snprintf(kappa, sizeof kappa, " (κu %.0e)", bound.Conditioning);
    }
    std::snprintf(cell, sizeof cell, " %s %.1e%s ≤ %.0e%s |", term, relError(value, truth),
      m == phong::SpecularMethod::ClosedForm ? " C"
                                             : (m == phong::SpecularMethod::Quadrature ? " Q" : ""),
      rel, kappa);
    line += cell;
  };
  const phong::ShapeFactors<double> d = evaluate(k, phong::SpecularModel::Phong, 1);
  ASSERT_EQ(d.Status, phong::ShapeStatus::Ok) << name;
  const LD dt = reference(k, Kind::Diffuse, 0);
  record("diffuse", d.Diffuse, dt, boundFor(k, Kind::Diffuse, 0, dt, kClosedForm),
    phong::SpecularMethod::ClosedForm);
  for (double n : exponents)
  {
    const phong::ShapeFactors<double> f = evaluate(k, phong::SpecularModel::Phong, n);
    const LD t = reference(k, Kind::Phong, n);
    const std::string term = "Phong " + std::to_string(static_cast<int>(n));
    record(
      term.c_str(), f.Specular, t, boundFor(k, Kind::Phong, n, t, specularTarget(f)), f.Method);
  }
  const phong::ShapeFactors<double> b = evaluate(k, phong::SpecularModel::BlinnPhong, 128);
  const LD bt = reference(k, Kind::Blinn, 128);
  record(
    "Blinn 128", b.Specular, bt, boundFor(k, Kind::Blinn, 128, bt, specularTarget(b)), b.Method);
  std::printf("%s\n", line.c_str());
}

/// A square of half-side a about c, facing the point (normal +z, the point above it).
Config square(const V& c, double a, const V& n, const V& view)
{
  return rectangle(c, V(a, 0, 0), V(0, a, 0), n, view);
}
} // namespace

TEST(LightShapesStiff, RectangleOf1e12sr)
{
  const V c(0.3, -0.2, -1);
  const double a = std::sqrt(1e-12 * std::pow(glm::length(c), 3) / 4); // Ω = 4a²h/|c|³
  const V n = glm::normalize(glm::normalize(c) + V(0.3, 0, 0));        // facing it, 17° off
  stiffRow("rectangle of 1e-12 sr, highlight on it", square(c, a, n, mirror(glm::normalize(c), n)));
  const V off = glm::normalize(glm::normalize(c) + V(0.02, 0, 0));
  stiffRow("rectangle of 1e-12 sr, lobe 0.02 rad off", square(c, a, n, mirror(off, n)));
  const V h = glm::normalize(glm::cross(c, V(0, 1, 0.1))); // the horizon through its middle
  const V hn = glm::dot(h, V(0, 0, -1)) < 0 ? -h : h;
  // (Not the mirror view here: with N·L = 0 it is V = −L, where Blinn's half vector is undefined.)
  stiffRow("rectangle of 1e-12 sr, horizon through it",
    square(c, a, hn, glm::normalize(hn + V(0.2, 0.5, 0.1))));
}

TEST(LightShapesStiff, PointNearTheRectanglesPlane)
{
  const V n = glm::normalize(V(0.2, 0, -1)), view = glm::normalize(V(0.1, 0.3, -1));
  stiffRow("1e-9 above a 2x2 square (nearly a hemisphere)", square(V(0.3, 0.2, -1e-9), 1, n, view));
  stiffRow("1e-9 above its plane, 0.5 beside it",
    square(V(1.5, 0, -1e-9), 1, glm::normalize(V(1, 0, -0.5)), glm::normalize(V(1, 0.2, -0.2))));
  stiffRow("1e-9 above and beside an edge", square(V(1 + 1e-9, 0, -1e-9), 1, n, view));
}

TEST(LightShapesStiff, RectangleGrazingHorizon)
{
  // The horizon plane N·x = 0 leaves the strip x ∈ [0.5 − 1e-9, 0.5] of the square above it.
  const double x0 = 0.5 - 1e-9;
  const V n = glm::normalize(V(1, 0, x0)), view = glm::normalize(V(0.3, 0.1, 1));
  stiffRow("horizon leaves a 1e-9 strip", square(V(0, 0, -1), 0.5, n, view));
  const V n2 = glm::normalize(V(1, 0, 0.5 + 1e-9)); // and one that leaves nothing
  const phong::ShapeFactors<double> f =
    evaluate(square(V(0, 0, -1), 0.5, n2, view), phong::SpecularModel::Phong, 8);
  EXPECT_EQ(f.Diffuse, 0);
  EXPECT_EQ(f.Specular, 0);
}

TEST(LightShapesStiff, PointInOrBehindTheRectanglesPlane)
{
  for (double z : { 0.0, 1e-300, 1e-9, 1.0 }) // the source at or above the point: no light
  {
    const phong::ShapeFactors<double> f =
      evaluate(square(V(0, 0, z), 1, V(0, 0, 1), V(0, 0, 1)), phong::SpecularModel::Phong, 8);
    EXPECT_EQ(f.Status, phong::ShapeStatus::Ok);
    EXPECT_EQ(f.Diffuse, 0) << z;
    EXPECT_EQ(f.Specular, 0) << z;
  }
}

TEST(LightShapesStiff, SphereOf1e12sr)
{
  const double r = std::sqrt(1e-12 / kPi); // Ω ≈ π r²/d² at d = 1
  const V c(0, 0, 1), l(0, 0, 1);
  const V above = glm::normalize(V(std::sqrt(3.0), 0, 1)); // 60° from the light
  stiffRow("sphere of 1e-12 sr above the horizon", sphere(c, r, above, mirror(l, above)));
  const V cut(std::sqrt(1 - 0.09 * r * r), 0, 0.3 * r); // z = 0.3 r
  stiffRow("sphere of 1e-12 sr cut by the horizon",
    sphere(c, r, glm::normalize(cut), mirror(l, glm::normalize(cut))));
}

TEST(LightShapesStiff, SphereGrazingHorizon)
{
  const double r = 0.3;
  const V c(0, 0, 1);
  // The tip 1e-6 r above the horizon (at 1e-9 the reference needs 8 s; the header's rounding of
  // z = N·c then costs 3.6e-7, as docs/distributed-lights.md states).
  for (double z : { r * (1 - 1e-9), -r * (1 - 1e-6), 0.0 })
  {
    const V n(std::sqrt(1 - z * z), 0, z);
    const std::string name = z > 0
      ? "sphere 1e-9 short of wholly above"
      : (z < 0 ? "sphere tip 1e-6 r above the horizon" : "sphere centre on the horizon");
    // The highlight 0.05 rad above the cap's highest point, (r, 0, √(1 − r²)) (the eye above
    // the surface: N·V > 0).
    const V l = glm::normalize(V(r, 0, std::sqrt(1 - r * r)) + 0.05 * n);
    stiffRow(name, sphere(c, r, n, mirror(l, n)));
  }
}

TEST(LightShapesStiff, PointNearTheSphere)
{
  // 1e-9 r from the surface: the visible cap is nearly a hemisphere (α = π/2 − 4.5e-5), its rim
  // moved by 2u tan α = 4.4e4 u per rounding of d or r (the conditioning the table shows).
  const double r = 1;
  const V n = glm::normalize(V(0.5, 0, 1)), view = glm::normalize(V(-0.2, 0.3, 1));
  // (Phong n = 1 and Blinn 128 only: the reference needs 1 s for Phong 128 and 2 s for 1e4
  // here, where they measured 1.0e-15 and 2.0e-14 within bounds of 1e-10; other rows have them.)
  stiffRow("point 1e-9 r from the sphere", sphere(V(0, 0, r * (1 + 1e-9)), r, n, view), { 1.0 });
}

TEST(LightShapesStiff, PointOnTheSphere)
{
  // On the surface (d = r): the surface value, Le ∫ over the hemisphere facing the centre
  // (the reference's own integral over that hemisphere, LightShapesReferenceSphere.h).
  const double r = 0.5;
  const V c = r * glm::normalize(V(0.2, -0.1, 1)), n = glm::normalize(V(0.4, 0, 1));
  stiffRow("point on the sphere (d = r)", sphere(c, r, n, glm::normalize(V(-0.3, 0.2, 1))));
}

TEST(LightShapesStiff, PointInsideTheSphereTakesTheSurfacesValue)
{
  // Inside: diffuse (1 + z/d)/(2 r²) (the projected solid angle of the hemisphere facing the
  // centre, π/2 (1 + z/d), times Le); continuous with the outside at the surface.
  const double r = 2;
  const V n = glm::normalize(V(0.3, -0.4, 0.8));
  for (double d : { 1e-3, 1.0, 2 * (1 - 1e-12) })
  {
    const V c = d * glm::normalize(V(0.1, 0.2, 1));
    const phong::ShapeFactors<double> f =
      evaluate(sphere(c, r, n, n), phong::SpecularModel::Phong, 8);
    EXPECT_NEAR(f.Diffuse, (1 + glm::dot(n, c) / d) / (2 * r * r), 1e-15) << d;
    EXPECT_GT(f.Specular, 0);
  }
  const phong::ShapeFactors<double> centre =
    evaluate(sphere(V(0), r, n, n), phong::SpecularModel::Phong, 8);
  EXPECT_NEAR(centre.Diffuse, 1 / (2 * r * r), 1e-15);
  const V c = 2 * (1 + 1e-12) * glm::normalize(V(0.1, 0.2, 1));
  const phong::ShapeFactors<double> out =
    evaluate(sphere(c, r, n, n), phong::SpecularModel::Phong, 8);
  EXPECT_NEAR(out.Diffuse, (1 + glm::dot(n, c) / glm::length(c)) / (2 * r * r), 1e-5);
}

// ---------------------------------------------------------------------------------------------
// The error results: a status, factors 0, never NaN.

TEST(LightShapes, DegenerateAndNonFiniteInputs)
{
  const double nan = std::numeric_limits<double>::quiet_NaN(),
               inf = std::numeric_limits<double>::infinity();
  const V n(0, 0, 1), c(0.1, 0.2, 1);
  auto expectError = [](
                       const phong::ShapeFactors<double>& f, phong::ShapeStatus s, const char* what)
  {
    EXPECT_EQ(f.Status, s) << what;
    EXPECT_EQ(f.Diffuse, 0) << what;
    EXPECT_EQ(f.Specular, 0) << what;
  };
  using S = phong::ShapeStatus;
  const auto P = phong::SpecularModel::Phong;
  expectError(evaluate(rectangle(c, V(1, 0, 0), V(2, 0, 0), n, n), P, 8), S::Degenerate, "u ∥ v");
  expectError(evaluate(rectangle(c, V(1, 0, 0), V(1, 1e-15, 0), n, n), P, 8), S::Degenerate,
    "u ∥ v to 1e-15");
  expectError(evaluate(rectangle(c, V(0), V(0, 1, 0), n, n), P, 8), S::Degenerate, "u = 0");
  // Axes of 1e300 are a light like any other (the scene is scaled before it is squared).
  const phong::ShapeFactors<double> huge =
    evaluate(rectangle(c, V(1e300, 0, 0), V(0, 1e300, 0), n, n), P, 8);
  EXPECT_EQ(huge.Status, S::Ok);
  EXPECT_TRUE(std::isfinite(huge.Diffuse) && std::isfinite(huge.Specular));
  expectError(evaluate(rectangle(c, V(nan, 0, 0), V(0, 1, 0), n, n), P, 8), S::NotFinite, "u NaN");
  expectError(evaluate(sphere(c, 0, n, n), P, 8), S::Degenerate, "r = 0");
  expectError(evaluate(sphere(c, -1, n, n), P, 8), S::Degenerate, "r < 0");
  expectError(evaluate(sphere(c, nan, n, n), P, 8), S::NotFinite, "r NaN");
  expectError(evaluate(sphere(c, inf, n, n), P, 8), S::NotFinite, "r infinite");
  expectError(evaluate(sphere(V(inf, 0, 0), 1, n, n), P, 8), S::NotFinite, "position infinite");
  expectError(evaluate(sphere(c, 0.5, V(nan), n), P, 8), S::NotFinite, "normal NaN");
  expectError(evaluate(sphere(c, 0.5, n, n), P, -1), S::BadShininess, "n < 0");
  expectError(evaluate(sphere(c, 0.5, n, n), P, nan), S::BadShininess, "n NaN");
  // A rectangle that nearly degenerates is still a light: finite and positive.
  const phong::ShapeFactors<double> thin =
    evaluate(rectangle(c, V(1, 0, 0), V(1, 1e-10, 0), n, n), P, 8);
  EXPECT_EQ(thin.Status, S::Ok);
  EXPECT_TRUE(std::isfinite(thin.Diffuse) && std::isfinite(thin.Specular));
  // A shaped light must be positional (shapeTerms()); a point shape is the light as it is.
  phong::Light<double> directional;
  const phong::LightShape<double> ball = sphere(c, 0.5, n, n).Shape;
  EXPECT_EQ(phong::shapeTerms(directional, ball, V(0), n, n, P, 8.0).Status, S::Directional);
}

TEST(LightShapesStiff, ParallelAxesAreAnErrorThinOnesALight)
{
  // u ∥ v within |u × v| ≤ 64ε|u||v|: Degenerate (no light, a status, never NaN); a
  // parallelogram 1e-10 thin is still a light, its diffuse term the closed form's.
  const V n(0, 0, 1), c(0.1, 0.2, 1);
  for (double skew : { 0.0, 1e-15, 1e-14 })
  {
    const phong::ShapeFactors<double> f =
      evaluate(rectangle(c, V(1, 0, 0), V(1, skew, 0), n, n), phong::SpecularModel::Phong, 8);
    EXPECT_EQ(f.Status, phong::ShapeStatus::Degenerate) << skew;
    EXPECT_EQ(f.Diffuse, 0);
    EXPECT_EQ(f.Specular, 0);
  }
  const V up(0, 0, -1); // the source below the point, facing it
  const Config thin = rectangle(V(0.1, 0.2, -1), V(0.3, 0, 0), V(0.3, 3e-11, 0), up, up);
  const phong::ShapeFactors<double> f = evaluate(thin, phong::SpecularModel::Phong, 8);
  ASSERT_EQ(f.Status, phong::ShapeStatus::Ok);
  EXPECT_TRUE(std::isfinite(f.Specular) && f.Specular >= 0);
  const LD truth = reference(thin, Kind::Diffuse, 0);
  const Bound b = boundFor(thin, Kind::Diffuse, 0, truth, kClosedForm);
  EXPECT_LE(absError(f.Diffuse, truth), b.Value);
  std::printf("measured: stiff | parallelogram 1e-10 thin (u × v 1e-10 of |u||v|) | diffuse "
              "%.1e C ≤ %.0e (κu %.0e) | u ∥ v to 1e-14: Degenerate |\n",
    relError(f.Diffuse, truth), b.Value / static_cast<double>(truth), b.Conditioning);
}

TEST(LightShapes, BoundedAbsolutePath)
{
  // ShapeOptions::AbsoluteTolerance τ = 1e-4: every specular factor within τ·Le·Ω (Ω the
  // sphere's whole cap, the rectangle's part above the horizon) of the truth, plus the
  // quadrature's relative Tolerance and the conditioning as everywhere.
  reseed(8);
  phong::ShapeOptions<double> fast;
  fast.AbsoluteTolerance = 1e-4;
  double worst = 0;
  int count = 0;
  const double exponents[6] = { 1, 8, 32, 128, 1000, 10000 };
  for (int i = 0; i < 18; ++i)
  {
    Config k = i % 2 == 0 ? randomRectangle() : randomSphere();
    if (i % 4 < 2)
    {
      aimLobe(k);
    }
    const auto model = i % 3 == 0 ? phong::SpecularModel::BlinnPhong : phong::SpecularModel::Phong;
    const double shininess = exponents[(i / 2 + i / 12) % 6];
    const phong::ShapeFactors<double> f = evaluate(k, model, shininess, fast);
    ASSERT_EQ(f.Status, phong::ShapeStatus::Ok);
    const Kind what = model == phong::SpecularModel::Phong ? Kind::Phong : Kind::Blinn;
    const LD truth = reference(k, what, shininess);
    const ref::Integrand g = ref::integrand(Kind::Diffuse, L(k.N), L(k.View), 0);
    const ref::V3 c = L(k.P) - L(k.Point);
    LD scale; // Le·Ω
    if (k.Shape.Kind == phong::LightShapeKind::Sphere)
    {
      const LD d = glm::length(c), r = k.Shape.Radius,
               half = std::sin(std::asin(std::min(LD(1), r / d)) / 2);
      scale = 4 * ref::kPi * half * half / (ref::kPi * r * r);
    }
    else
    {
      scale = lightcond::rectangleParts(c, L(k.Shape.AxisU), L(k.Shape.AxisV), g).SolidAngle /
        (4 * glm::length(glm::cross(L(k.Shape.AxisU), L(k.Shape.AxisV))));
    }
    const Bound b = boundFor(k, what, shininess, truth, fast.Tolerance);
    const double allowed = static_cast<double>(fast.AbsoluteTolerance * scale) + b.Value;
    EXPECT_LE(absError(f.Specular, truth), allowed) << "#" << i << " n " << shininess;
    worst = std::max(worst, static_cast<double>(absError(f.Specular, truth) / scale));
    ++count;
  }
  std::printf("measured: bounded-absolute path τ = 1e-4: %d random cases (both shapes and lobes, "
              "n 1 to 1e4), max |error|/(Le·Ω) %.1e\n",
    count, worst);
}

TEST(LightShapes, FiniteForFiniteInput)
{
  // Inputs of every magnitude (1e-300 to 1e300, zero vectors, unnormalised N and V, nearly
  // parallel axes, shininess 0 to 1e300): a status, and finite factors ≥ 0; never NaN.
  reseed(9);
  auto magnitude = [] { return std::pow(10.0, uniform(-300, 300)); };
  auto vec = [&]
  {
    const double pick = uniform(0, 1);
    return pick < 0.1 ? V(0)
                      : (pick < 0.5 ? magnitude() * unitVector() : uniform(0.1, 10) * unitVector());
  };
  int ok = 0, total = 0, finite = 0;
  for (int i = 0; i < 300; ++i)
  {
    phong::LightShape<double> s;
    s.Kind = i % 2 ? phong::LightShapeKind::Sphere : phong::LightShapeKind::Rectangle;
    s.Radius = uniform(0, 1) < 0.5 ? magnitude() : uniform(0.01, 2);
    s.AxisU = vec();
    s.AxisV = uniform(0, 1) < 0.2 ? s.AxisU * (1 + 1e-12) + 1e-9 * vec() : vec();
    const V position =
      uniform(0, 1) < 0.3 ? magnitude() * unitVector() : uniform(0.1, 5) * unitVector();
    const V p = uniform(0, 1) < 0.2 ? magnitude() * unitVector() : V(0);
    const V n = uniform(0, 1) < 0.3 ? vec() : unitVector(),
            v = uniform(0, 1) < 0.3 ? vec() : unitVector();
    const double shininess = std::vector<double>{ 0, 0.5, 1, 8, 1e4, 1e300 }[i % 6];
    phong::ShapeOptions<double> o;
    o.AbsoluteTolerance = i % 3 == 0 ? 1e-4 : 0;
    const auto model = i % 4 < 2 ? phong::SpecularModel::Phong : phong::SpecularModel::BlinnPhong;
    const phong::ShapeFactors<double> f =
      phong::shapeFactors(s, position, p, n, v, model, shininess, o);
    const bool good =
      std::isfinite(f.Diffuse) && f.Diffuse >= 0 && std::isfinite(f.Specular) && f.Specular >= 0;
    EXPECT_TRUE(good) << "#" << i << " kind " << static_cast<int>(s.Kind) << " r " << s.Radius
                      << " u " << s.AxisU.x << "," << s.AxisU.y << "," << s.AxisU.z << " v "
                      << s.AxisV.x << "," << s.AxisV.y << "," << s.AxisV.z << " P " << position.x
                      << "," << position.y << "," << position.z << " p " << p.x << "," << p.y << ","
                      << p.z << " N " << n.x << "," << n.y << "," << n.z << " V " << v.x << ","
                      << v.y << "," << v.z << " n " << shininess << " -> " << f.Diffuse << " "
                      << f.Specular;
    ok += f.Status == phong::ShapeStatus::Ok ? 1 : 0;
    finite += good ? 1 : 0;
    ++total;
  }
  std::printf("measured: %d extreme finite inputs, %d evaluated (the others a status), %d with "
              "finite factors ≥ 0\n",
    total, ok, finite);
}
