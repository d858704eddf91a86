// SPDX-License-Identifier: BSD-3-Clause
// The rasteriser's vertex projection (no VTK): the SSE2 path against the one-vertex reference,
// bit for bit, and the reference against a double-precision evaluation.
#include "Projection.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using namespace phong::raster;
using phong::raster::detail::Viewport;

namespace
{
/// Points around and behind a perspective camera, with the awkward ones mixed in: on the eye
/// plane, on frustum planes, far outside the guard band, NaN and infinite.
std::vector<glm::vec3> AwkwardPoints(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-3.f, 3.f);
  std::vector<glm::vec3> p;
  for (std::size_t i = 0; i < n; ++i)
  {
    p.emplace_back(u(rng), u(rng), u(rng) - 0.5f);
  }
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  const glm::vec3 special[] = { { 0, 0, 0 }, { 0, 0, 5 }, { 1, 1, -1 }, { -1, 1, -1 },
    { 1e6f, 0, -1 }, { 0, -1e7f, -0.5f }, { nan, 0, -1 }, { 0, 0, nan }, { inf, 0, -1 },
    { 0, -inf, -2 }, { 0, 0, -inf }, { 0.5f, 0.5f, -1e-7f }, { -0.f, -0.f, -1 } };
  for (std::size_t k = 0; k < sizeof(special) / sizeof(special[0]); ++k)
  {
    p[(k * 97 + 5) % n] = special[k];
  }
  return p;
}

glm::mat4 Camera(float aspect)
{
  return glm::perspective(glm::radians(40.f), aspect, 0.1f, 10.f) *
    glm::lookAt(glm::vec3(0.3f, -0.2f, 1.5f), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
}

void ExpectSame(const std::vector<Rasterizer::Screen>& a, const std::vector<Rasterizer::Screen>& b,
  const std::vector<std::uint8_t>& fa, const std::vector<std::uint8_t>& fb)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    ASSERT_EQ(0, std::memcmp(&a[i], &b[i], sizeof(Rasterizer::Screen))) << "vertex " << i;
    ASSERT_EQ(fa[i], fb[i]) << "vertex " << i;
  }
}
} // namespace

TEST(Projection, LanesMatchOneAtATimeBitForBit)
{
  const Viewport vp(1921, 1079);
  const bool before = Rasterizer::UsesAVX2();
  // Eight AVX2 lanes (where the processor has them), then four SSE2 lanes, then one at a time:
  // sizes that end in each of them.
  for (bool avx2 : { false, true })
  {
    for (std::size_t n : { 1u, 3u, 4u, 5u, 8u, 9u, 13u, 14u, 17u, 1003u })
    {
      Rasterizer::AllowAVX2(avx2);
      const std::vector<glm::vec3> points = AwkwardPoints(std::max<std::size_t>(n, 200), 11 + n);
      const Vertices v = Vertices::FromPoints(points.data(), n, Camera(1921.f / 1079.f));
      std::vector<glm::vec4> clip(n);
      for (std::size_t i = 0; i < n; ++i)
      {
        clip[i] = v[i];
      }
      for (const Vertices& in : { v, Vertices::FromClip(clip) })
      {
        std::vector<Rasterizer::Screen> a(n), b(n);
        std::vector<std::uint8_t> fa(n), fb(n);
        // A range starting off the first vertex, as the draw's parallel blocks do.
        const std::size_t begin = n > 4 ? 1 : 0;
        const std::uint8_t anyA = detail::projectRange(in, begin, n, vp, a.data(), fa.data());
        const std::uint8_t anyB = detail::projectRangeScalar(in, begin, n, vp, b.data(), fb.data());
        EXPECT_EQ(anyA, anyB);
        ExpectSame(a, b, fa, fb);
      }
    }
  }
  Rasterizer::AllowAVX2(before);
}

TEST(Projection, ReferenceAgreesWithDoublePrecision)
{
  const int W = 640, H = 480;
  const Viewport vp(W, H);
  const glm::mat4 m = Camera(float(W) / H);
  const std::vector<glm::vec3> points = AwkwardPoints(5000, 3);
  int visible = 0, behind = 0;
  for (const glm::vec3& p : points)
  {
    const glm::vec4 c = m * glm::vec4(p, 1.f);
    const Rasterizer::Screen s = detail::projectVertex(c, vp);
    const std::uint8_t f = detail::vertexFlags(c, vp);
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || !std::isfinite(c.w))
    {
      EXPECT_TRUE(f & Rasterizer::NeedsClip)
        << "a non-finite vertex is always left to the clipper: " << c.x << " " << c.y << " " << c.z
        << " " << c.w;
      continue;
    }
    const double x = c.x, y = c.y, z = c.z, w = c.w;
    if (!(w > 0))
    {
      ++behind;
      EXPECT_TRUE(f & Rasterizer::NeedsClip);
      EXPECT_EQ(s.X, 0);
      EXPECT_EQ(s.InvW, 0.f);
      continue;
    }
    const int outcode =
      (x < -w) | (x > w) << 1 | (y < -w) << 2 | (y > w) << 3 | (z < -w) << 4 | (z > w) << 5;
    EXPECT_EQ(f & 0x3F, outcode);
    const bool inBand = z >= -w && std::fabs(x) <= vp.GX * w && std::fabs(y) <= vp.GY * w;
    EXPECT_EQ(bool(f & Rasterizer::NeedsClip), !inBand);
    if (!inBand)
    {
      continue;
    }
    ++visible;
    // Fixed point with 8 sub-pixel bits: within one unit of the exact value's rounding.
    const double sx = (x / w * 0.5 + 0.5) * W * 256.0, sy = (y / w * 0.5 + 0.5) * H * 256.0;
    EXPECT_NEAR(s.X, std::round(sx), 1.0 + 1e-6 * std::fabs(sx));
    EXPECT_NEAR(s.Y, std::round(sy), 1.0 + 1e-6 * std::fabs(sy));
    EXPECT_NEAR(s.Z, z / w * 0.5 + 0.5, 1e-6);
    EXPECT_NEAR(s.InvW, 1.0 / w, 1e-6 / w);
  }
  EXPECT_GT(visible, 1000);
  EXPECT_GT(behind, 100);
}
