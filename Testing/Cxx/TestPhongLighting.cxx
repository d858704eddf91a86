// SPDX-License-Identifier: BSD-3-Clause
// The lighting core against hand-derived values and an independent long-double evaluation.
#include "PhongLighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
using V = phong::Vec3<double>;
const double kPi = 3.14159265358979323846;

double rad(double deg)
{
  return deg * kPi / 180.0;
}

phong::Light<double> directional(const V& towardsLight, const V& color = V(1))
{
  phong::Light<double> l;
  l.Direction = -glm::normalize(towardsLight);
  l.Color = color;
  return l;
}

phong::Scene<double> sceneOf(const std::vector<phong::Light<double>>& lights)
{
  phong::Scene<double> s;
  s.Lights = lights.data();
  s.NumberOfLights = lights.size();
  return s;
}

void expectNear(const V& a, const V& b, double tol)
{
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
} // namespace

TEST(PhongLighting, AmbientTermAlone)
{
  phong::Material<double> m;
  m.Ambient = 0.25;
  m.Diffuse = 0;
  m.AmbientColor = V(1, 0.5, 0.25);
  auto s = sceneOf({});
  s.AmbientLight = V(0.5, 1, 2);
  expectNear(phong::shade(m, s, V(0), V(0, 0, 1)), V(0.125, 0.125, 0.125), 1e-15);
  // VTK's shader ignores Ia: ambient = Ambient * AmbientColor.
  expectNear(phong::shadeVTK(m, s, V(0), V(0, 0, 1)), V(0.25, 0.125, 0.0625), 1e-15);
}

TEST(PhongLighting, DiffuseFollowsLambert)
{
  phong::Material<double> m;
  m.Diffuse = 0.7;
  m.DiffuseColor = V(1, 0.5, 0);
  for (double deg : { 0.0, 30.0, 60.0, 89.0 })
  {
    const std::vector<phong::Light<double>> lights{ directional(
      V(std::sin(rad(deg)), 0, std::cos(rad(deg))), V(2, 2, 2)) };
    const V I = phong::shade(m, sceneOf(lights), V(0), V(0, 0, 1));
    expectNear(I, V(1.4, 0.7, 0) * std::cos(rad(deg)), 1e-14);
  }
  // From behind: no light at all (and no specular either).
  m.Specular = 1;
  const std::vector<phong::Light<double>> behind{ directional(V(0, 0.1, -1)) };
  expectNear(phong::shade(m, sceneOf(behind), V(0), V(0, 0, 1)), V(0), 0);
}

TEST(PhongLighting, PhongSpecularHandDerived)
{
  // L at 30 degrees from N in the xz-plane; R is its mirror image at -30 degrees.
  phong::Material<double> m;
  m.Diffuse = 0;
  m.Specular = 1;
  m.SpecularPower = 10;
  const std::vector<phong::Light<double>> lights{ directional(
    V(std::sin(rad(30)), 0, std::cos(rad(30)))) };
  auto s = sceneOf(lights);
  s.Eye.Local = false;
  s.Eye.Direction = V(-std::sin(rad(30)), 0, std::cos(rad(30))); // V == R: the highlight
  expectNear(phong::shade(m, s, V(0), V(0, 0, 1)), V(1), 1e-14);
  s.Eye.Direction = V(0, 0, 1); // R·V = cos 30
  expectNear(phong::shade(m, s, V(0), V(0, 0, 1)), V(std::pow(std::cos(rad(30)), 10)), 1e-14);
  // Blinn-Phong with V = N: H is at 15 degrees from N.
  s.Model = phong::SpecularModel::BlinnPhong;
  expectNear(phong::shade(m, s, V(0), V(0, 0, 1)), V(std::pow(std::cos(rad(15)), 10)), 1e-14);
}

TEST(PhongLighting, LocalViewerVersusInfinite)
{
  phong::Material<double> m;
  m.Diffuse = 0;
  m.Specular = 1;
  m.SpecularPower = 1;
  const std::vector<phong::Light<double>> lights{ directional(V(0, 0, 1)) };
  auto s = sceneOf(lights);
  s.Eye.Position = V(0, 0, 1);
  s.Eye.Direction = V(0, 0, 1);
  // Point (1,0,0), eye (0,0,1): V = (-1,0,1)/sqrt2, R = N, so R·V = 1/sqrt2.
  s.Eye.Local = true;
  EXPECT_NEAR(phong::shade(m, s, V(1, 0, 0), V(0, 0, 1)).x, std::sqrt(0.5), 1e-15);
  // At infinity the specular term is the same everywhere on a flat face.
  s.Eye.Local = false;
  EXPECT_NEAR(phong::shade(m, s, V(1, 0, 0), V(0, 0, 1)).x, 1.0, 1e-15);
  EXPECT_NEAR(phong::shade(m, s, V(-7, 3, 0), V(0, 0, 1)).x, 1.0, 1e-15);
}

TEST(PhongLighting, AttenuationAndInverseSquare)
{
  phong::Material<double> m; // kd = 1, Cd = 1
  phong::Light<double> l;
  l.Positional = true;
  l.Position = V(0, 0, 2);
  l.Direction = V(0, 0, -1);
  l.Attenuation = V(0, 0, 1); // the seed's 1/R^2
  std::vector<phong::Light<double>> lights{ l };
  EXPECT_NEAR(phong::shade(m, sceneOf(lights), V(0), V(0, 0, 1)).x, 0.25, 1e-15);
  lights[0].Attenuation = V(1, 0.5, 0.25); // VTK's 1/(a0 + a1 d + a2 d^2) = 1/3 at d = 2
  EXPECT_NEAR(phong::shade(m, sceneOf(lights), V(0), V(0, 0, 1)).x, 1.0 / 3.0, 1e-15);
  // A point on the light: defined as no contribution, not NaN.
  const V onLight = phong::shade(m, sceneOf(lights), V(0, 0, 2), V(0, 0, 1));
  EXPECT_EQ(onLight, V(0));
}

TEST(PhongLighting, SpotConeEdgeAndExponent)
{
  phong::Material<double> m;
  phong::Light<double> l;
  l.Positional = true;
  l.Position = V(0, 0, 1);
  l.Direction = V(0, 0, -1);
  l.ConeAngle = 30;
  l.Exponent = 2;
  const std::vector<phong::Light<double>> lights{ l };
  auto at = [&](double deg)
  {
    // A point on the plane z=0 seen from the light at `deg` off the axis; N faces the light.
    const V p(std::tan(rad(deg)), 0, 0);
    const V n = glm::normalize(l.Position - p);
    return phong::shade(m, sceneOf(lights), p, n).x; // attenuation (1,0,0): the spot factor alone
  };
  EXPECT_NEAR(at(0), 1.0, 1e-14);
  EXPECT_NEAR(at(20), std::pow(std::cos(rad(20)), 2), 1e-14);
  EXPECT_NEAR(at(29.999), std::pow(std::cos(rad(29.999)), 2), 1e-12);
  EXPECT_EQ(at(30.001), 0.0); // hard edge
  // ConeAngle >= 90 is not a spot light (VTK).
  std::vector<phong::Light<double>> wide{ l };
  wide[0].ConeAngle = 90;
  const V p(std::tan(rad(60)), 0, 0);
  EXPECT_NEAR(phong::shade(m, sceneOf(wide), p, glm::normalize(l.Position - p)).x, 1.0, 1e-14);
}

TEST(PhongLighting, SpecularOnlyWhereLit)
{
  // Viewer on the mirror side but the light below the surface: no highlight.
  phong::Material<double> m;
  m.Diffuse = 0;
  m.Specular = 1;
  const std::vector<phong::Light<double>> lights{ directional(V(0.3, 0, -1)) };
  auto s = sceneOf(lights);
  s.Eye.Local = false;
  s.Eye.Direction = glm::normalize(V(-0.3, 0, -1));
  EXPECT_EQ(phong::shade(m, s, V(0), V(0, 0, 1)), V(0));
}

TEST(PhongLighting, SeveralLightsAddUp)
{
  phong::Material<double> m;
  m.Ambient = 0.1;
  m.Specular = 0.5;
  m.SpecularPower = 7;
  const std::vector<phong::Light<double>> a{ directional(V(1, 1, 1), V(1, 0, 0)) };
  const std::vector<phong::Light<double>> b{ directional(V(-1, 0, 2), V(0, 1, 0.5)) };
  const std::vector<phong::Light<double>> ab{ a[0], b[0] };
  const V p(0.2, 0.1, 0), n(0, 0, 1);
  const V ambient = m.Ambient * V(1);
  const V sum = phong::shade(m, sceneOf(a), p, n) + phong::shade(m, sceneOf(b), p, n) - ambient;
  expectNear(phong::shade(m, sceneOf(ab), p, n), sum, 1e-15);
}

// Independent reference: the textbook formula written out component-wise in long double.
namespace
{
struct RefLight
{
  long double dir[3], col[3];
};

void referencePhong(const long double n[3], const long double v[3],
  const std::vector<RefLight>& lights, long double ka, long double kd, long double ks,
  long double shin, bool blinn, long double out[3])
{
  for (int c = 0; c < 3; ++c)
  {
    out[c] = ka;
  }
  for (const RefLight& L : lights)
  {
    const long double l[3] = { -L.dir[0], -L.dir[1], -L.dir[2] };
    const long double NoL = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
    if (NoL <= 0)
    {
      continue;
    }
    long double spec;
    if (!blinn)
    {
      long double RoV = 0;
      for (int c = 0; c < 3; ++c)
      {
        RoV += (2 * NoL * n[c] - l[c]) * v[c];
      }
      spec = std::pow(std::max(RoV, 0.0L), shin);
    }
    else
    {
      long double h[3], len = 0, NoH = 0;
      for (int c = 0; c < 3; ++c)
      {
        h[c] = l[c] + v[c];
        len += h[c] * h[c];
      }
      len = std::sqrt(len);
      for (int c = 0; c < 3; ++c)
      {
        NoH += n[c] * h[c] / len;
      }
      spec = std::pow(std::max(NoH, 0.0L), shin);
    }
    for (int c = 0; c < 3; ++c)
    {
      out[c] += L.col[c] * (kd * NoL + ks * spec);
    }
  }
}
} // namespace

TEST(PhongLighting, MatchesLongDoubleReference)
{
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const bool blinn = trial % 2;
    const V n = glm::normalize(V(g(rng), g(rng), g(rng)));
    const V v = glm::normalize(V(g(rng), g(rng), g(rng)));
    std::vector<phong::Light<double>> lights;
    std::vector<RefLight> ref;
    for (int i = 0; i < 3; ++i)
    {
      lights.push_back(directional(V(g(rng), g(rng), g(rng)), V(u(rng), u(rng), u(rng))));
      const auto& L = lights.back();
      ref.push_back(
        { { L.Direction.x, L.Direction.y, L.Direction.z }, { L.Color.x, L.Color.y, L.Color.z } });
    }
    phong::Material<double> m;
    m.Ambient = u(rng);
    m.Diffuse = u(rng);
    m.Specular = u(rng);
    m.SpecularPower = 1 + 200 * u(rng);
    auto s = sceneOf(lights);
    s.Eye.Local = false;
    s.Eye.Direction = v;
    s.Model = blinn ? phong::SpecularModel::BlinnPhong : phong::SpecularModel::Phong;
    const V I = phong::shade(m, s, V(0), n);
    const long double nl[3] = { n.x, n.y, n.z }, vl[3] = { v.x, v.y, v.z };
    long double r[3];
    referencePhong(nl, vl, ref, m.Ambient, m.Diffuse, m.Specular, m.SpecularPower, blinn, r);
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, double(std::fabs(I[c] - r[c]) / std::max(1.0L, std::fabs(r[c]))));
    }
  }
  EXPECT_LT(worst, 1e-12) << "worst relative error against long double";
}

TEST(PhongLighting, VTKHeadlightShortcut)
{
  // VTK light complexity 1: diffuse max(1e-6, N·z), specular diffuse^n against the view axis.
  phong::Material<double> m;
  m.Ambient = 0.1;
  m.AmbientColor = V(1, 0, 0);
  m.Diffuse = 0.5;
  m.Specular = 0.25;
  m.SpecularPower = 3;
  phong::Light<double> head; // colour 1
  const std::vector<phong::Light<double>> lights{ head };
  auto s = sceneOf(lights);
  s.VTKHeadlightOnly = true;
  s.Eye.Direction = V(0, 0, 1);
  const V n(std::sin(rad(60)), 0, std::cos(rad(60))); // N·z = 0.5
  expectNear(
    phong::shadeVTK(m, s, V(5, 5, 5), n), V(0.1, 0, 0) + V(0.5 * 0.5 + 0.25 * 0.125), 1e-15);
  // Facing away: VTK's floor of 1e-6 on the diffuse factor.
  expectNear(
    phong::shadeVTK(m, s, V(0), V(0, 0, -1)), V(0.1, 0, 0) + V(0.5e-6 + 0.25 * 1e-18), 1e-20);
}

TEST(PhongLighting, VTKMultiLightFloorsAndSign)
{
  phong::Material<double> m;
  m.Diffuse = 0;
  m.Specular = 1;
  m.SpecularPower = 0; // pow(max(1e-5, R·V), 0) = 1 wherever df > 0
  const std::vector<phong::Light<double>> lights{ directional(V(1, 0, 1)) };
  auto s = sceneOf(lights);
  s.Eye.Position = V(100, 0, -1); // R = (-1,0,1)/sqrt2, so R·V < 0
  EXPECT_NEAR(phong::shadeVTK(m, s, V(0), V(0, 0, 1)).x, 1.0, 1e-15);
  // The textbook model gives max(R·V,0)^0 = 1 too, but with n = 2 they differ: VTK floors at 1e-5.
  m.SpecularPower = 2;
  EXPECT_NEAR(phong::shadeVTK(m, s, V(0), V(0, 0, 1)).x, 1e-10, 1e-22);
  s.Eye.Local = true;
  EXPECT_EQ(phong::shade(m, s, V(0), V(0, 0, 1)).x, 0.0);
  // Unlit side: sign(df) = 0 removes the specular term.
  EXPECT_EQ(phong::shadeVTK(m, s, V(0), V(0, 0, -1)).x, 0.0);
}

TEST(PhongLighting, StiffAndExtremeInputsStayFinite)
{
  phong::Material<double> m;
  m.Specular = 1;
  const std::vector<phong::Light<double>> lights{ directional(V(0.01, 0, 1)) };
  auto s = sceneOf(lights);
  s.Eye.Local = false;
  s.Eye.Direction = V(0, 0, 1);
  for (double n : { 0.0, 1.0, 128.0, 1e4, 1e8, 1e300 })
  {
    m.SpecularPower = n;
    for (int k = 0; k < 100; ++k)
    {
      const V nrm = glm::normalize(V(k * 1e-3, 0, 1));
      const V I = phong::shade(m, s, V(0), nrm);
      ASSERT_TRUE(std::isfinite(I.x) && I.x >= 0) << "n=" << n << " k=" << k;
    }
  }
  // Zero normal (degenerate face): ambient only.
  m.Ambient = 0.3;
  EXPECT_EQ(phong::shade(m, s, V(0), V(0)), V(0.3));
  // Float instantiation on a stiff case: the underflow of cos^128 does not produce NaN.
  phong::Material<float> mf;
  mf.Specular = 1;
  mf.SpecularPower = 128;
  phong::Light<float> lf;
  lf.Direction = glm::normalize(phong::Vec3<float>(0.8f, 0, -0.2f));
  phong::Scene<float> sf;
  sf.Lights = &lf;
  sf.NumberOfLights = 1;
  const auto If = phong::shade(mf, sf, phong::Vec3<float>(0), phong::Vec3<float>(0, 0, 1));
  EXPECT_TRUE(std::isfinite(If.x));
  // 8-bit conversion: clamp, round to nearest even in float, NaN to 0.
  EXPECT_EQ(phong::toByte(0.5), 128); // 127.5 -> 128 (even)
  EXPECT_EQ(phong::toByte(0.3), 76);  // 0.3f * 255 = 76.5 in float -> 76 (even), as llvmpipe
  EXPECT_EQ(phong::toByte(0.1), 26);
  EXPECT_EQ(phong::toByte(1.7), 255);
  EXPECT_EQ(phong::toByte(-2.0), 0);
  EXPECT_EQ(phong::toByte(std::numeric_limits<double>::quiet_NaN()), 0);
}

TEST(PhongLighting, NoSpecularWorkWhenKsIsZero)
{
  // ks = 0: the result must equal the diffuse-only evaluation exactly, whatever the shininess.
  phong::Material<double> m;
  m.Specular = 0;
  m.SpecularPower = std::numeric_limits<double>::infinity();
  const std::vector<phong::Light<double>> lights{ directional(V(0.2, 0.3, 1)) };
  const V I = phong::shade(m, sceneOf(lights), V(0), V(0, 0, 1));
  EXPECT_NEAR(I.x, 0.0 + 1.0 * glm::normalize(V(0.2, 0.3, 1)).z, 1e-15);
}

TEST(PhongLighting, WholeExponentsMatchStdPow)
{
  // The repeated-squaring path against std::pow in long double, with underflow and 0^0.
  double worst = 0;
  for (int n : { 0, 1, 2, 3, 7, 30, 128, 1000, 1024 })
  {
    for (double x : { 0.0, 1e-300, 1e-5, 0.3, 0.5, 0.9, 0.999999, 1.0 })
    {
      const long double exact = std::pow(static_cast<long double>(x), static_cast<long double>(n));
      const double got = phong::powNonNegative(x, double(n));
      ASSERT_TRUE(std::isfinite(got));
      if (exact > 1e-300L)
      {
        worst = std::max(worst, double(std::fabs((got - exact) / exact)));
      }
      else
      {
        EXPECT_LE(got, 1e-299);
      }
    }
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_EQ(phong::powNonNegative(0.0, 0.0), 1.0);
  EXPECT_NEAR(phong::powNonNegative(0.5, 2.5), std::pow(0.5, 2.5), 1e-16); // non-integer: std::pow
  EXPECT_NEAR(
    phong::powNonNegative(0.7f, 30.f), std::pow(0.7f, 30.f), 2e-6f * std::pow(0.7f, 30.f));
}
