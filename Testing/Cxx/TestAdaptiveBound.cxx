// SPDX-License-Identifier: BSD-3-Clause
// ADAPTIVE's bound (Rendering/vtkPhongAdaptiveBound.h) against the true |Gouraud − Phong| over
// one triangle: the textbook equation evaluated in long double by this file's own code (not the
// project's), at many weights of the triangle (vertices, edge midpoints, the centroid, random
// points), for triangles of UV spheres of 8…256 segments, directional and positional lights,
// Phong and Blinn lobes, shininess 1…1000. The bound must never be exceeded; how tight it is
// (bound / true error, median over the triangles) is printed, and held below a ceiling.
#include "vtkPhongAdaptiveBound.h"
#include "vtkPhongAdaptiveRefinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
using LD = long double;
struct V3
{
  LD x, y, z;
};
V3 operator+(V3 a, V3 b)
{
  return { a.x + b.x, a.y + b.y, a.z + b.z };
}
V3 operator-(V3 a, V3 b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
V3 operator*(LD k, V3 a)
{
  return { k * a.x, k * a.y, k * a.z };
}
LD Dot(V3 a, V3 b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 Unit(V3 a)
{
  return (1 / std::sqrt(Dot(a, a))) * a;
}
V3 FromF(const glm::vec3& v)
{
  return { v.x, v.y, v.z };
}

/// The textbook equation, red channel (colours are white here), in long double.
LD Shade(const phong::Scene<float>& s, const phong::Material<float>& m, V3 p, V3 n)
{
  LD sum = LD(m.Ambient);
  const V3 v = s.Eye.Local ? Unit(FromF(s.Eye.Position) - p) : FromF(s.Eye.Direction);
  for (std::size_t i = 0; i < s.NumberOfLights; ++i)
  {
    const phong::Light<float>& light = s.Lights[i];
    V3 l;
    LD att = 1;
    if (light.Positional)
    {
      const V3 t = FromF(light.Position) - p;
      const LD d = std::sqrt(Dot(t, t));
      l = (1 / d) * t;
      att = 1 /
        (LD(light.Attenuation.x) + LD(light.Attenuation.y) * d + LD(light.Attenuation.z) * d * d);
    }
    else
    {
      l = LD(-1) * FromF(light.Direction);
    }
    const LD nl = Dot(n, l);
    if (!(nl > 0))
    {
      continue;
    }
    LD spec = 0;
    if (m.Specular != 0.f)
    {
      const LD x =
        s.Model == phong::SpecularModel::Phong ? Dot((2 * nl) * n - l, v) : Dot(n, Unit(l + v));
      spec = x > 0 ? std::pow(x, LD(m.SpecularPower)) : 0;
    }
    sum += att * LD(light.Color.x) * (LD(m.Diffuse) * nl + LD(m.Specular) * spec);
  }
  return sum;
}

struct Tightness
{
  std::vector<double> Ratios; ///< bound / true error, where the true error is above noise
  double Median()
  {
    if (this->Ratios.empty())
    {
      return 0;
    }
    std::sort(this->Ratios.begin(), this->Ratios.end());
    return this->Ratios[this->Ratios.size() / 2];
  }
};

/// A triangle of a UV sphere of radius 1 with `segments` around (normals: the unit positions),
/// at a random place facing the eye.
void SphereTriangle(std::mt19937& rng, int segments, glm::dvec3 p[3], glm::dvec3 m[3])
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double pi = 3.14159265358979323846, dt = 2 * pi / segments, dp = pi / (segments / 2);
  const double theta = 2 * pi * u(rng), phi = 0.2 + (pi - 0.4) * u(rng);
  auto at = [](double t, double f)
  { return glm::dvec3(std::sin(f) * std::cos(t), std::sin(f) * std::sin(t), std::cos(f)); };
  p[0] = at(theta, phi);
  p[1] = at(theta + dt, phi);
  p[2] = at(theta, phi + dp);
  for (int k = 0; k < 3; ++k)
  {
    m[k] = p[k];
  }
}
} // namespace

TEST(AdaptiveBound, NeverBelowTheTrueError)
{
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tightness diffuse, specular;
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    phong::Light<float> light;
    light.Positional = u(rng) < 0.4;
    light.Position = glm::vec3(3 * u(rng) - 1.5f, 3 * u(rng) - 1.5f, 2.5f + 2 * u(rng));
    light.Direction = glm::normalize(glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, -1.f));
    light.Attenuation = glm::vec3(1.f, 0.3f * u(rng), 0.1f * u(rng));
    phong::Scene<float> scene;
    scene.Lights = &light;
    scene.NumberOfLights = 1;
    scene.Eye.Local = u(rng) < 0.7;
    scene.Eye.Position = glm::vec3(0.3f * u(rng), 0.2f, 4.f);
    scene.Eye.Direction = glm::vec3(0, 0, 1);
    scene.Model = u(rng) < 0.5 ? phong::SpecularModel::Phong : phong::SpecularModel::BlinnPhong;
    phong::Material<float> m;
    m.Ambient = 0.1f;
    m.Diffuse = 0.7f;
    const bool shiny = trial % 2 == 1;
    m.Specular = shiny ? 0.5f : 0.f;
    m.SpecularPower = float(std::pow(10.0, 3 * u(rng)));
    const int segments = 8 << int(6 * u(rng)); // 8 … 256
    glm::dvec3 p[3], n[3];
    SphereTriangle(rng, segments, p, n);
    phong::pass::adaptive::Patch patch;
    ASSERT_TRUE(phong::pass::adaptive::makePatch(p, n, patch));
    const phong::pass::adaptive::Evaluator bound{ &scene, false };
    const double b = bound(m, patch);
    // The true error: Gouraud's interpolant against the per-pixel value at many weights.
    V3 P[3], N[3];
    LD g[3];
    for (int k = 0; k < 3; ++k)
    {
      P[k] = { p[k].x, p[k].y, p[k].z };
      N[k] = { n[k].x, n[k].y, n[k].z };
      g[k] = Shade(scene, m, P[k], Unit(N[k]));
    }
    LD worst = 0;
    for (int s = 0; s < 400; ++s)
    {
      LD w0 = LD(u(rng)), w1 = LD(u(rng));
      if (s < 7)
      {
        const LD fixed[7][2] = { { 1, 0 }, { 0, 1 }, { 0, 0 }, { 0.5L, 0.5L }, { 0.5L, 0 },
          { 0, 0.5L }, { 1 / 3.0L, 1 / 3.0L } };
        w0 = fixed[s][0], w1 = fixed[s][1];
      }
      else if (w0 + w1 > 1)
      {
        w0 = 1 - w0, w1 = 1 - w1;
      }
      const LD w2 = 1 - w0 - w1;
      const V3 x = w0 * P[0] + w1 * P[1] + w2 * P[2];
      const V3 normal = Unit(w0 * N[0] + w1 * N[1] + w2 * N[2]);
      const LD phongValue = Shade(scene, m, x, normal);
      const LD gouraud = w0 * g[0] + w1 * g[1] + w2 * g[2];
      worst = std::max(worst, std::abs(gouraud - phongValue));
    }
    ASSERT_GE(b + 1e-15, double(worst))
      << "trial " << trial << ", " << segments << " segments, n " << m.SpecularPower
      << (light.Positional ? ", positional" : "");
    ++checked;
    if (worst > 1e-4)
    {
      (shiny ? specular : diffuse).Ratios.push_back(b / double(worst));
    }
  }
  const double d = diffuse.Median(), sp = specular.Median();
  std::printf("bound / true |Gouraud - Phong| over %d triangles: median %.2f diffuse only (%zu), "
              "%.2f with a specular lobe (%zu)\n",
    checked, d, diffuse.Ratios.size(), sp, specular.Ratios.size());
  EXPECT_GT(diffuse.Ratios.size(), 100u);
  EXPECT_GT(specular.Ratios.size(), 100u);
  // Ceilings a loosening would cross (measured 2026-12-22: 3.41 and 4.99; 4.26 and 6.16 before
  // the normalisation's 2/√3, the radial structure, the kink at the terminator and the lobe's
  // √(1 − x²) rule).
  EXPECT_LT(d, 4.0);
  EXPECT_LT(sp, 6.0);
}

// The parts' geometry (vtkPhongAdaptiveRefinement.h): descending from a triangle with a point's
// weights finds the part holding it, and the part's weights rebuild the point from the part's
// corners (Child), level after level; the four parts tile the triangle (their areas sum to it).
TEST(AdaptiveParts, DescendFindsThePartHoldingThePoint)
{
  using phong::pass::AdaptiveRefinement;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0;
  int counts[4] = { 0, 0, 0, 0 };
  for (int trial = 0; trial < 20000; ++trial)
  {
    double a = u(rng), b = u(rng);
    if (a + b > 1)
    {
      a = 1 - a, b = 1 - b;
    }
    const glm::dvec3 point(a, b, 1 - a - b);
    float w[3] = { float(point.x), float(point.y), float(point.z) };
    glm::dvec3 corners[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    for (int level = 0; level < 6; ++level)
    {
      const int c = AdaptiveRefinement::Descend(w);
      ++counts[c];
      glm::dvec3 child[3];
      AdaptiveRefinement::Child(corners, c, child);
      for (int k = 0; k < 3; ++k)
      {
        corners[k] = child[k];
        EXPECT_GE(w[k], -1e-5f) << "the point lies in the part it descends to";
      }
      const glm::dvec3 rebuilt =
        double(w[0]) * corners[0] + double(w[1]) * corners[1] + double(w[2]) * corners[2];
      worst = std::max(worst, glm::length(rebuilt - point) * double(1 << level));
    }
  }
  std::printf(
    "parts: largest |rebuilt - point| %.2g (in the part's own size), children %d %d %d %d\n", worst,
    counts[0], counts[1], counts[2], counts[3]);
  EXPECT_LT(worst, 1e-4); // float weights, doubled each level
  for (int c : counts)
  {
    EXPECT_GT(c, 10000); // every child is reached
  }
  const glm::dvec3 e[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double area = 0;
  for (int c = 0; c < 4; ++c)
  {
    glm::dvec3 child[3];
    AdaptiveRefinement::Child(e, c, child);
    area += glm::length(glm::cross(child[1] - child[0], child[2] - child[0]));
  }
  EXPECT_NEAR(area, glm::length(glm::cross(e[1] - e[0], e[2] - e[0])), 1e-15);
}
