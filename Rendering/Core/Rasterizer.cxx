// SPDX-License-Identifier: BSD-3-Clause
// The rasteriser's set-up (Rasterizer.h): projection, clipping, culling and binning; the tile
// loop that covers the bins is TileCoverage.cxx.
#include "Rasterizer.h"

#include "Coverage.h"
#include "Projection.h"
#include "SetupLanes.h"
#include "SetupLanesAVX2.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>

// The per-triangle lambdas of the hot loops are called from two places each; GCC stops
// inlining them once they grow, at a cost of a call and spills per triangle.
#if defined(__GNUC__)
#define PHONG_RASTER_INLINE __attribute__((always_inline))
#else
#define PHONG_RASTER_INLINE
#endif

namespace phong
{
namespace raster
{

namespace
{
/// The pixels whose centre a triangle's box can contain, clamped to the width × height screen,
/// as {x0, y0, x1, y1}: ceil(min − ½) … floor(max − ½) in pixels, and the box's extent in
/// sub-pixel units. False when there are none.
inline bool pixelBox(const Rasterizer::Screen& a, const Rasterizer::Screen& b,
  const Rasterizer::Screen& d, int width, int height, int box[4], std::int32_t extent[2])
{
  constexpr std::int32_t half = 1 << (Rasterizer::SubPixelBits - 1),
                         one = 1 << Rasterizer::SubPixelBits;
  // Floor and ceiling of v / 2^SubPixelBits: arithmetic shifts round towards −∞. Snapped
  // coordinates lie within the guard band, far from overflowing 32 bits.
  const std::int32_t minX = std::min(std::min(a.X, b.X), d.X),
                     maxX = std::max(std::max(a.X, b.X), d.X);
  const std::int32_t minY = std::min(std::min(a.Y, b.Y), d.Y),
                     maxY = std::max(std::max(a.Y, b.Y), d.Y);
  box[0] = std::max(0, (minX - half + one - 1) >> Rasterizer::SubPixelBits);
  box[1] = std::max(0, (minY - half + one - 1) >> Rasterizer::SubPixelBits);
  box[2] = std::min(width - 1, (maxX - half) >> Rasterizer::SubPixelBits);
  box[3] = std::min(height - 1, (maxY - half) >> Rasterizer::SubPixelBits);
  extent[0] = maxX - minX;
  extent[1] = maxY - minY;
  return box[0] <= box[2] && box[1] <= box[3];
}

/// Sutherland–Hodgman against one plane, `distance` ≥ 0 inside; the source-vertex weights
/// interpolate linearly, as positions do.
template <typename Distance>
void clipPolygon(std::vector<Rasterizer::ClippedVertex>& poly,
  std::vector<Rasterizer::ClippedVertex>& scratch, Distance distance)
{
  scratch.clear();
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const Rasterizer::ClippedVertex& a = poly[i];
    const Rasterizer::ClippedVertex& b = poly[(i + 1) % poly.size()];
    const float da = distance(a.Clip), db = distance(b.Clip);
    if (da >= 0)
    {
      scratch.push_back(a);
    }
    if ((da >= 0) != (db >= 0))
    {
      const float t = da / (da - db);
      Rasterizer::ClippedVertex v{ a.Clip + t * (b.Clip - a.Clip), {}, a.Source };
      for (int j = 0; j < 3; ++j)
      {
        v.Weight[j] = a.Weight[j] + t * (b.Weight[j] - a.Weight[j]);
      }
      scratch.push_back(v);
    }
  }
  poly.swap(scratch);
}
} // namespace

namespace
{
/// AVX2 where the processor has it, unless PHONG_NO_AVX2 is set (to compare, or to rule it out).
std::atomic<bool>& AVX2Allowed()
{
  static std::atomic<bool> allowed(std::getenv("PHONG_NO_AVX2") == nullptr);
  return allowed;
}
} // namespace

bool Rasterizer::UsesAVX2()
{
#ifdef PHONG_RASTER_AVX2_COVERAGE
  static const bool has = __builtin_cpu_supports("avx2");
  return has && AVX2Allowed().load(std::memory_order_relaxed);
#else
  return false;
#endif
}

void Rasterizer::AllowAVX2(bool allow)
{
  AVX2Allowed().store(allow);
}

void Rasterizer::planProjection(
  const Vertices& vertices, std::size_t triangles, const Options& options)
{
  constexpr std::size_t piece = 8192;
  this->Pieces.clear();
  auto add = [&](std::size_t first, std::size_t end)
  {
    for (std::size_t b = first; b < end; b += piece)
    {
      this->Pieces.emplace_back(b, std::min(end, b + piece));
    }
  };
  if (!options.SkipBlocks || !options.BlockVertices)
  {
    add(0, vertices.Count);
    return;
  }
  // Runs of drawn blocks, merged while their ranges touch (meshes number their points along
  // their triangles, so a run is one range); a vertex in two runs is projected twice, alike.
  const std::size_t blocks =
    (triangles + (std::size_t(1) << Options::BlockShift) - 1) >> Options::BlockShift;
  std::size_t first = 0, end = 0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    if (options.SkipBlocks[b])
    {
      continue;
    }
    const std::size_t lo = options.BlockVertices[2 * b],
                      hi = std::min<std::size_t>(options.BlockVertices[2 * b + 1], vertices.Count);
    if (lo >= hi)
    {
      continue;
    }
    if (end > first && lo <= end && hi >= first)
    {
      first = std::min(first, lo), end = std::max(end, hi);
      continue;
    }
    add(first, end);
    first = lo, end = hi;
  }
  add(first, end);
}

void Rasterizer::setup(const Framebuffer& fb, const Vertices& vertices,
  const std::vector<Triangle>& triangles, const Options& options)
{
  this->TilesX = (fb.Width + TileSize - 1) / TileSize;
  this->TilesY = (fb.Height + TileSize - 1) / TileSize;
  const std::size_t nTiles = static_cast<std::size_t>(this->TilesX) * this->TilesY;
  const std::size_t n = triangles.size();
  // The chunking depends on the triangle count only, never on the number of threads.
  const std::size_t nChunks = std::min<std::size_t>(64, n / 8192 + 1);
  this->Chunks.resize(nChunks);
  const detail::Viewport vp(fb.Width, fb.Height);
  const float gx = vp.GX, gy = vp.GY;
  this->Projected.resize(vertices.Count);
  this->Flags.resize(vertices.Count);
  // The union of all flags too: when no vertex is outside the frustum (a mesh wholly in view,
  // the usual case) the triangle loop needs no per-vertex flags at all.
  // Vertices of skipped blocks are never read: left unprojected when the caller says which
  // vertices each block uses.
  this->planProjection(vertices, n, options);
  const std::uint8_t anyFlag = tbb::parallel_reduce(
    tbb::blocked_range<std::size_t>(0, this->Pieces.size(), 1), std::uint8_t(0),
    [&](const tbb::blocked_range<std::size_t>& r, std::uint8_t any)
    {
      for (std::size_t k = r.begin(); k != r.end(); ++k)
      {
        any |= detail::projectRange(vertices, this->Pieces[k].first, this->Pieces[k].second, vp,
          this->Projected.data(), this->Flags.data());
      }
      return any;
    },
    [](std::uint8_t a, std::uint8_t b) { return static_cast<std::uint8_t>(a | b); });

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nChunks, 1),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      std::vector<ClippedVertex> poly, scratch;
      for (std::size_t c = r.begin(); c != r.end(); ++c)
      {
        Chunk& chunk = this->Chunks[c];
        chunk.Clipped.clear();
        chunk.Extra.clear();
        chunk.ExtraScreen.clear();
        chunk.ClippedSources = 0;
        chunk.Bins.resize(nTiles);
        for (auto& bin : chunk.Bins)
        {
          bin.clear();
        }
        // The chunk's counters in locals: the bins' stores cannot alias them.
        std::size_t binned = 0;
        int minX = fb.Width, minY = fb.Height, maxX = -1, maxY = -1;
        // Binning of a triangle set up with this pixel box (QuadBit only for a one-tile box).
        auto binBox = [&](Ref ref, const int box[4]) PHONG_RASTER_INLINE
        {
          ++binned;
          minX = std::min(minX, box[0]);
          minY = std::min(minY, box[1]);
          maxX = std::max(maxX, box[2]);
          maxY = std::max(maxY, box[3]);
          const int tx0 = box[0] >> TileShift, tx1 = box[2] >> TileShift, ty0 = box[1] >> TileShift,
                    ty1 = box[3] >> TileShift;
          std::vector<Ref>* row = &chunk.Bins[static_cast<std::size_t>(ty0) * this->TilesX];
          if (tx0 == tx1 && ty0 == ty1) // most triangles of a dense mesh
          {
            row[tx0].push_back(ref);
            return;
          }
          ref &= ~QuadBit;
          for (int ty = ty0; ty <= ty1; ++ty, row += this->TilesX)
          {
            for (int tx = tx0; tx <= tx1; ++tx)
            {
              row[tx].push_back(ref);
            }
          }
        };
        // Culling, set-up and binning of one triangle of window-space vertices a, b, d.
        auto bin = [&](Ref ref, const Screen& a, const Screen& b, const Screen& d)
                     PHONG_RASTER_INLINE
        {
          const std::int64_t area = detail::edge(a.X, a.Y, b.X, b.Y, d.X, d.Y);
          int box[4];
          std::int32_t extent[2];
          if (area == 0 || (area < 0 && options.CullBackFaces) ||
            (area > 0 && options.CullFrontFaces) ||
            !pixelBox(a, b, d, fb.Width, fb.Height, box, extent))
          {
            return; // covers no sample, or culled
          }
          ref |= area < 0 ? BackBit : 0;
          const bool quad = !(ref & ClippedBit) && box[2] - box[0] < 2 && box[3] - box[1] < 2 &&
            extent[0] < detail::QuadExtent && extent[1] < detail::QuadExtent;
          binBox(ref | (quad ? QuadBit : 0), box);
        };
#ifdef PHONG_RASTER_SSE2_COVERAGE
        // Four (or eight, AVX2) consecutive draw triangles whose vertices are all inside the
        // frustum: set up in lanes (SetupLanes.h) when small, by bin() otherwise. Same bins,
        // same order.
        auto binLanes = [&](std::size_t t, int count)
        {
          const Screen* v[8][3];
          for (int k = 0; k < count; ++k)
          {
            const Triangle& tri = triangles[t + k];
            for (int j = 0; j < 3; ++j)
            {
              v[k][j] = &this->Projected[tri.Index[j]];
            }
          }
          detail::TriangleLanes lanes;
#ifdef PHONG_RASTER_AVX2_COVERAGE
          if (count == 8)
          {
            detail::setupLanes8(v, static_cast<std::uint32_t>(t), fb.Width, fb.Height, this->TilesX,
              options.CullBackFaces, options.CullFrontFaces, lanes);
          }
          else
#endif
          {
            detail::setupLanes(v, static_cast<std::uint32_t>(t), fb.Width, fb.Height, this->TilesX,
              options.CullBackFaces, options.CullFrontFaces, lanes);
          }
          const int all = (1 << count) - 1;
          const int oneTile = lanes.Small & lanes.Drawn & lanes.OneTile; // the usual case
          for (int todo = (~lanes.Small | lanes.Drawn) & all; todo;
               todo &= todo - 1) // lanes in order
          {
            const int k = __builtin_ctz(static_cast<unsigned>(todo));
            if (!(lanes.Small >> k & 1))
            {
              bin(static_cast<Ref>(t + k), *v[k][0], *v[k][1], *v[k][2]);
              continue;
            }
            const int box[4] = { lanes.X0[k], lanes.Y0[k], lanes.X1[k], lanes.Y1[k] };
            if (oneTile >> k & 1)
            {
              ++binned;
              minX = std::min(minX, box[0]);
              minY = std::min(minY, box[1]);
              maxX = std::max(maxX, box[2]);
              maxY = std::max(maxY, box[3]);
              chunk.Bins[static_cast<std::size_t>(lanes.Tile[k])].push_back(lanes.Ref[k]);
              continue;
            }
            binBox(lanes.Ref[k], box);
          }
        };
        const int laneCount = UsesAVX2() ? 8 : 4;
#endif

        // A triangle crossing the near plane (or leaving the guard band): clipped in homogeneous
        // space, where positions and vertex weights are linear, then fan-triangulated and binned.
        auto clipAndBin = [&](std::size_t t, const Triangle& tri)
        {
          ++chunk.ClippedSources;
          const std::uint32_t source = static_cast<std::uint32_t>(t);
          poly.assign({ { vertices[tri.Index[0]], { 1, 0, 0 }, source },
            { vertices[tri.Index[1]], { 0, 1, 0 }, source },
            { vertices[tri.Index[2]], { 0, 0, 1 }, source } });
          clipPolygon(poly, scratch, [](const glm::vec4& p) { return p.z + p.w; });
          clipPolygon(poly, scratch, [&](const glm::vec4& p) { return gx * p.w - p.x; });
          clipPolygon(poly, scratch, [&](const glm::vec4& p) { return gx * p.w + p.x; });
          clipPolygon(poly, scratch, [&](const glm::vec4& p) { return gy * p.w - p.y; });
          clipPolygon(poly, scratch, [&](const glm::vec4& p) { return gy * p.w + p.y; });
          if (poly.size() < 3 || chunk.Clipped.size() + poly.size() >= ClippedIndexMask)
          {
            return; // nothing left (or beyond 2^24 clipped triangles in one chunk: not drawn)
          }
          const std::uint32_t first = static_cast<std::uint32_t>(chunk.Extra.size());
          for (const ClippedVertex& v : poly)
          {
            chunk.Extra.push_back(v);
            chunk.ExtraScreen.push_back(
              detail::projectVertex(v.Clip, vp)); // inside the clip planes now
          }
          for (std::uint32_t k = 1; k + 1 < poly.size(); ++k)
          {
            const Ref ref = ClippedBit | static_cast<Ref>(c) << ChunkShift |
              static_cast<Ref>(chunk.Clipped.size());
            chunk.Clipped.push_back({ { first, first + k, first + k + 1 }, tri.Face });
            bin(ref, chunk.ExtraScreen[first], chunk.ExtraScreen[first + k],
              chunk.ExtraScreen[first + k + 1]);
          }
        };

        // Triangles past 2^29 are not drawn: their index would read as a flag.
        const std::size_t last = std::min<std::size_t>(n, QuadBit);
        const std::size_t begin = last * c / nChunks, end = last * (c + 1) / nChunks;
        // Whether the vertices of triangles [t, t + count) are all inside the frustum.
        auto inView = [&](std::size_t t, int count)
        {
          if (!anyFlag)
          {
            return true;
          }
          std::uint8_t any = 0;
          for (std::size_t k = t; k < t + count; ++k)
          {
            any |= this->Flags[triangles[k].Index[0]] | this->Flags[triangles[k].Index[1]] |
              this->Flags[triangles[k].Index[2]];
          }
          return any == 0;
        };
        for (std::size_t t = begin; t < end;)
        {
          const std::size_t blockEnd =
            std::min(end, ((t >> Options::BlockShift) + 1) << Options::BlockShift);
          if (options.SkipBlocks && options.SkipBlocks[t >> Options::BlockShift])
          {
            t = blockEnd;
            continue; // the caller's: a block that draws nothing
          }
          for (; t < blockEnd; ++t)
          {
#ifdef PHONG_RASTER_SSE2_COVERAGE
            if (t + laneCount <= blockEnd && inView(t, laneCount))
            {
              binLanes(t, laneCount);
              t += laneCount - 1;
              continue;
            }
            if (laneCount == 8 && t + 4 <= blockEnd && inView(t, 4)) // a block's last four
            {
              binLanes(t, 4);
              t += 3;
              continue;
            }
#endif
            const Triangle& tri = triangles[t];
            if (anyFlag) // else every vertex is inside the frustum
            {
              const std::uint8_t fa = this->Flags[tri.Index[0]], fb_ = this->Flags[tri.Index[1]],
                                 fd = this->Flags[tri.Index[2]];
              if (fa & fb_ & fd & ~NeedsClip)
              {
                continue; // entirely outside one frustum plane
              }
              if ((fa | fb_ | fd) & NeedsClip)
              {
                clipAndBin(t, tri);
                continue;
              }
            }
            bin(static_cast<Ref>(t), this->Projected[tri.Index[0]], this->Projected[tri.Index[1]],
              this->Projected[tri.Index[2]]);
          }
        }
        chunk.Binned = binned;
        chunk.MinX = minX;
        chunk.MinY = minY;
        chunk.MaxX = maxX;
        chunk.MaxY = maxY;
      }
    });
}

} // namespace raster
} // namespace phong
