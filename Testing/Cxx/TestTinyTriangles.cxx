// SPDX-License-Identifier: BSD-3-Clause
// Coverage, visibility and barycentrics of dense small triangles (no VTK) against a brute-force
// reference with exact integer edge functions (RasterReference.h, shared with the fuzzer): the
// rasteriser's SIMD path for tiny triangles and its general path must both follow the top-left
// rule and the depth test.
#include "RasterReference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>

using namespace phong::raster;
using raster_reference::Sub;
using raster_reference::Tri;

namespace
{
constexpr int W = 256, H = 192;

/// Triangles of 0.3–4 pixels and a few of 6–40 pixels, in random orientations, with a third
/// of the coordinates on pixel centres (so edges run through samples).
std::vector<Tri> RandomTriangles(int n, unsigned seed, bool large = false)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<long long> cx(0, W * Sub - 1), cy(0, H * Sub - 1), onCentre(0, 2);
  std::uniform_real_distribution<float> depth(0.01f, 0.99f);
  std::vector<Tri> tris;
  for (int i = 0; i < n; ++i)
  {
    long long size = (i % 17 == 0) ? (6 + i % 35) * Sub : 77 + (i * 131) % (4 * Sub);
    if (large) // 4–150 pixels, and every 50th across the whole screen
    {
      size = i % 50 == 0 ? W * Sub : (4 + (i * 37) % 147) * Sub;
    }
    std::uniform_int_distribution<long long> d(-size, size);
    Tri t;
    const long long x = cx(rng), y = cy(rng);
    for (int k = 0; k < 3; ++k)
    {
      t.X[k] = std::clamp(x + d(rng), 0LL, W * Sub - 1LL);
      t.Y[k] = std::clamp(y + d(rng), 0LL, H * Sub - 1LL);
      if (onCentre(rng) == 0)
      {
        t.X[k] = t.X[k] / Sub * Sub + Sub / 2;
        t.Y[k] = t.Y[k] / Sub * Sub + Sub / 2;
      }
    }
    t.Z = depth(rng);
    tris.push_back(t);
  }
  return tris;
}

/// The draw of `tris`, with AVX2 lanes allowed or not (Rasterizer::UsesAVX2()).
Framebuffer DrawTiny(const std::vector<Tri>& tris, bool avx2)
{
  // Clip coordinates that project exactly onto the sub-pixel positions: x / (W·256) is exact.
  const raster_reference::Draw draw = raster_reference::MakeDraw(tris, W, H);
  Framebuffer fb;
  Framebuffer::Planes planes;
  planes.Hits = planes.Faces = true;
  fb.resize(W, H, planes);
  fb.clear(glm::vec3(-1.f));
  Options o;
  o.CountHits = true;
  const bool before = Rasterizer::UsesAVX2();
  Rasterizer::AllowAVX2(avx2);
  Rasterizer r;
  const Statistics stats =
    r.draw(fb, draw.Clip, draw.Triangles, raster_reference::PositionShader{ &draw.Position }, o);
  Rasterizer::AllowAVX2(before);
  EXPECT_EQ(stats.TrianglesIn, tris.size());
  return fb;
}
/// Every pixel of fb against the exact integer reference: coverage count and winner, and for
/// covered pixels the depth and the interpolated window position (affine, w = 1: the centre).
void ExpectReference(const Framebuffer& fb, const std::vector<Tri>& tris)
{
  std::size_t covered = 0;
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const raster_reference::Pixel ref = raster_reference::Reference(tris, x, y);
      const std::size_t p = static_cast<std::size_t>(y) * W + x;
      ASSERT_EQ(fb.Hits[p], ref.Hits) << "pixel " << x << "," << y;
      ASSERT_EQ(fb.Face[p], ref.Winner) << "pixel " << x << "," << y;
      if (ref.Winner >= 0)
      {
        ++covered;
        // Depths of one triangle are equal at its corners: within float rounding of it.
        EXPECT_NEAR(fb.Depth[p], ref.Depth, 1e-6f);
        EXPECT_NEAR(fb.Color[3 * p], x + 0.5f, 2e-3f) << x << "," << y;
        EXPECT_NEAR(fb.Color[3 * p + 1], y + 0.5f, 2e-3f) << x << "," << y;
      }
    }
  }
  EXPECT_GT(covered, std::size_t(W * H / 4)); // the test draws something
}

/// Two draws' framebuffers bit for bit.
void ExpectSameBits(const Framebuffer& a, const Framebuffer& b)
{
  EXPECT_EQ(a.Hits, b.Hits);
  EXPECT_EQ(a.Face, b.Face);
  EXPECT_EQ(0, std::memcmp(a.Depth.data(), b.Depth.data(), a.Depth.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.Color.data(), b.Color.data(), a.Color.size() * sizeof(float)));
}
} // namespace

TEST(TinyTriangles, MatchABruteForceReference)
{
  const std::vector<Tri> tris = RandomTriangles(6000, 7);
  for (bool avx2 : { false, true }) // four SSE2 lanes, and eight AVX2 lanes where the CPU has them
  {
    SCOPED_TRACE(avx2 ? "AVX2 allowed" : "SSE2");
    ExpectReference(DrawTiny(tris, avx2), tris);
  }
}

TEST(TinyTriangles, LargerTrianglesMatchTheReferenceOnBothPaths)
{
  // Boxes of many pixel centres (eight a step in AVX2 where their edge functions fit 32 bits,
  // else 64-bit scalar steps) against the exact integer reference, and both paths bit for bit.
  const std::vector<Tri> tris = RandomTriangles(1500, 5, true);
  const Framebuffer a = DrawTiny(tris, false), b = DrawTiny(tris, true);
  ExpectReference(a, tris);
  ExpectSameBits(a, b);
}

TEST(TinyTriangles, AVX2LanesGiveTheSSE2LanesBits)
{
  if (!Rasterizer::UsesAVX2())
  {
    GTEST_SKIP() << "this processor has no AVX2 (or PHONG_NO_AVX2 is set)";
  }
  // Dense tiny triangles, so most batches are full and many are split at larger triangles.
  for (unsigned seed : { 3u, 11u, 29u })
  {
    const std::vector<Tri> tris = RandomTriangles(20000, seed);
    ExpectSameBits(DrawTiny(tris, false), DrawTiny(tris, true));
  }
}
