// SPDX-License-Identifier: BSD-3-Clause
// Float4 lanes (no VTK): the lighting templates instantiated with phong::Float4 give, lane by
// lane, the bits of the float instantiation — including zero, tiny, huge and NaN normals and
// non-whole shininess (std::pow per lane).
#include "PhongLighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace
{
using V = phong::Vec3<float>;
using V4 = phong::Vec3<phong::Float4>;
using phong::Float4;

bool SameBits(float a, float b)
{
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

/// Four normals in lanes.
V4 Lanes(const V* n)
{
  float x[4], y[4], z[4];
  for (int k = 0; k < 4; ++k)
  {
    x[k] = n[k].x;
    y[k] = n[k].y;
    z[k] = n[k].z;
  }
  return V4(Float4::load(x), Float4::load(y), Float4::load(z));
}

/// Random normals of random length, with the awkward ones mixed in.
std::vector<V> Normals(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f), scale(-8.f, 8.f);
  std::vector<V> v;
  for (std::size_t i = 0; i < n; ++i)
  {
    v.push_back(V(u(rng), u(rng), u(rng)) * std::pow(10.f, scale(rng)));
  }
  const float nan = std::nanf(""), big = std::numeric_limits<float>::max();
  const V special[] = { V(0.f), V(-0.f, 0.f, -0.f), V(1e-30f, 0.f, 0.f), V(big, big, 0.f),
    V(nan, 0.f, 1.f), V(0.f, 0.f, 1.f), V(0.f, 0.f, -1.f) };
  for (std::size_t k = 0; k < sizeof(special) / sizeof(special[0]); ++k)
  {
    v[k * 13 + 2] = special[k];
  }
  return v;
}
} // namespace

TEST(Lanes, SafeNormalizeMatchesFloatBitForBit)
{
  const std::vector<V> n = Normals(4000, 5);
  for (std::size_t i = 0; i + 4 <= n.size(); i += 4)
  {
    const V4 r = phong::safeNormalize(Lanes(&n[i]));
    for (int k = 0; k < 4; ++k)
    {
      const V s = phong::safeNormalize(n[i + k]);
      ASSERT_TRUE(SameBits(r.x[k], s.x) && SameBits(r.y[k], s.y) && SameBits(r.z[k], s.z))
        << "normal " << i + k;
    }
  }
}

TEST(Lanes, VTKHeadlightMatchesFloatBitForBit)
{
  const std::vector<V> n = Normals(4000, 9);
  phong::Light<float> light;
  light.Color = V(0.9f, 0.8f, 1.0f);
  phong::Scene<float> scene;
  scene.Lights = &light;
  scene.NumberOfLights = 1;
  scene.Eye.Direction = V(0.f, 0.f, 1.f);
  // Whole, non-whole and zero shininess; with and without specular.
  for (float power : { 30.f, 128.f, 7.5f, 0.f, 1.f })
  {
    for (float ks : { 0.f, 0.4f })
    {
      phong::Material<float> m;
      m.Ambient = 0.1f;
      m.Diffuse = 0.7f;
      m.Specular = ks;
      m.SpecularPower = power;
      m.DiffuseColor = V(1.f, 0.5f, 0.25f);
      const phong::VTKHeadlight<float> scalar(m, scene);
      const phong::VTKHeadlight<Float4> lanes(scalar);
      for (std::size_t i = 0; i + 4 <= n.size(); i += 4)
      {
        const V4 nn = phong::safeNormalize(Lanes(&n[i]));
        const V4 c = lanes(nn);
        for (int k = 0; k < 4; ++k)
        {
          const V s = scalar(phong::safeNormalize(n[i + k]));
          ASSERT_TRUE(SameBits(c.x[k], s.x) && SameBits(c.y[k], s.y) && SameBits(c.z[k], s.z))
            << "normal " << i + k << " power " << power << " ks " << ks;
          ASSERT_TRUE(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z));
        }
      }
    }
  }
}

TEST(Lanes, SelectAndMasksPickPerLane)
{
  const float a[4] = { 1.f, -2.f, std::nanf(""), 4.f }, b[4] = { 0.f, 0.f, 0.f, 0.f };
  const Float4 x = Float4::load(a), zero = Float4::load(b);
  const phong::Mask4 positive = x > zero;
  EXPECT_EQ(positive.bits(), 0b1001); // NaN compares false, as in scalar code
  EXPECT_EQ((!positive).bits(), 0b0110);
  const Float4 r = phong::select(positive, x, Float4(7.f));
  EXPECT_EQ(r[0], 1.f);
  EXPECT_EQ(r[1], 7.f);
  EXPECT_EQ(r[2], 7.f);
  EXPECT_EQ(r[3], 4.f);
  EXPECT_EQ(phong::maskOf(true, false, false, true).bits(), 0b1001);
}
