// Coverage, visibility and barycentrics of dense small triangles (no VTK) against a brute-force
// reference written here with exact integer edge functions: the rasteriser's SIMD path for
// tiny triangles and its general path must both follow the top-left rule and the depth test.
#include "Rasterizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>

using namespace phong::raster;

namespace
{
constexpr int W = 256, H = 192, Sub = 256; // sub-pixel units per pixel

/// A triangle at exact sub-pixel positions, with a constant depth.
struct Tri
{
  long long X[3], Y[3];
  float Z;
};

/// Owner of a sample exactly on edge a→b of a counter-clockwise triangle (y up): left edges
/// (going down) and top edges (horizontal, going left).
bool Owns(long long dx, long long dy)
{
  return dy < 0 || (dy == 0 && dx < 0);
}

/// Whether the centre of pixel (x, y) lies in t under the top-left rule.
bool Covers(const Tri& t, int x, int y)
{
  const long long px = x * Sub + Sub / 2, py = y * Sub + Sub / 2;
  long long X[3] = { t.X[0], t.X[1], t.X[2] }, Y[3] = { t.Y[0], t.Y[1], t.Y[2] };
  const long long area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0)
  {
    return false;
  }
  if (area < 0) // drawn as its counter-clockwise twin (back faces are not culled here)
  {
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
  }
  for (int k = 0; k < 3; ++k)
  {
    const int a = k, b = (k + 1) % 3;
    const long long e = (X[b] - X[a]) * (py - Y[a]) - (Y[b] - Y[a]) * (px - X[a]);
    if (e < 0 || (e == 0 && !Owns(X[b] - X[a], Y[b] - Y[a])))
    {
      return false;
    }
  }
  return true;
}

/// Colour = the interpolated window position in pixels: x + ½ and y + ½ at a centre.
struct PositionShader
{
  const std::vector<glm::vec3>* P;
  glm::vec3 operator()(const Fragment& f) const { return interpolate(this->P->data(), f); }
};

/// Triangles of 0.3–4 pixels and a few of 6–40 pixels, in random orientations, with a third
/// of the coordinates on pixel centres (so edges run through samples).
std::vector<Tri> RandomTriangles(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<long long> cx(0, W * Sub - 1), cy(0, H * Sub - 1), onCentre(0, 2);
  std::uniform_real_distribution<float> depth(0.01f, 0.99f);
  std::vector<Tri> tris;
  for (int i = 0; i < n; ++i)
  {
    const long long size = (i % 17 == 0) ? (6 + i % 35) * Sub : 77 + (i * 131) % (4 * Sub);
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
} // namespace

TEST(TinyTriangles, MatchABruteForceReference)
{
  const std::vector<Tri> tris = RandomTriangles(6000, 7);
  // Clip coordinates that project exactly onto the sub-pixel positions: x / (W·256) is exact.
  std::vector<glm::vec4> clip;
  std::vector<glm::vec3> position;
  std::vector<Triangle> triangles;
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    const Tri& t = tris[i];
    for (int k = 0; k < 3; ++k)
    {
      clip.emplace_back(2.f * (float(t.X[k]) / float(W * Sub)) - 1.f, 2.f * (float(t.Y[k]) / float(H * Sub)) - 1.f,
        2.f * t.Z - 1.f, 1.f);
      position.emplace_back(float(t.X[k]) / Sub, float(t.Y[k]) / Sub, t.Z);
    }
    const std::uint32_t v = static_cast<std::uint32_t>(3 * i);
    triangles.push_back({ { v, v + 1, v + 2 }, static_cast<std::int32_t>(i) });
  }
  Framebuffer fb;
  Framebuffer::Planes planes;
  planes.Hits = planes.Faces = true;
  fb.resize(W, H, planes);
  fb.clear(glm::vec3(-1.f));
  Options o;
  o.CountHits = true;
  Rasterizer r;
  const Statistics stats = r.draw(fb, clip, triangles, PositionShader{ &position }, o);
  EXPECT_EQ(stats.TrianglesIn, tris.size());

  std::size_t covered = 0, checked = 0;
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      int hits = 0, winner = -1;
      float best = 2.f;
      for (std::size_t i = 0; i < tris.size(); ++i)
      {
        // Cheap reject by the triangle's box before the exact test.
        const long long px = x * Sub + Sub / 2, py = y * Sub + Sub / 2;
        const Tri& t = tris[i];
        if (px < std::min({ t.X[0], t.X[1], t.X[2] }) || px > std::max({ t.X[0], t.X[1], t.X[2] }) ||
          py < std::min({ t.Y[0], t.Y[1], t.Y[2] }) || py > std::max({ t.Y[0], t.Y[1], t.Y[2] }) ||
          !Covers(t, x, y))
        {
          continue;
        }
        ++hits;
        if (t.Z <= best) // LEQUAL, in submission order
        {
          best = t.Z;
          winner = static_cast<int>(i);
        }
      }
      const std::size_t p = static_cast<std::size_t>(y) * W + x;
      ASSERT_EQ(fb.Hits[p], hits) << "pixel " << x << "," << y;
      ASSERT_EQ(fb.Face[p], winner) << "pixel " << x << "," << y;
      if (winner >= 0)
      {
        ++covered;
        // Depths of one triangle are equal at its corners: within float rounding of it.
        EXPECT_NEAR(fb.Depth[p], best, 1e-6f);
        // Affine (w = 1) interpolation of the window position gives the pixel centre.
        EXPECT_NEAR(fb.Color[3 * p], x + 0.5f, 2e-3f) << x << "," << y;
        EXPECT_NEAR(fb.Color[3 * p + 1], y + 0.5f, 2e-3f) << x << "," << y;
        ++checked;
      }
    }
  }
  EXPECT_GT(covered, std::size_t(W * H / 4)); // the test draws something
  EXPECT_EQ(checked, covered);
}
