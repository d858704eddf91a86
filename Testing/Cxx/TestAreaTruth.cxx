// SPDX-License-Identifier: BSD-3-Clause
// The area scene's truth (Apps/Report/ReportAreaTruth.h): its long-double quadrature against the
// independent reference (LightShapesReference.h) on random configurations, against the
// methods' closed forms (LightShapes.h), in the far field against the point approximation, on
// the emitting side only; and the rendered image: covered pixels lit, the stated error small.
#include "LightShapesReference.h"
#include "ReportAreaTruth.h"

#include "LightShapes.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace phong::truth;

namespace
{
/// The report's light: 1.0 × 0.6 at (0, -1.2, 1.2), facing the origin, Ip = 2.
RectangleLight ReportLight()
{
  RectangleLight l;
  l.Position = glm::dvec3(0, -1.2, 1.2);
  const glm::dvec3 n = glm::normalize(-l.Position);
  const glm::dvec3 e1 = glm::normalize(glm::cross(n, glm::dvec3(0, 0, 1)));
  l.U = 0.5 * e1;
  l.V = 0.3 * glm::cross(n, e1);
  l.Color = glm::dvec3(2.0, 1.9, 1.8);
  return l;
}

glm::dvec3 RandomUnit(std::mt19937& rng)
{
  std::normal_distribution<double> g;
  return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}

/// A random point on the emitting side (height 0.05 to 3 above the plane, its foot within
/// twice the rectangle), a random normal facing the light half the time, a random view.
struct Case
{
  glm::dvec3 P, N, V;
  double Shininess;
};

Case RandomCase(std::mt19937& rng, const RectangleLight& l)
{
  std::uniform_real_distribution<double> u(-2, 2), h(0.05, 3), e(0, 7);
  const glm::dvec3 ne = glm::normalize(glm::cross(l.U, l.V));
  Case c;
  c.P = l.Position + u(rng) * l.U + u(rng) * l.V + h(rng) * ne;
  c.N = RandomUnit(rng);
  c.V = RandomUnit(rng);
  c.V = glm::dot(c.V, c.N) < 0 ? -c.V : c.V;  // the viewer on the normal's side, as in an image
  c.Shininess = std::round(std::exp(e(rng))); // 1 to ~1100
  return c;
}
} // namespace

TEST(AreaTruth, AgreesWithTheIndependentReference)
{
  std::mt19937 rng(25);
  const RectangleLight l = ReportLight();
  int lit = 0;
  for (int k = 0; k < 150; ++k)
  {
    const Case c = RandomCase(rng, l);
    const double n = std::min(c.Shininess, 256.0); // the reference slows down beyond
    const AreaIntegrals a = rectangleIntegrals(l, c.P, c.N, c.V, n, 1e-9L);
    const AreaIntegrals r = referenceIntegrals(l, c.P, c.N, c.V, n);
    const long double scale = std::max(r.Diffuse + r.Specular, 1e-300L);
    EXPECT_LE(std::fabs(a.Diffuse - r.Diffuse) / scale, 1e-12L) << k;
    EXPECT_LE(std::fabs(a.Specular - r.Specular) / scale, 1e-12L) << k;
    lit += r.Diffuse > 0;
  }
  EXPECT_GT(lit, 50); // the horizon cuts some, leaves others whole or dark
}

TEST(AreaTruth, AgreesWithTheClosedForms)
{
  // Not what it is built on, but what the methods evaluate: Lambert's polygon formula and
  // Arvo's moments (LightShapes.h) for whole n.
  std::mt19937 rng(26);
  const RectangleLight l = ReportLight();
  phong::LightShape<double> shape;
  shape.Kind = phong::LightShapeKind::Rectangle;
  shape.AxisU = l.U;
  shape.AxisV = l.V;
  for (int k = 0; k < 300; ++k)
  {
    const Case c = RandomCase(rng, l);
    const AreaIntegrals a = rectangleIntegrals(l, c.P, c.N, c.V, c.Shininess, 1e-10L);
    const phong::ShapeFactors<double> f = phong::shapeFactors(
      shape, l.Position, c.P, c.N, c.V, phong::SpecularModel::Phong, c.Shininess);
    ASSERT_EQ(f.Status, phong::ShapeStatus::Ok);
    const double scale = std::max(f.Diffuse + f.Specular, 1e-300);
    EXPECT_LE(std::fabs(double(a.Diffuse) - f.Diffuse) / scale, 1e-9) << k;
    EXPECT_LE(std::fabs(double(a.Specular) - f.Specular) / scale, 1e-9) << k;
  }
}

TEST(AreaTruth, FarAwayIsThePointApproximation)
{
  // Half-edges 1e-3 seen from 2: (shape − point)/point = O((size/d)²) = 1e-6 or so.
  RectangleLight l = ReportLight();
  l.U *= 2e-3;
  l.V *= 2e-3 / 0.6;
  const glm::dvec3 ne = glm::normalize(glm::cross(l.U, l.V));
  std::mt19937 rng(27);
  int compared = 0;
  for (int k = 0; k < 50; ++k)
  {
    const glm::dvec3 dir = glm::normalize(ne + 0.8 * RandomUnit(rng));
    const glm::dvec3 p = l.Position + 2.0 * dir;
    const glm::dvec3 n = glm::normalize(-dir + 0.5 * RandomUnit(rng));
    const glm::dvec3 v = glm::normalize(n + RandomUnit(rng));
    const glm::dvec3 L = -dir;
    const double NoL = glm::dot(n, L), cosE = std::max(glm::dot(ne, dir), 0.0), d2 = 4.0;
    if (NoL < 0.05 || cosE < 0.05)
    {
      continue; // near the horizon the point's step is not the shape's ramp
    }
    const AreaIntegrals a = rectangleIntegrals(l, p, n, v, 8, 1e-10L);
    const double RoV = std::max(glm::dot(2 * NoL * n - L, v), 0.0);
    EXPECT_NEAR(double(a.Diffuse), NoL * cosE / d2, 1e-5 * cosE / d2) << k;
    EXPECT_NEAR(double(a.Specular), std::pow(RoV, 8) * cosE / d2, 1e-5 * cosE / d2) << k;
    ++compared;
  }
  EXPECT_GT(compared, 15);
}

TEST(AreaTruth, OnlyTheEmittingSide)
{
  const RectangleLight l = ReportLight();
  const glm::dvec3 ne = glm::normalize(glm::cross(l.U, l.V));
  const glm::dvec3 n = -ne, v = -ne;
  for (double h : { -1.0, -1e-9, 0.0 })
  {
    const AreaIntegrals a = rectangleIntegrals(l, l.Position + h * ne, n, v, 32, 1e-9L);
    EXPECT_EQ(a.Diffuse, 0.0L) << h;
    EXPECT_EQ(a.Specular, 0.0L) << h;
  }
  // Just in front (h ≪ the edges): handed to the reference, finite, and half the hemisphere's
  // projected solid angle at most (Le ∫ cos dω ≤ π/A).
  const AreaIntegrals a = rectangleIntegrals(l, l.Position + 1e-4 * ne, n, v, 32, 1e-9L);
  EXPECT_TRUE(a.Reference);
  EXPECT_GT(a.Diffuse, 0.0L);
  EXPECT_LE(a.Diffuse, 3.14159265358979L / (4 * glm::length(glm::cross(l.U, l.V))) * 1.0000001L);
}

TEST(AreaTruth, RendersTheReportScene)
{
  AnalyticScene scene;
  Sphere s;
  s.Center = glm::dvec3(-1.3, 0, 0);
  scene.Spheres.push_back(s);
  Torus t;
  t.R = 0.8;
  t.r = 0.35;
  t.ToWorld = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(1.3, 0, 0)),
    glm::radians(60.0), glm::dvec3(1, 0, 0));
  scene.Tori.push_back(t);
  Camera camera;
  camera.Position = glm::dvec3(0, -2, 1) / std::sqrt(5.0) * 9.94;
  camera.FocalPoint = glm::dvec3(0);
  camera.ViewUp = glm::dvec3(0, 0, 1);
  camera.Width = 96;
  camera.Height = 60;
  phong::Material<double> m;
  m.Ambient = 0.1, m.Diffuse = 0.6, m.Specular = 0.3, m.SpecularPower = 32;
  phong::Scene<double> ambient;
  ambient.Eye.Position = camera.Position;
  AreaTruthOptions o;
  o.Samples = 40;
  AreaTruthError e;
  const TruthImage im = renderAreaTruth(scene, camera, m, ambient, ReportLight(), true, o, &e);
  long covered = 0, lit = 0;
  double peak = 0;
  for (std::size_t k = 0; k < im.Covered.size(); ++k)
  {
    covered += im.Covered[k];
    lit += im.Covered[k] && im.Color[3 * k] > m.Ambient + 1e-3;
    peak = std::max(peak, im.Specular[k]);
    if (!im.Covered[k])
    {
      EXPECT_EQ(im.Color[3 * k], 0.0);
    }
    else
    {
      EXPECT_GE(im.Color[3 * k], m.Ambient - 1e-15); // the ambient, plus what the light adds
    }
  }
  EXPECT_GT(covered, 600);
  EXPECT_GT(lit, covered / 3);
  EXPECT_GT(peak, 0.05);    // the rectangle's highlight
  EXPECT_EQ(e.Samples, 40); // 32 evenly spaced, the 8 brightest highlight pixels
  EXPECT_LE(e.MaxToReference, 1e-12);
  EXPECT_LE(e.MaxToTighter, 1e-12);
  EXPECT_GT(e.MeanEvaluations, 0);
}
