// SPDX-License-Identifier: BSD-3-Clause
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
  DenormalsAreZero()
  {
    _mm_setcsr(this->Saved | 0x8040u);
  } // FTZ | DAZ
  ~DenormalsAreZero()
  {
    _mm_setcsr(this->Saved);
  }
#endif
};

/// shader.shade(fragments, count, colors) when the shader shades batches, else operator() on
/// each: a batch lets a shader decide its branches once and keep independent pixels in flight.
template <typename Shader>
inline auto shadeBatch(const Shader& shader, const Fragment* f, int count, glm::vec3* colors, int)
  -> decltype(shader.shade(f, count, colors), void())
{
  shader.shade(f, count, colors);
}
template <typename Shader>
inline void shadeBatch(const Shader& shader, const Fragment* f, int count, glm::vec3* colors, long)
{
  for (int j = 0; j < count; ++j)
  {
    colors[j] = shader(f[j]);
  }
}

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
Statistics Rasterizer::draw(Framebuffer& fb, const Vertices& vertices,
  const std::vector<Triangle>& triangles, const Shader& shader, const Options& options)
{
  this->setup(fb, vertices, triangles, options);
  Statistics stats;
  stats.TrianglesIn = triangles.size();
  bool empty = fb.MinX > fb.MaxX;
  for (const Chunk& c : this->Chunks)
  {
    stats.TrianglesClipped += c.ClippedSources;
    stats.TrianglesRasterized += c.Binned;
    if (c.Binned > 0) // grow the touched rectangle by the chunk's
    {
      fb.MinX = empty ? c.MinX : std::min(fb.MinX, c.MinX);
      fb.MinY = empty ? c.MinY : std::min(fb.MinY, c.MinY);
      fb.MaxX = empty ? c.MaxX : std::max(fb.MaxX, c.MaxX);
      fb.MaxY = empty ? c.MaxY : std::max(fb.MaxY, c.MaxY);
      empty = false;
    }
  }
  const int nTiles = this->TilesX * this->TilesY;
  std::vector<std::size_t> fragments(static_cast<std::size_t>(nTiles), 0);

  const bool clear = fb.clearIsPending();
  tbb::parallel_for(tbb::blocked_range<int>(0, nTiles, 1),
    [&](const tbb::blocked_range<int>& r)
    {
      detail::DenormalsAreZero ftz;
      TileBuffers& tb = this->Scratch.local();
      for (int tile = r.begin(); tile != r.end(); ++tile)
      {
        if (clear) // the frame's clear, while this tile is about to be in cache anyway
        {
          const int x0 = (tile % this->TilesX) * TileSize, y0 = (tile / this->TilesX) * TileSize;
          fb.clearPart(x0, y0, x0 + TileSize - 1, y0 + TileSize - 1);
        }
        fragments[static_cast<std::size_t>(tile)] =
          this->rasterizeTile(fb, triangles, tile, tb, options);
        this->shadeTile(fb, triangles, tb, shader);
      }
    });
  if (clear)
  {
    fb.clearCompleted(); // every tile has done its part
  }
  for (std::size_t f : fragments)
  {
    stats.Fragments += f;
  }
  return stats;
}

inline Rasterizer::Resolved Rasterizer::resolve(
  Ref ref, const std::vector<Triangle>& triangles) const
{
  Resolved r;
  const bool clipped = (ref & ClippedBit) != 0;
  r.ClippedIn = clipped ? &this->Chunks[(ref & IndexMask) >> ChunkShift] : nullptr;
  const Triangle& t =
    clipped ? r.ClippedIn->Clipped[ref & ClippedIndexMask] : triangles[ref & TriangleMask];
  const Screen* screen = clipped ? r.ClippedIn->ExtraScreen.data() : this->Projected.data();
  r.Front = !(ref & BackBit);
  r.Index[0] = t.Index[0];
  r.Index[1] = r.Front ? t.Index[1] : t.Index[2]; // counter-clockwise for the edge functions
  r.Index[2] = r.Front ? t.Index[2] : t.Index[1];
  for (int k = 0; k < 3; ++k)
  {
    r.Q[k] = &screen[r.Index[k]];
  }
  r.Face = t.Face;
  return r;
}

template <typename Shader>
void Rasterizer::shadeTile(Framebuffer& fb, const std::vector<Triangle>& triangles,
  const TileBuffers& tb, const Shader& shader) const
{
  const bool bytes = !fb.Bytes.empty(), faces = !fb.Face.empty();
  // Visible fragments in batches: shade a batch, then write it.
  Fragment f[ShadeBatch];
  glm::vec3 colors[ShadeBatch];
  std::size_t pixels[ShadeBatch];
  int n = 0;
  auto flush = [&]()
  {
    detail::shadeBatch(shader, f, n, colors, 0);
    for (int j = 0; j < n; ++j)
    {
      const std::size_t pixel = pixels[j];
      const glm::vec3& c = colors[j];
      fb.Color[3 * pixel] = c.x;
      fb.Color[3 * pixel + 1] = c.y;
      fb.Color[3 * pixel + 2] = c.z; // (rasterizeTile() has written the depth)
      if (faces)
      {
        fb.Face[pixel] = f[j].Face;
      }
      if (bytes)
      {
        std::uint8_t* b = &fb.Bytes[4 * pixel];
        b[0] = phong::toByte(c.x);
        b[1] = phong::toByte(c.y);
        b[2] = phong::toByte(c.z);
        b[3] = 255; // drawn (the clear leaves 0)
      }
    }
    n = 0;
  };
  // Neighbouring pixels mostly show the same triangle: resolve it once per run of them.
  Ref last = None;
  Resolved r{};
  float invW[3] = { 0.f, 0.f, 0.f };
  for (int y = tb.MinY; y <= tb.MaxY; ++y)
  {
    for (int x = tb.MinX; x <= tb.MaxX; ++x)
    {
      const int i = (y - tb.Y0) * TileSize + (x - tb.X0);
      const Ref ref = tb.Triangle[i];
      if (ref == None)
      {
        continue; // no fragment of this draw is visible here
      }
      if (ref != last)
      {
        last = ref;
        r = this->resolve(ref, triangles);
        for (int k = 0; k < 3; ++k)
        {
          invW[k] = r.Q[k]->InvW;
        }
      }
      // Perspective-correct weights: screen-space barycentrics over w, renormalised.
      const float l0 = tb.L0[i], l1 = tb.L1[i], l2 = 1.0f - l0 - l1;
      const float w0 = l0 * invW[0], w1 = l1 * invW[1], w2 = l2 * invW[2];
      const float norm = 1.0f / (w0 + w1 + w2);
      const float p0 = w0 * norm, p1 = w1 * norm, p2 = 1.0f - p0 - p1;
      Fragment& frag = f[n];
      frag.Face = r.Face;
      frag.Front = r.Front;
      if (!r.ClippedIn)
      {
        // One index at a time: a copy of the three as wider words would read what resolve()
        // just stored as 32-bit words, which the store buffer cannot forward (a stall a pixel).
        frag.Index[0] = r.Index[0];
        frag.Index[1] = r.Index[1];
        frag.Index[2] = r.Index[2];
        frag.Weight[0] = p0;
        frag.Weight[1] = p1;
        frag.Weight[2] = p2;
      }
      else // weights of the source triangle's vertices: clip space is linear in both
      {
        const ClippedVertex* e[3];
        for (int k = 0; k < 3; ++k)
        {
          e[k] = &r.ClippedIn->Extra[r.Index[k]];
        }
        std::copy(triangles[e[0]->Source].Index, triangles[e[0]->Source].Index + 3, frag.Index);
        for (int j = 0; j < 3; ++j)
        {
          frag.Weight[j] = p0 * e[0]->Weight[j] + p1 * e[1]->Weight[j] + p2 * e[2]->Weight[j];
        }
      }
      pixels[n] = static_cast<std::size_t>(y) * fb.Width + x;
      if (++n == ShadeBatch)
      {
        flush();
      }
    }
  }
  flush();
}

} // namespace raster
} // namespace phong
