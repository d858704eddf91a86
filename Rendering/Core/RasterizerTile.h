// The templated part of Rasterizer.h: the per-tile loop. Included by Rasterizer.h only.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#if defined(__SSE__) || defined(_M_X64)
#include <xmmintrin.h>
#define PHONG_RASTER_HAS_MXCSR 1
#endif

namespace phong
{
namespace raster
{
namespace detail
{
/// Flush denormals to zero in this scope: pow(x, 128) underflows across most of a surface and
/// denormal arithmetic is ~100× slower on x86.
struct DenormalsAreZero
{
#ifdef PHONG_RASTER_HAS_MXCSR
  unsigned int Saved = _mm_getcsr();
  DenormalsAreZero() { _mm_setcsr(this->Saved | 0x8040u); } // FTZ | DAZ
  ~DenormalsAreZero() { _mm_setcsr(this->Saved); }
#endif
};

/// Edge function of a→b at p (all fixed point): > 0 on the left of a→b (inside a CCW triangle).
inline std::int64_t edge(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
  std::int64_t px, std::int64_t py)
{
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/// Top-left rule (y up, CCW): an edge owns the samples exactly on it when it is a left edge
/// (going down) or a top edge (horizontal, going left); others get a bias of −1.
inline std::int64_t fillBias(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by)
{
  const std::int64_t dx = bx - ax, dy = by - ay;
  return (dy < 0 || (dy == 0 && dx < 0)) ? 0 : -1;
}
} // namespace detail

template <typename Shader>
Statistics Rasterizer::draw(Framebuffer& fb, const std::vector<ClipVertex>& vertices,
  const std::vector<Triangle>& triangles, const Shader& shader, const Options& options)
{
  this->setup(fb, vertices, triangles, options);
  Statistics stats;
  stats.TrianglesIn = triangles.size();
  bool empty = fb.MinX > fb.MaxX;
  for (const Chunk& c : this->Chunks)
  {
    stats.TrianglesClipped += c.Clipped;
    stats.TrianglesRasterized += c.Triangles.size();
    if (!c.Triangles.empty()) // grow the touched rectangle by the chunk's
    {
      fb.MinX = empty ? c.MinX : std::min(fb.MinX, c.MinX);
      fb.MinY = empty ? c.MinY : std::min(fb.MinY, c.MinY);
      fb.MaxX = empty ? c.MaxX : std::max(fb.MaxX, c.MaxX);
      fb.MaxY = empty ? c.MaxY : std::max(fb.MaxY, c.MaxY);
      empty = false;
    }
  }
  const std::uint32_t nVertices = static_cast<std::uint32_t>(vertices.size());
  const int nTiles = this->TilesX * this->TilesY;
  const bool bytes = !fb.Bytes.empty(), faces = !fb.Face.empty();
  std::vector<std::size_t> fragments(static_cast<std::size_t>(nTiles), 0);

  tbb::parallel_for(tbb::blocked_range<int>(0, nTiles, 1), [&](const tbb::blocked_range<int>& r) {
    detail::DenormalsAreZero ftz;
    for (int tile = r.begin(); tile != r.end(); ++tile)
    {
      const int tx0 = (tile % this->TilesX) * TileSize, ty0 = (tile / this->TilesX) * TileSize;
      const int tx1 = std::min(tx0 + TileSize, fb.Width) - 1, ty1 = std::min(ty0 + TileSize, fb.Height) - 1;
      std::size_t count = 0;
      for (const Chunk& chunk : this->Chunks) // submission order: deterministic depth ties
      {
        for (std::uint32_t t : chunk.Bins[static_cast<std::size_t>(tile)])
        {
          const Setup& s = chunk.Triangles[t];
          const int x0 = std::max<int>(s.MinX, tx0), x1 = std::min<int>(s.MaxX, tx1);
          const int y0 = std::max<int>(s.MinY, ty0), y1 = std::min<int>(s.MaxY, ty1);
          if (x0 > x1 || y0 > y1)
          {
            continue;
          }
          const Screen* q[3];
          for (int k = 0; k < 3; ++k)
          {
            q[k] = s.Index[k] < nVertices ? &this->Projected[s.Index[k]]
                                          : &chunk.ExtraScreen[s.Index[k] - nVertices];
          }
          // Attributes and 1/area only once a sample is covered: most triangles of a dense
          // mesh are a pixel or two, and many cover no sample centre at all.
          const ClipVertex* v[3] = { nullptr, nullptr, nullptr };
          float invArea = 0.0f;
          const float Z[3] = { q[0]->Z, q[1]->Z, q[2]->Z };
          const float InvW[3] = { q[0]->InvW, q[1]->InvW, q[2]->InvW };
          const std::int64_t X0 = q[0]->X, Y0 = q[0]->Y, X1 = q[1]->X, Y1 = q[1]->Y, X2 = q[2]->X, Y2 = q[2]->Y;
          const std::int64_t b0 = detail::fillBias(X1, Y1, X2, Y2);
          const std::int64_t b1 = detail::fillBias(X2, Y2, X0, Y0);
          const std::int64_t b2 = detail::fillBias(X0, Y0, X1, Y1);
          const std::int64_t step = std::int64_t(1) << SubPixelBits;
          const std::int64_t half = step / 2;
          for (int y = y0; y <= y1; ++y)
          {
            const std::int64_t py = y * step + half; // sample at the pixel centre
            const std::int64_t px0 = x0 * step + half;
            // Edge functions at the row's first sample, then stepped by one pixel.
            std::int64_t e0 = detail::edge(X1, Y1, X2, Y2, px0, py) + b0;
            std::int64_t e1 = detail::edge(X2, Y2, X0, Y0, px0, py) + b1;
            std::int64_t e2 = detail::edge(X0, Y0, X1, Y1, px0, py) + b2;
            const std::int64_t d0 = -(Y2 - Y1) * step, d1 = -(Y0 - Y2) * step, d2 = -(Y1 - Y0) * step;
            for (int x = x0; x <= x1; ++x, e0 += d0, e1 += d1, e2 += d2)
            {
              if ((e0 | e1 | e2) < 0)
              {
                continue; // outside (or on an edge the fill rule gives to the neighbour)
              }
              const std::size_t pixel = static_cast<std::size_t>(y) * fb.Width + x;
              if (options.CountHits)
              {
                ++fb.Hits[pixel];
              }
              if (!v[0])
              {
                invArea = 1.0f / static_cast<float>(detail::edge(X0, Y0, X1, Y1, X2, Y2)); // > 0
                for (int k = 0; k < 3; ++k)
                {
                  v[k] = s.Index[k] < nVertices ? &vertices[s.Index[k]] : &chunk.Extra[s.Index[k] - nVertices];
                }
              }
              // Screen-space barycentrics (bias removed), then depth, affine in screen space.
              const float l0 = static_cast<float>(e0 - b0) * invArea;
              const float l1 = static_cast<float>(e1 - b1) * invArea;
              const float l2 = 1.0f - l0 - l1;
              const float z = l0 * Z[0] + l1 * Z[1] + l2 * Z[2];
              if (z < 0.0f || z > 1.0f || (options.DepthTest && z > fb.Depth[pixel]))
              {
                continue; // beyond the far plane, or hidden (LEQUAL passes ties)
              }
              // Perspective-correct weights: barycentrics over w, renormalised.
              const float w0 = l0 * InvW[0], w1 = l1 * InvW[1], w2 = l2 * InvW[2];
              const float norm = 1.0f / (w0 + w1 + w2);
              const float p0 = w0 * norm, p1 = w1 * norm, p2 = 1.0f - p0 - p1;
              Varying f;
              f.P = p0 * v[0]->V.P + p1 * v[1]->V.P + p2 * v[2]->V.P;
              f.N = p0 * v[0]->V.N + p1 * v[1]->V.N + p2 * v[2]->V.N;
              if (shader.UsesColor()) // Gouraud colours: skipped by shaders that do not read them
              {
                f.FrontColor = p0 * v[0]->V.FrontColor + p1 * v[1]->V.FrontColor + p2 * v[2]->V.FrontColor;
                f.BackColor = p0 * v[0]->V.BackColor + p1 * v[1]->V.BackColor + p2 * v[2]->V.BackColor;
              }
              const glm::vec3 c = shader(f, s.Face, s.Front);
              fb.Color[3 * pixel] = c.x;
              fb.Color[3 * pixel + 1] = c.y;
              fb.Color[3 * pixel + 2] = c.z;
              fb.Depth[pixel] = z;
              if (faces)
              {
                fb.Face[pixel] = s.Face;
              }
              if (bytes)
              {
                std::uint8_t* b = &fb.Bytes[4 * pixel];
                b[0] = phong::toByte(c.x);
                b[1] = phong::toByte(c.y);
                b[2] = phong::toByte(c.z);
              }
              ++count;
            }
          }
        }
      }
      fragments[static_cast<std::size_t>(tile)] = count;
    }
  });
  for (std::size_t f : fragments)
  {
    stats.Fragments += f;
  }
  return stats;
}

} // namespace raster
} // namespace phong
