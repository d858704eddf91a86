// SPDX-License-Identifier: BSD-3-Clause
// Block back-face culling (no VTK): every triangle of a skipped block must face away from the
// eye, checked triangle by triangle; far enough away, about half the blocks of a sphere go; and
// a draw skips exactly the blocks it is told to.
#include "BackFaceCones.h"
#include "Rasterizer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace phong::raster;

namespace
{
/// A UV sphere of radius 1, outward winding, rows of quads as VTK's sphere source orders them.
void Sphere(int theta, int phi, std::vector<glm::vec3>& points, std::vector<Triangle>& triangles)
{
  const float pi = std::acos(-1.f);
  for (int i = 0; i < theta; ++i)
  {
    for (int j = 0; j <= phi; ++j)
    {
      const float t = 2 * pi * i / theta, p = pi * j / phi;
      points.emplace_back(std::sin(p) * std::cos(t), std::sin(p) * std::sin(t), std::cos(p));
    }
  }
  auto id = [&](int i, int j) { return std::uint32_t((i % theta) * (phi + 1) + j); };
  for (int i = 0; i < theta; ++i)
  {
    for (int j = 0; j < phi; ++j)
    {
      const std::int32_t f = static_cast<std::int32_t>(triangles.size());
      triangles.push_back({ { id(i, j), id(i, j + 1), id(i + 1, j + 1) }, f });
      triangles.push_back({ { id(i, j), id(i + 1, j + 1), id(i + 1, j) }, f + 1 });
    }
  }
}

/// Whether triangle t faces away from the eye at all three corners (perspective), or along
/// the direction of projection (parallel); in double, independently of the cones.
bool FacesAway(
  const std::vector<glm::vec3>& p, const Triangle& t, bool parallel, const glm::dvec3& eye)
{
  const glm::dvec3 a(p[t.Index[0]]), b(p[t.Index[1]]), c(p[t.Index[2]]);
  const glm::dvec3 n = glm::cross(b - a, c - a);
  if (n == glm::dvec3(0.0))
  {
    return true; // degenerate (the poles): draws nothing either way
  }
  for (const glm::dvec3& q : { a, b, c })
  {
    if (!(glm::dot(n, parallel ? eye : q - eye) > 0))
    {
      return false;
    }
  }
  return true;
}
} // namespace

TEST(BackFaceCones, SkippedBlocksHoldOnlyBackFaces)
{
  std::vector<glm::vec3> points;
  std::vector<Triangle> triangles;
  Sphere(
    100, 640, points, triangles); // a block: half a degree by ten (cf. the 1M benchmark sphere)
  const std::vector<NormalCone> cones = buildNormalCones(points.data(), triangles);
  ASSERT_EQ(cones.size(), (triangles.size() + 63) / 64);
  const std::size_t block = std::size_t(1) << Options::BlockShift;
  struct Case
  {
    bool Parallel;
    glm::dvec3 Eye;
    double Slack; ///< blocks that may stay: across the silhouette (wide from close by)
  };
  for (const Case& c : { Case{ false, { 0, 0, 40 }, 0.1 }, Case{ false, { 1.5, -2, 0.5 }, 0.1 },
         Case{ false, { 0, 0, 1.05 }, 0.25 },
         Case{ true, glm::normalize(glm::dvec3(1, 2, -3)), 0.1 } })
  {
    // The share of a unit sphere facing away from an eye at distance D is (1 + 1/D)/2 (1/2 for
    // a parallel view); blocks across the silhouette stay.
    const double away = c.Parallel ? 0.5 : 0.5 * (1 + 1 / glm::length(c.Eye));
    std::vector<std::uint8_t> skip;
    markBackFacingBlocks(cones, c.Parallel, c.Eye, skip);
    std::size_t skipped = 0;
    for (std::size_t b = 0; b < skip.size(); ++b)
    {
      if (!skip[b])
      {
        continue;
      }
      ++skipped;
      for (std::size_t t = b * block; t < std::min(triangles.size(), (b + 1) * block); ++t)
      {
        ASSERT_TRUE(FacesAway(points, triangles[t], c.Parallel, c.Eye))
          << "triangle " << t << " of block " << b;
      }
    }
    const double share = double(skipped) / skip.size();
    std::printf(
      "[eye %.2f,%.2f,%.2f%s] blocks skipped %.1f%% (facing away: %.1f%% of the sphere)\n", c.Eye.x,
      c.Eye.y, c.Eye.z, c.Parallel ? " parallel" : "", 100 * share, 100 * away);
    EXPECT_LE(share, away + 0.01) << "eye " << c.Eye.x << "," << c.Eye.y << "," << c.Eye.z;
    EXPECT_GE(share, away - c.Slack) << "eye " << c.Eye.x << "," << c.Eye.y << "," << c.Eye.z;
  }
}

TEST(BackFaceCones, DegenerateBlocksAreNeverSkipped)
{
  const float nan = std::nanf("");
  std::vector<glm::vec3> points{ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { nan, 0, 0 } };
  std::vector<Triangle> collinear(64, Triangle{ { 0, 1, 2 }, 0 }),
    withNaN(64, Triangle{ { 0, 1, 3 }, 0 });
  for (const auto& triangles : { collinear, withNaN })
  {
    std::vector<std::uint8_t> skip;
    markBackFacingBlocks(buildNormalCones(points.data(), triangles), false, { 0, 0, 10 }, skip);
    ASSERT_EQ(skip.size(), 1u);
    EXPECT_EQ(skip[0], 0);
  }
}

TEST(BackFaceCones, DrawSkipsExactlyTheMarkedBlocks)
{
  // 96 squares (192 triangles: 3 blocks); skip the middle block.
  const int W = 64, H = 64;
  std::vector<glm::vec4> clip;
  std::vector<Triangle> triangles;
  for (int q = 0; q < 96; ++q)
  {
    // 3×3-pixel squares 4 pixels apart: each triangle owns several sample centres.
    const float x0 = -1.f + 2.f * (4 * (q % 16) + 0.2f) / W,
                y0 = -1.f + 2.f * (4 * (q / 16) + 0.2f) / H;
    const float d = 2.f * 3 / W;
    const std::uint32_t b = static_cast<std::uint32_t>(clip.size());
    for (const glm::vec2 c : { glm::vec2(x0, y0), glm::vec2(x0 + d, y0), glm::vec2(x0 + d, y0 + d),
           glm::vec2(x0, y0 + d) })
    {
      clip.emplace_back(c, 0.f, 1.f);
    }
    const std::int32_t f = static_cast<std::int32_t>(triangles.size());
    triangles.push_back({ { b, b + 1, b + 2 }, f });
    triangles.push_back({ { b, b + 2, b + 3 }, f + 1 });
  }
  const std::uint8_t skip[3] = { 0, 1, 0 };
  struct FaceShader
  {
    glm::vec3 operator()(const Fragment& f) const { return glm::vec3(float(f.Face)); }
  };
  Framebuffer fb;
  Framebuffer::Planes planes;
  planes.Faces = true;
  fb.resize(W, H, planes);
  fb.clear(glm::vec3(0));
  Options o;
  o.SkipBlocks = skip;
  Rasterizer r;
  r.draw(fb, clip, triangles, FaceShader{}, o);
  std::vector<int> seen(triangles.size(), 0);
  for (std::int32_t f : fb.Face)
  {
    if (f >= 0)
    {
      ++seen[static_cast<std::size_t>(f)];
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    EXPECT_EQ(seen[t] > 0, t < 64 || t >= 128) << "triangle " << t;
  }
}

TEST(BackFaceCones, ProjectingOnlyTheDrawnBlocksVerticesGivesTheSameImage)
{
  // 200 squares over a 64×64 screen (400 triangles: 7 blocks, the last one partial), drawn from
  // points; blocks 1, 2 and 5 skipped (the drawn blocks' vertex ranges touch: 0 | 3, 4 | 6).
  const int W = 64, H = 64;
  std::vector<glm::vec3> points;
  std::vector<Triangle> triangles;
  for (int q = 0; q < 200; ++q)
  {
    const float x0 = -1.f + 2.f * (3 * (q % 20) + 0.3f) / W,
                y0 = -1.f + 2.f * (6 * (q / 20) + 0.3f) / H;
    const float d = 2.f * 2.5f / W;
    const std::uint32_t b = static_cast<std::uint32_t>(points.size());
    for (const glm::vec2 c : { glm::vec2(x0, y0), glm::vec2(x0 + d, y0), glm::vec2(x0 + d, y0 + d),
           glm::vec2(x0, y0 + d) })
    {
      points.emplace_back(c, 0.f);
    }
    const std::int32_t f = static_cast<std::int32_t>(triangles.size());
    triangles.push_back({ { b, b + 1, b + 2 }, f });
    triangles.push_back({ { b, b + 2, b + 3 }, f + 1 });
  }
  const std::size_t blocks = (triangles.size() + 63) / 64;
  std::vector<std::uint32_t> ranges;
  for (std::size_t k = 0; k < blocks; ++k)
  {
    std::uint32_t first = ~0u, end = 0;
    for (std::size_t t = 64 * k; t < std::min(triangles.size(), 64 * (k + 1)); ++t)
    {
      for (std::uint32_t v : triangles[t].Index)
      {
        first = std::min(first, v), end = std::max(end, v + 1);
      }
    }
    ranges.push_back(first);
    ranges.push_back(end);
  }
  const std::uint8_t skip[7] = { 0, 1, 1, 0, 0, 1, 0 };
  struct FaceShader
  {
    glm::vec3 operator()(const Fragment& f) const { return glm::vec3(float(f.Face)); }
  };
  auto render = [&](const std::uint32_t* blockVertices)
  {
    Framebuffer fb;
    Framebuffer::Planes planes;
    planes.Faces = true;
    fb.resize(W, H, planes);
    fb.clear(glm::vec3(0));
    Options o;
    o.SkipBlocks = skip;
    o.BlockVertices = blockVertices;
    Rasterizer r;
    r.draw(fb, Vertices::FromPoints(points.data(), points.size(), glm::mat4(1.f)), triangles,
      FaceShader{}, o);
    return fb;
  };
  const Framebuffer all = render(nullptr), some = render(ranges.data());
  EXPECT_EQ(all.Face, some.Face);
  EXPECT_EQ(all.Color, some.Color);
  EXPECT_EQ(all.Depth, some.Depth);
  std::size_t drawn = 0;
  for (std::int32_t f : some.Face)
  {
    drawn += f >= 0;
    EXPECT_TRUE(f < 0 || !skip[static_cast<std::size_t>(f) / 64]);
  }
  EXPECT_GT(drawn, 900u); // 4 of 7 blocks, 6 pixels a square
}
