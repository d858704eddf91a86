// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: up to 64 random triangles on a small screen (1–80 × 1–80 pixels) through
// the rasteriser (Rendering/Core/Rasterizer.h), in one or two draws, checked pixel by pixel
// against the brute-force exact-integer reference of TestTinyTriangles (Testing/Cxx/
// RasterReference.h): coverage count, the visible triangle (top-left rule, LEQUAL depth in
// submission order, optional back-face culling), its depth and its barycentrics (the
// interpolated window position is the pixel centre). Vertices lie within 2 screens of the
// viewport (inside the guard band, so no clipping changes the exact positions); w is a power
// of two, so the projection stays exact. No VTK.
#include "RasterReference.h"

#include <fuzzer/FuzzedDataProvider.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

using raster_reference::Sub;
using raster_reference::Tri;

namespace
{
[[noreturn]] void Mismatch(const char* what, int x, int y, double got, double want)
{
  std::fprintf(stderr,
    "FuzzRasterizer mismatch: %s at pixel %d,%d: rasteriser %.9g, reference %.9g\n", what, x, y,
    got, want);
  std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // One thread: the image is the same for any thread count (fixed chunks), and a small
  // screen is not worth TBB's hand-offs; the two cores run two fuzzers.
  static tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
  FuzzedDataProvider in(data, size);
  const int W = in.ConsumeIntegralInRange<int>(1, 80), H = in.ConsumeIntegralInRange<int>(1, 80);
  const bool cull = in.ConsumeBool();
  const float w = std::ldexp(1.f, in.ConsumeIntegralInRange<int>(-4, 8));
  const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(0, 64);
  std::vector<Tri> tris;
  for (std::size_t i = 0; i < n && in.remaining_bytes() > 0; ++i)
  {
    Tri t;
    // The first vertex anywhere within a screen of the viewport, the others at offsets of up
    // to 2^0 … 2^15 sub-pixels (tiny to screen-sized); some snapped to pixel centres.
    t.X[0] = in.ConsumeIntegralInRange<long long>(-W * Sub, 2LL * W * Sub);
    t.Y[0] = in.ConsumeIntegralInRange<long long>(-H * Sub, 2LL * H * Sub);
    const long long extent = 1LL << in.ConsumeIntegralInRange<int>(0, 15);
    for (int k = 1; k < 3; ++k)
    {
      t.X[k] = std::clamp(t.X[0] + in.ConsumeIntegralInRange<long long>(-extent, extent),
        -2LL * W * Sub, 3LL * W * Sub);
      t.Y[k] = std::clamp(t.Y[0] + in.ConsumeIntegralInRange<long long>(-extent, extent),
        -2LL * H * Sub, 3LL * H * Sub);
    }
    const unsigned snap = in.ConsumeIntegral<std::uint8_t>();
    for (int k = 0; k < 3; ++k)
    {
      if (snap & (1u << k))
      {
        // floor division, so negative positions snap to their own pixel's centre too
        const long long px = t.X[k] >= 0 ? t.X[k] / Sub : -((-t.X[k] + Sub - 1) / Sub);
        const long long py = t.Y[k] >= 0 ? t.Y[k] / Sub : -((-t.Y[k] + Sub - 1) / Sub);
        t.X[k] = px * Sub + Sub / 2, t.Y[k] = py * Sub + Sub / 2;
      }
    }
    // Distinct depths 1/16384 apart or more (no ties for float rounding to decide); ties of
    // equal depth in one triangle are LEQUAL's business and stay exact.
    t.Z = 0.01f + float(in.ConsumeIntegralInRange<int>(0, 127) * 64 + static_cast<int>(i)) / 8300.f;
    tris.push_back(t);
  }
  const std::size_t split =
    tris.empty() ? 0 : in.ConsumeIntegralInRange<std::size_t>(0, tris.size());

  // Kept across inputs, as a renderer keeps them across frames: resize, lazy clear and the
  // rasteriser's buffers are exercised too.
  static phong::raster::Framebuffer fb;
  static phong::raster::Rasterizer r;
  phong::raster::Framebuffer::Planes planes;
  planes.Hits = planes.Faces = true;
  fb.resize(W, H, planes);
  fb.clear(glm::vec3(-1.f));
  phong::raster::Options o;
  o.CountHits = true;
  o.CullBackFaces = cull;
  // Two draws (depth testing spans them), face ids continuing across.
  for (int part = 0; part < 2; ++part)
  {
    const std::vector<Tri> sub(
      tris.begin() + (part ? split : 0), part ? tris.end() : tris.begin() + split);
    raster_reference::Draw draw = raster_reference::MakeDraw(sub, W, H, w);
    for (phong::raster::Triangle& t : draw.Triangles)
    {
      t.Face += part ? static_cast<std::int32_t>(split) : 0;
    }
    const phong::raster::Statistics stats =
      r.draw(fb, draw.Clip, draw.Triangles, raster_reference::PositionShader{ &draw.Position }, o);
    if (stats.TrianglesIn != sub.size())
    {
      Mismatch("triangles in", -1, -1, double(stats.TrianglesIn), double(sub.size()));
    }
  }
  fb.finishClear();

  const std::vector<raster_reference::Pixel> image =
    raster_reference::ReferenceImage(tris, W, H, cull);
  // Spot checks of the one-pass image against the per-pixel reference the test uses.
  for (int k = 0; k < 4; ++k)
  {
    const int x = (k * 37) % W, y = (k * 53) % H;
    const raster_reference::Pixel a = raster_reference::Reference(tris, x, y, cull);
    const raster_reference::Pixel& b = image[static_cast<std::size_t>(y) * W + x];
    if (a.Hits != b.Hits || a.Winner != b.Winner)
    {
      Mismatch("reference image against per-pixel reference", x, y, b.Winner, a.Winner);
    }
  }
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const raster_reference::Pixel& ref = image[static_cast<std::size_t>(y) * W + x];
      const std::size_t p = static_cast<std::size_t>(y) * W + x;
      if (fb.Hits[p] != ref.Hits)
      {
        Mismatch("coverage count", x, y, fb.Hits[p], ref.Hits);
      }
      if (fb.Face[p] != ref.Winner)
      {
        Mismatch("visible triangle", x, y, fb.Face[p], ref.Winner);
      }
      if (ref.Winner < 0)
      {
        if (fb.Depth[p] != 1.f || fb.Color[3 * p] != -1.f)
        {
          Mismatch("background depth", x, y, fb.Depth[p], 1.0);
        }
        continue;
      }
      if (!(std::fabs(fb.Depth[p] - ref.Depth) <= 1e-6f))
      {
        Mismatch("depth", x, y, fb.Depth[p], ref.Depth);
      }
      // Barycentrics: the interpolated window position is the pixel centre (to float rounding
      // of positions up to 3 screens across).
      if (!(std::fabs(fb.Color[3 * p] - (x + 0.5f)) <= 2e-3f))
      {
        Mismatch("barycentric x", x, y, fb.Color[3 * p], x + 0.5);
      }
      if (!(std::fabs(fb.Color[3 * p + 1] - (y + 0.5f)) <= 2e-3f))
      {
        Mismatch("barycentric y", x, y, fb.Color[3 * p + 1], y + 0.5);
      }
    }
  }
  return 0;
}
