// SPDX-License-Identifier: BSD-3-Clause
// Rasteriser properties (no VTK): watertight coverage, perspective-correct interpolation against
// analytic ray-plane intersections, near-plane clipping, and thread-count independence.
#include "Rasterizer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>

using namespace phong::raster;

namespace
{
/// Clip positions, and the position each vertex carries as its attribute.
struct Mesh
{
  std::vector<glm::vec4> Clip;
  std::vector<glm::vec3> P;
  void Add(const glm::vec4& clip, const glm::vec3& p)
  {
    this->Clip.push_back(clip);
    this->P.push_back(p);
  }
  /// Orthographic: clip = NDC = the position.
  void Ortho(float x, float y, float z = 0.f)
  {
    this->Add(glm::vec4(x, y, z, 1.f), glm::vec3(x, y, z));
  }
  std::size_t Size() const { return this->Clip.size(); }
};

/// Colour = the interpolated position attribute.
struct PositionShader
{
  const Mesh& M;
  glm::vec3 operator()(const Fragment& f) const { return interpolate(this->M.P.data(), f); }
};

/// Face ids always (the tests read them), sample counts when asked.
Framebuffer::Planes Planes(bool hits)
{
  Framebuffer::Planes p;
  p.Hits = hits;
  p.Faces = true;
  return p;
}

/// Pixel centre (x+½, y+½) in NDC.
glm::vec2 CentreNdc(int x, int y, int w, int h)
{
  return { (x + 0.5f) / w * 2.f - 1.f, (y + 0.5f) / h * 2.f - 1.f };
}
} // namespace

TEST(Rasterizer, ThousandTriangleFanHitsEveryPixelOnce)
{
  const int W = 301, H = 257, n = 1000;
  Mesh v;
  v.Ortho(0.013f, -0.021f);
  std::vector<Triangle> t;
  const float pi = std::acos(-1.f);
  for (int i = 0; i < n; ++i)
  {
    v.Ortho(0.9f * std::cos(2 * pi * i / n), 0.9f * std::sin(2 * pi * i / n));
    t.push_back({ { 0u, std::uint32_t(1 + i), std::uint32_t(1 + (i + 1) % n) }, i });
  }
  Framebuffer fb;
  fb.resize(W, H, Planes(true));
  fb.clear(glm::vec3(0));
  Options o;
  o.CountHits = true;
  o.DepthTest = false;
  Rasterizer r;
  r.draw(fb, v.Clip, t, PositionShader{ v }, o);
  int inside = 0, maxHits = 0;
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const int hits = fb.Hits[static_cast<size_t>(y) * W + x];
      maxHits = std::max(maxHits, hits);
      const glm::vec2 p = CentreNdc(x, y, W, H);
      // Well inside the 1000-gon (its inradius is 0.9·cos(π/1000)): exactly one hit.
      if (glm::length(p) < 0.89f)
      {
        ++inside;
        ASSERT_EQ(hits, 1) << "crack or double hit at " << x << "," << y;
      }
      else if (glm::length(p) > 0.91f)
      {
        ASSERT_EQ(hits, 0);
      }
    }
  }
  EXPECT_EQ(maxHits, 1);
  EXPECT_GT(inside, 40000);
}

TEST(Rasterizer, JitteredGridIsWatertight)
{
  // A 37x23 grid over [-0.8,0.8]^2 with jittered interior vertices and both diagonal directions.
  const int W = 400, H = 300, nx = 37, ny = 23;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> jitter(
    -0.2f, 0.2f); // small enough to keep every quad convex
  Mesh v;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      const bool border = i == 0 || j == 0 || i == nx || j == ny;
      const float x = -0.8f + 1.6f * (i + (border ? 0.f : jitter(rng))) / nx;
      const float y = -0.8f + 1.6f * (j + (border ? 0.f : jitter(rng))) / ny;
      v.Ortho(x, y);
    }
  }
  std::vector<Triangle> t;
  auto id = [&](int i, int j) { return std::uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const std::int32_t f = static_cast<std::int32_t>(t.size());
      if ((i + j) % 2)
      {
        t.push_back({ { a, b, c }, f });
        t.push_back({ { a, c, d }, f + 1 });
      }
      else
      {
        t.push_back({ { a, b, d }, f });
        t.push_back({ { b, c, d }, f + 1 });
      }
    }
  }
  Framebuffer fb;
  fb.resize(W, H, Planes(true));
  fb.clear(glm::vec3(0));
  Options o;
  o.CountHits = true;
  Rasterizer r;
  r.draw(fb, v.Clip, t, PositionShader{ v }, o);
  long expected = 0, total = 0;
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const glm::vec2 p = CentreNdc(x, y, W, H);
      const int hits = fb.Hits[static_cast<size_t>(y) * W + x];
      total += hits;
      ASSERT_LE(hits, 1);
      if (std::fabs(p.x) < 0.799f && std::fabs(p.y) < 0.799f)
      {
        ++expected;
        ASSERT_EQ(hits, 1) << x << "," << y;
      }
    }
  }
  EXPECT_NEAR(total, expected, 2 * (W + H)); // the square's own border pixels may go either way
}

TEST(Rasterizer, PerspectiveCorrectOnATiltedPlane)
{
  // The plane y = −1 seen from the origin looking down −z: every pixel's interpolated world
  // position must be the ray–plane intersection (affine interpolation misses by up to ~10%).
  const int W = 160, H = 120;
  const glm::mat4 proj = glm::perspective(glm::radians(60.f), float(W) / H, 0.5f, 100.f);
  Mesh v;
  for (glm::vec3 p : { glm::vec3(-20, -1, -1), glm::vec3(20, -1, -1), glm::vec3(20, -1, -60),
         glm::vec3(-20, -1, -60) })
  {
    v.Add(proj * glm::vec4(p, 1.f), p);
  }
  std::vector<Triangle> t{ { { 0, 1, 2 }, 0 }, { { 0, 2, 3 }, 1 } };
  Framebuffer fb;
  fb.resize(W, H, Planes(false));
  fb.clear(glm::vec3(0));
  Rasterizer r;
  r.draw(fb, v.Clip, t, PositionShader{ v }, Options{});
  const glm::mat4 inv = glm::inverse(proj);
  double worst = 0;
  int covered = 0;
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const size_t i = static_cast<size_t>(y) * W + x;
      if (fb.Face[i] < 0)
      {
        continue;
      }
      ++covered;
      const glm::vec2 ndc = CentreNdc(x, y, W, H);
      glm::vec4 far = inv * glm::vec4(ndc, 1.f, 1.f);
      const glm::vec3 dir = glm::vec3(far) / far.w;
      const float s = -1.f / dir.y; // ray from the origin to y = −1
      const glm::vec3 exact = s * dir;
      const glm::vec3 got(fb.Color[3 * i], fb.Color[3 * i + 1], fb.Color[3 * i + 2]);
      worst = std::max(worst, double(glm::length(got - exact) / glm::length(exact)));
      // The window depth must match the exact point's too.
      const glm::vec4 clip = proj * glm::vec4(exact, 1.f);
      EXPECT_NEAR(fb.Depth[i], clip.z / clip.w * 0.5f + 0.5f, 2e-5f);
    }
  }
  EXPECT_GT(covered, W * H / 3);
  EXPECT_LT(worst, 2e-3) << "relative error of the interpolated position";
}

TEST(Rasterizer, NearPlaneClipsTrianglesBehindTheEye)
{
  // A ground triangle reaching behind the camera (z > 0): the part in front must be drawn,
  // correctly interpolated, and nothing smeared above the horizon.
  const int W = 200, H = 100;
  const glm::mat4 proj = glm::perspective(glm::radians(50.f), float(W) / H, 0.1f, 50.f);
  Mesh v;
  for (glm::vec3 p : { glm::vec3(-30, -1, 20), glm::vec3(30, -1, 20), glm::vec3(0, -1, -40) })
  {
    v.Add(proj * glm::vec4(p, 1.f), p);
  }
  ASSERT_LT(v.Clip[0].w, 0.f); // behind the eye
  std::vector<Triangle> t{ { { 0, 1, 2 }, 7 } };
  Framebuffer fb;
  fb.resize(W, H, Planes(false));
  fb.clear(glm::vec3(0));
  Rasterizer r;
  const Statistics st = r.draw(fb, v.Clip, t, PositionShader{ v }, Options{});
  EXPECT_EQ(st.TrianglesClipped, 1u);
  const glm::mat4 inv = glm::inverse(proj);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const size_t i = static_cast<size_t>(y) * W + x;
      const glm::vec2 ndc = CentreNdc(x, y, W, H);
      if (ndc.y > 0)
      {
        ASSERT_EQ(fb.Face[i], -1) << "drawn above the horizon at " << x << "," << y;
        continue;
      }
      if (fb.Face[i] < 0)
      {
        continue;
      }
      glm::vec4 far = inv * glm::vec4(ndc, 1.f, 1.f);
      const glm::vec3 dir = glm::vec3(far) / far.w;
      const glm::vec3 exact = (-1.f / dir.y) * dir;
      const glm::vec3 got(fb.Color[3 * i], fb.Color[3 * i + 1], fb.Color[3 * i + 2]);
      ASSERT_LT(glm::length(got - exact) / glm::length(exact), 3e-3) << x << "," << y;
    }
  }
  // The bottom centre rows are well inside the triangle's visible part.
  EXPECT_EQ(fb.Face[static_cast<size_t>(2) * W + W / 2], 7);
}

TEST(Rasterizer, SameImageForOneAndTwoThreads)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f);
  Mesh v;
  std::vector<Triangle> t;
  for (int i = 0; i < 30000; ++i)
  {
    const std::uint32_t b = static_cast<std::uint32_t>(v.Size());
    const glm::vec3 c(u(rng), u(rng), u(rng) * 0.8f);
    for (int k = 0; k < 3; ++k)
    {
      v.Ortho(c.x + 0.1f * u(rng), c.y + 0.1f * u(rng), c.z);
    }
    t.push_back({ { b, b + 1, b + 2 }, i });
  }
  auto render = [&](int threads)
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Framebuffer fb;
    fb.resize(333, 222, Planes(false));
    fb.clear(glm::vec3(0.1f));
    Rasterizer r;
    r.draw(fb, v.Clip, t, PositionShader{ v }, Options{});
    return fb;
  };
  const Framebuffer a = render(1), b = render(2);
  EXPECT_EQ(a.Color, b.Color);
  EXPECT_EQ(a.Depth, b.Depth);
  EXPECT_EQ(a.Face, b.Face);
}

TEST(Rasterizer, EdgesThroughPixelCentresAreOwnedOnce)
{
  // Vertices on pixel centres every 8 pixels: every edge (horizontal, vertical and diagonal)
  // runs through sample points, so only the top-left rule keeps the count at one.
  const int W = 64, H = 64, n = 7;
  Mesh v;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const glm::vec2 p = CentreNdc(4 + 8 * i, 4 + 8 * j, W, H);
      v.Ortho(p.x, p.y);
    }
  }
  std::vector<Triangle> t;
  auto id = [&](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      t.push_back({ { id(i, j), id(i + 1, j), id(i + 1, j + 1) }, 0 });
      t.push_back({ { id(i, j), id(i + 1, j + 1), id(i, j + 1) }, 1 });
    }
  }
  Framebuffer fb;
  fb.resize(W, H, Planes(true));
  fb.clear(glm::vec3(0));
  Options o;
  o.CountHits = true;
  Rasterizer r;
  r.draw(fb, v.Clip, t, PositionShader{ v }, o);
  for (int y = 4; y <= 4 + 8 * n; ++y)
  {
    for (int x = 4; x <= 4 + 8 * n; ++x)
    {
      const int hits = fb.Hits[static_cast<size_t>(y) * W + x];
      // The mesh's own right and bottom boundaries are owned by no triangle (y points up).
      const bool outerRightOrBottom = x == 4 + 8 * n || y == 4;
      ASSERT_EQ(hits, outerRightOrBottom ? 0 : 1) << x << "," << y;
    }
  }
}

TEST(Rasterizer, GuardBandClipsHugeTrianglesWithoutCracks)
{
  // A triangle reaching 1000 viewports beyond the screen: clipped to the guard band, it must
  // still cover every pixel exactly once and interpolate exactly (orthographic: affine).
  const int W = 120, H = 90;
  Mesh v;
  v.Ortho(-1000.f, -1000.f);
  v.Ortho(1000.f, -1000.f);
  v.Ortho(0.f, 1000.f);
  std::vector<Triangle> t{ { { 0, 1, 2 }, 3 } };
  Framebuffer fb;
  fb.resize(W, H, Planes(true));
  fb.clear(glm::vec3(0));
  Options o;
  o.CountHits = true;
  Rasterizer r;
  const Statistics st = r.draw(fb, v.Clip, t, PositionShader{ v }, o);
  EXPECT_EQ(st.TrianglesClipped, 1u);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const size_t i = static_cast<size_t>(y) * W + x;
      ASSERT_EQ(fb.Hits[i], 1) << x << "," << y;
      const glm::vec2 p = CentreNdc(x, y, W, H);
      ASSERT_NEAR(fb.Color[3 * i], p.x, 1e-3f);
      ASSERT_NEAR(fb.Color[3 * i + 1], p.y, 1e-3f);
    }
  }
}

TEST(Rasterizer, BackFacesAreFlaggedOrCulled)
{
  struct FacingShader
  {
    glm::vec3 operator()(const Fragment& f) const { return glm::vec3(f.Front ? 1.f : 2.f); }
  };
  // Clockwise on screen: a back face.
  Mesh v;
  v.Ortho(-0.5f, -0.5f);
  v.Ortho(0.f, 0.5f);
  v.Ortho(0.5f, -0.5f);
  std::vector<Triangle> t{ { { 0, 1, 2 }, 0 } };
  Framebuffer fb;
  fb.resize(40, 40, Planes(false));
  Rasterizer r;
  for (bool cull : { false, true })
  {
    fb.clear(glm::vec3(0));
    Options o;
    o.CullBackFaces = cull;
    const Statistics st = r.draw(fb, v.Clip, t, FacingShader{}, o);
    const size_t centre = 20 * 40 + 20;
    EXPECT_EQ(fb.Color[3 * centre], cull ? 0.f : 2.f);
    EXPECT_EQ(st.Fragments > 0, !cull);
  }
}

TEST(Rasterizer, ClearResetsWhatEarlierFramesDrew)
{
  // clear() is carried out by the next draw tile by tile, or by finishClear(): every frame
  // must equal the same draw into a fresh framebuffer, whatever earlier frames left behind.
  const int W = 200, H = 150;
  Mesh v;
  v.Ortho(-0.9f, -0.9f, 0.2f);
  v.Ortho(0.9f, -0.8f, 0.2f);
  v.Ortho(0.1f, 0.95f, 0.2f); // a big triangle
  v.Ortho(0.5f, 0.5f, -0.3f);
  v.Ortho(0.7f, 0.55f, -0.3f);
  v.Ortho(0.6f, 0.8f, -0.3f); // a small one, elsewhere in part
  const std::vector<Triangle> big{ { { 0, 1, 2 }, 0 } }, small{ { { 3, 4, 5 }, 1 } }, none;
  auto expectSame = [&](const Framebuffer& a, const Framebuffer& b, const char* what)
  {
    ASSERT_EQ(a.Color, b.Color) << what;
    ASSERT_EQ(a.Depth, b.Depth) << what;
    ASSERT_EQ(a.Face, b.Face) << what;
    ASSERT_EQ(a.Bytes, b.Bytes) << what;
  };
  Framebuffer::Planes planes;
  planes.Faces = planes.Bytes = true;
  Rasterizer r;
  Framebuffer reused;
  reused.resize(W, H, planes);
  auto frame = [&](Framebuffer& fb, const glm::vec3& background, const std::vector<Triangle>& t)
  {
    fb.clear(background);
    if (!t.empty())
    {
      r.draw(fb, v.Clip, t, PositionShader{ v }, Options{});
    }
    fb.finishClear();
  };
  auto fresh = [&](const glm::vec3& background, const std::vector<Triangle>& t)
  {
    Framebuffer fb;
    fb.resize(W, H, planes);
    frame(fb, background, t);
    return fb;
  };
  const glm::vec3 grey(0.25f), blue(0.1f, 0.2f, 0.9f);
  frame(reused, grey, big);
  expectSame(reused, fresh(grey, big), "first frame");
  frame(reused, grey, small); // the big triangle's pixels must be background again
  expectSame(reused, fresh(grey, small), "smaller frame");
  frame(reused, grey, none); // nothing drawn: finishClear() alone
  expectSame(reused, fresh(grey, none), "empty frame");
  reused.clear(grey); // two clears in a row, then a new background
  frame(reused, blue, big);
  expectSame(reused, fresh(blue, big), "new background");
  for (std::size_t p = 0; p < reused.Depth.size(); ++p)
  {
    if (reused.Face[p] < 0)
    {
      ASSERT_EQ(reused.Depth[p], 1.0f);
      ASSERT_EQ(reused.Color[3 * p + 2], 0.9f);
    }
  }
}
