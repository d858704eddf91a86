// SPDX-License-Identifier: BSD-3-Clause
// The rasteriser's tile loop (Rasterizer.h): coverage and depth of one tile's binned triangles
// into its visibility buffer, tiny triangles four (SSE2) or eight (AVX2) at a time.
#include "Rasterizer.h"

#include "Coverage.h"
#include "CoverageAVX2.h"

#include <algorithm>

namespace phong
{
namespace raster
{

std::size_t Rasterizer::rasterizeTile(Framebuffer& fb, const std::vector<Triangle>& triangles,
  int tile, TileBuffers& tb, const Options& options) const
{
  const int tx0 = (tile % this->TilesX) * TileSize, ty0 = (tile / this->TilesX) * TileSize;
  const int tx1 = std::min(tx0 + TileSize, fb.Width) - 1,
            ty1 = std::min(ty0 + TileSize, fb.Height) - 1;
  tb.X0 = tx0;
  tb.Y0 = ty0;
  tb.MinX = tx1 + 1;
  tb.MinY = ty1 + 1;
  tb.MaxX = tb.MaxY = -1;
  const auto binned = [tile](const Chunk& c)
  { return !c.Bins[static_cast<std::size_t>(tile)].empty(); };
  if (std::none_of(this->Chunks.begin(), this->Chunks.end(), binned))
  {
    return 0;
  }
  const std::size_t n = static_cast<std::size_t>(TileSize) * TileSize;
  tb.L0.resize(n);
  tb.L1.resize(n);
  tb.Triangle.resize(n);
  for (int y = ty0; y <= ty1; ++y) // no fragments of this draw yet
  {
    std::fill_n(&tb.Triangle[static_cast<std::size_t>(y - ty0) * TileSize], tx1 - tx0 + 1, None);
  }
  constexpr std::int32_t half = 1 << (SubPixelBits - 1), one = 1 << SubPixelBits;
  std::size_t count = 0;
  int minX = tb.MinX, minY = tb.MinY, maxX = tb.MaxX, maxY = tb.MaxY; // locals: no aliasing
  // The depth test reads and writes the frame's depth in place: this thread owns the tile, and
  // the visible fragment's depth is what the draw leaves there (no copy of the tile's depth).
  float *depth = fb.Depth.data(), *lambda0 = tb.L0.data(), *lambda1 = tb.L1.data();
  Ref* visibleRef = tb.Triangle.data();
  std::uint16_t* hits = fb.Hits.data();
  // The depth test of a covered sample and, when it passes, the visibility buffer.
  auto store = [&](Ref ref, int x, int y, float l0, float l1, float z)
  {
    const std::size_t p = static_cast<std::size_t>(y) * fb.Width + x;
    if (options.CountHits)
    {
      ++hits[p];
    }
    const std::size_t i = static_cast<std::size_t>(y - ty0) * TileSize + (x - tx0);
    if (z < 0.0f || z > 1.0f || (options.DepthTest && z > depth[p]))
    {
      return false; // beyond the far plane, or hidden (LEQUAL passes ties)
    }
    if (options.PeelDepth && z <= options.PeelDepth[p])
    {
      return false; // a layer already peeled
    }
    depth[p] = z;
    visibleRef[i] = ref;
    lambda0[i] = l0;
    lambda1[i] = l1;
    ++count;
    return true;
  };
  // The box shadeTile() scans: grown by the box of each triangle with a visible sample.
  auto grow = [&](int x0, int y0, int x1, int y1)
  {
    minX = std::min(minX, x0);
    minY = std::min(minY, y0);
    maxX = std::max(maxX, x1);
    maxY = std::max(maxY, y1);
  };
#ifdef PHONG_RASTER_SSE2_COVERAGE
  // Tiny triangles (QuadBit) wait in a batch of four and go through coverQuads() together; any
  // other triangle first flushes the batch, so samples still reach store() in submission order.
  detail::QuadBatch quads;
#ifdef PHONG_RASTER_AVX2_COVERAGE
  const bool wide = UsesAVX2();
  quads.Lanes = wide ? 8 : 4;
#endif
  auto flushQuads = [&]()
  {
    unsigned visible = 0;
    auto emit = [&](int lane, int x, int y, float l0, float l1, float z)
    { visible |= store(quads.Ref[lane], x, y, l0, l1, z) ? 1u << lane : 0u; };
#ifdef PHONG_RASTER_AVX2_COVERAGE
    if (wide)
    {
      detail::coverQuadsAVX2(quads, tx0, ty0, tx1, ty1, emit);
    }
    else
#endif
    {
      detail::coverQuads(quads, tx0, ty0, tx1, ty1, emit);
    }
    for (; visible; visible &= visible - 1)
    {
      const int lane = __builtin_ctz(visible);
      grow(quads.X0[lane], quads.Y0[lane], quads.X0[lane] + quads.W[lane] - 1,
        quads.Y0[lane] + quads.H[lane] - 1);
    }
  };
#endif
  const Screen* projected = this->Projected.data();
  for (const Chunk& chunk : this->Chunks) // submission order: deterministic depth ties
  {
    for (Ref ref : chunk.Bins[static_cast<std::size_t>(tile)])
    {
      if (ref & QuadBit) // a draw triangle: no clipping, no box to compute here
      {
        ref &= ~QuadBit;
#ifdef PHONG_RASTER_SSE2_COVERAGE
        const std::uint32_t* v = triangles[ref & TriangleMask].Index;
        const bool back = (ref & BackBit) != 0; // counter-clockwise for the edge functions
        quads.add(
          ref, projected[v[0]], projected[back ? v[2] : v[1]], projected[back ? v[1] : v[2]]);
        if (quads.Count == quads.Lanes)
        {
          flushQuads();
        }
        continue;
#endif
      }
#ifdef PHONG_RASTER_SSE2_COVERAGE
      if (quads.Count > 0)
      {
        flushQuads();
      }
#endif
      const Resolved r = this->resolve(ref, triangles);
      // The pixel centres of the triangle's box within this tile (pixelBox(), clamped here).
      const Screen &q0 = *r.Q[0], &q1 = *r.Q[1], &q2 = *r.Q[2];
      const std::int32_t minXs = std::min(std::min(q0.X, q1.X), q2.X),
                         maxXs = std::max(std::max(q0.X, q1.X), q2.X);
      const std::int32_t minYs = std::min(std::min(q0.Y, q1.Y), q2.Y),
                         maxYs = std::max(std::max(q0.Y, q1.Y), q2.Y);
      const int x0 = std::max(tx0, (minXs - half + one - 1) >> SubPixelBits);
      const int y0 = std::max(ty0, (minYs - half + one - 1) >> SubPixelBits);
      const int x1 = std::min(tx1, (maxXs - half) >> SubPixelBits);
      const int y1 = std::min(ty1, (maxYs - half) >> SubPixelBits);
      if (x0 > x1 || y0 > y1)
      {
        continue;
      }
      const float Z[3] = { q0.Z, q1.Z, q2.Z };
      const detail::EdgeSetup edges(r.Q);
      bool visible = false;
#ifdef PHONG_RASTER_AVX2_COVERAGE
      // Eight centres a step for boxes at least four pixels wide (narrower ones, most of a 1M
      // mesh's that are not tiny, were 0.5 ms a frame slower there than the scalar steps).
      if (wide && x1 - x0 >= 3 && detail::boxFits32(edges, x0, y0, x1, y1))
      {
        const float invArea = 1.0f / static_cast<float>(edges.at(2, edges.X[2], edges.Y[2]));
        visible = detail::coverBoxAVX2(edges, x0, y0, x1, y1, Z, invArea,
          [&](int x, int y, float l0, float l1, float z) { return store(ref, x, y, l0, l1, z); });
        if (visible)
        {
          grow(x0, y0, x1, y1);
        }
        continue;
      }
#endif
      float invArea = 0.0f; // only once a sample is covered: many small triangles cover none
      detail::coverBox(edges, x0, y0, x1, y1,
        [&](int x, int y, std::int64_t e0, std::int64_t e1)
        {
          if (invArea == 0.0f)
          {
            invArea =
              1.0f / static_cast<float>(edges.at(2, edges.X[2], edges.Y[2])); // twice the area, > 0
          }
          // Screen-space barycentrics, then depth, affine in screen space.
          const float l0 = static_cast<float>(e0) * invArea;
          const float l1 = static_cast<float>(e1) * invArea;
          const float l2 = 1.0f - l0 - l1;
          visible |= store(ref, x, y, l0, l1, l0 * Z[0] + l1 * Z[1] + l2 * Z[2]);
        });
      if (visible)
      {
        grow(x0, y0, x1, y1);
      }
    }
  }
#ifdef PHONG_RASTER_SSE2_COVERAGE
  if (quads.Count > 0)
  {
    flushQuads();
  }
#endif
  tb.MinX = minX;
  tb.MinY = minY;
  tb.MaxX = maxX;
  tb.MaxY = maxY;
  return count;
}

} // namespace raster
} // namespace phong
