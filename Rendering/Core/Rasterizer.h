// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file Rasterizer.h
 * \brief A CPU triangle rasteriser in the spirit of tinyrenderer's our_gl, made watertight and
 *        parallel (no VTK).
 *
 * Stages: clip space → (near-plane and guard-band clipping) → NDC → window coordinates
 * snapped to 8 sub-pixel bits → per tile, rasterizeTile(): edge functions with the top-left
 * fill rule → barycentrics → depth test (LEQUAL) into a visibility buffer → shadeTile():
 * perspective-correct weights of the visible fragment → shader → colour and depth writes.
 * Deferring the shading to the visible fragment shades every pixel once, and the vertex data
 * the shader reads is its own (no varyings copied through the rasteriser).
 *
 * The screen is cut into 64×64 tiles; triangles are set up and binned in a fixed number of
 * chunks (independent of the thread count) and each tile replays its chunks in submission
 * order, so the image is bit-identical for any number of threads. Rows go bottom-up, as
 * OpenGL's framebuffer. A triangle is front-facing when counter-clockwise on screen.
 */
#pragma once

#include "PhongLighting.h" // for phong::toByte

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace phong
{
namespace raster
{

/// A triangle of vertex indices with the id the shader is told (a face id).
struct Triangle
{
  std::uint32_t Index[3];
  std::int32_t Face;
};

/// The draw's vertices as the rasteriser reads them: clip-space positions, or points with the
/// matrix that takes them to clip space (applied on the fly, so a caller whose vertices need
/// only that transform copies nothing per frame). OpenGL convention: −w ≤ z ≤ w is visible.
struct Vertices
{
  const glm::vec4* Clip = nullptr;
  const glm::vec3* Points = nullptr;
  glm::mat4 ToClip{ 1.f };
  std::size_t Count = 0;

  glm::vec4 operator[](std::size_t i) const
  {
    return this->Clip ? this->Clip[i] : this->ToClip * glm::vec4(this->Points[i], 1.f);
  }
  static Vertices FromClip(const std::vector<glm::vec4>& clip)
  {
    Vertices v;
    v.Clip = clip.data();
    v.Count = clip.size();
    return v;
  }
  static Vertices FromPoints(const glm::vec3* points, std::size_t count, const glm::mat4& toClip)
  {
    Vertices v;
    v.Points = points;
    v.ToClip = toClip;
    v.Count = count;
    return v;
  }
};

/// A visible pixel, as the shader sees it: the draw's vertices it lies between, with their
/// perspective-correct weights (summing to 1; for the part of a clipped triangle too), and the
/// triangle's face id and facing. The shader keeps its own per-vertex attributes and
/// interpolates the ones it needs (interpolate()), so the rasteriser moves only positions.
struct Fragment
{
  std::uint32_t Index[3];
  float Weight[3];
  std::int32_t Face;
  bool Front;
};

/// An attribute (float, glm vector) of the three vertices at a fragment.
template <typename A>
inline A interpolate(const A* attribute, const Fragment& f)
{
  return f.Weight[0] * attribute[f.Index[0]] + f.Weight[1] * attribute[f.Index[1]] +
    f.Weight[2] * attribute[f.Index[2]];
}

/// Float RGB colour and window depth, bottom row first.
struct Framebuffer
{
  int Width = 0, Height = 0;
  std::vector<float> Color; ///< 3 floats per pixel, unclamped
  std::vector<float> Depth; ///< window depth in [0,1]; 1 where nothing was drawn
  std::vector<std::int32_t>
    Face; ///< face id of the visible fragment, −1 for background (if enabled)
  std::vector<std::uint16_t> Hits; ///< fragments that passed coverage, when CountHits is set
  /// RGBA8 of Color as an 8-bit framebuffer holds it (phong::toByte), kept up to date by every
  /// fragment when enabled in resize(): what a display needs, without a conversion pass.
  std::vector<std::uint8_t> Bytes;
  /// Pixels any draw since the last clear() may have touched: [MinX, MaxX] × [MinY, MaxY],
  /// empty (MinX > MaxX) after a clear. Everything outside is still the background.
  int MinX = 0, MinY = 0, MaxX = -1, MaxY = -1;

  /// Which optional planes to keep besides Color and Depth.
  struct Planes
  {
    bool Hits = false;  ///< count every covered sample (watertightness tests)
    bool Bytes = false; ///< RGBA8 for display
    bool Faces = false; ///< face id per pixel
  };
  void resize(int width, int height, const Planes& planes);
  void resize(int width, int height) { this->resize(width, height, Planes{}); }
  /// Resets every pixel to `background`, depth 1, face −1. Lazily: the next draw clears each
  /// tile just before it renders it, while the tile is in cache (one pass over memory instead
  /// of two); finishClear() does the rest. Only what the last frame touched is rewritten.
  void clear(const glm::vec3& background);
  /// Completes a clear() no draw has carried out (a frame that draws nothing). Call before
  /// reading the buffers; a no-op when nothing is pending.
  void finishClear();
  /// The pending clear within [x0, x1] × [y0, y1] (the draw's tiles call this), and the
  /// bookkeeping once clearPart() has covered every pixel.
  void clearPart(int x0, int y0, int x1, int y1);
  void clearCompleted()
  {
    this->PendingX0 = this->PendingY0 = 0, this->PendingX1 = this->PendingY1 = -1;
  }
  bool clearIsPending() const { return this->PendingX0 <= this->PendingX1; }

private:
  glm::vec3 Background{ 0.f };
  /// The buffers hold Background outside [MinX, MaxX] × [MinY, MaxY] and the pending rectangle.
  bool Cleared = false;
  int PendingX0 = 0, PendingY0 = 0, PendingX1 = -1, PendingY1 = -1; ///< still to be cleared
};

struct Options
{
  bool CullBackFaces = false;
  bool CullFrontFaces = false; ///< vtkProperty::FrontfaceCulling (with both, nothing is drawn)
  bool CountHits = false;      ///< also count every covered sample (watertightness tests)
  bool DepthTest = true;
  /// Blocks of 2^BlockShift consecutive triangles the caller knows draw nothing (say, a normal
  /// cone facing away from the eye): SkipBlocks[b] != 0 skips triangles
  /// [b·2^BlockShift, (b+1)·2^BlockShift) without reading them. Optional.
  const std::uint8_t* SkipBlocks = nullptr;
  static constexpr int BlockShift = 6;
  /// With SkipBlocks: per block, the range [first, end) of the vertices its triangles use (2
  /// entries per block). Only the vertices of blocks that are drawn are then projected (a view
  /// zoomed into a part of a mesh projects that part). Optional.
  const std::uint32_t* BlockVertices = nullptr;
  /// Depth peeling: a framebuffer-sized depth per pixel; samples at or in front of it are
  /// rejected, so the draw keeps the nearest fragment behind it. Optional.
  const float* PeelDepth = nullptr;
};

/// Counters of the last draw, for tests and benchmarks.
struct Statistics
{
  std::size_t TrianglesIn = 0, TrianglesClipped = 0, TrianglesRasterized = 0, Fragments = 0;
};

/// The per-fragment shader, called once per pixel with the fragment left visible by the draw
/// (tinyrenderer's IShader::fragment, as a template parameter so the loop inlines it):
///   glm::vec3 operator()(const Fragment& f) const;
/// and optionally, to shade a batch at once (≤ ShadeBatch fragments):
///   void shade(const Fragment* f, int count, glm::vec3* colors) const;

/// One draw: set-up and binning in chunks, then per tile the visibility buffer and its shading.
/// Keeps its buffers between draws; one draw at a time.
class Rasterizer
{
public:
  /// Draws the triangles into fb with `shader`; may be called several times per frame (one
  /// call per actor); depth testing spans calls.
  template <typename Shader>
  Statistics draw(Framebuffer& fb, const Vertices& vertices, const std::vector<Triangle>& triangles,
    const Shader& shader, const Options& options);
  /// The same with clip-space positions.
  template <typename Shader>
  Statistics draw(Framebuffer& fb, const std::vector<glm::vec4>& clip,
    const std::vector<Triangle>& triangles, const Shader& shader, const Options& options)
  {
    return this->draw(fb, Vertices::FromClip(clip), triangles, shader, options);
  }

  /// Whether draws cover tiny triangles eight at a time in AVX2 lanes (chosen at run time: a
  /// processor with AVX2, unless the environment sets PHONG_NO_AVX2 or AllowAVX2(false) was
  /// called) rather than four at a time in SSE2. The image is the same bit for bit.
  static bool UsesAVX2();
  static void AllowAVX2(bool allow);

  static constexpr int TileShift = 6, TileSize = 1 << TileShift;
  static constexpr int ShadeBatch = 64; ///< fragments per shade() call
  static constexpr int SubPixelBits = 8;
  static constexpr int GuardBandPixels = 8192; ///< beyond the viewport on every side

  /// A vertex in window space: fixed-point x, y (8 sub-pixel bits), depth, 1/w. 16 bytes, so
  /// the tile loop's random vertex reads stay within a quarter cache line.
  struct Screen
  {
    std::int32_t X, Y;
    float Z, InvW;
  };
  /// Per projected vertex: the frustum planes it is outside (bits 0-5) and NeedsClip (bit 7,
  /// behind the near plane or outside the guard band).
  static constexpr std::uint8_t NeedsClip = 0x80;
  /// A vertex made by clipping: its clip position and its weights of the source triangle's
  /// three vertices (linear in clip space, so they interpolate like any attribute).
  struct ClippedVertex
  {
    glm::vec4 Clip;
    float Weight[3];
    std::uint32_t Source; ///< index of the clipped triangle in the draw's triangles
  };
  /// A binned triangle, and a visible pixel's triangle: a triangle of the draw (its index, with
  /// QuadBit when set-up found it tiny), or ClippedBit | chunk << ChunkShift | index of a
  /// triangle made by clipping in that chunk; with BackBit when it is clockwise on screen (so
  /// facing is decided once, at set-up).
  using Ref = std::uint32_t;
  static constexpr Ref ClippedBit = 0x80000000u, BackBit = 0x40000000u;
  static constexpr Ref IndexMask = BackBit - 1; ///< chunk and index of a clipped one
  /// A draw triangle whose pixel box (at most 2×2 centres) lies in one tile and whose extent
  /// is below detail::QuadExtent: the tile loop batches it without recomputing its box.
  static constexpr Ref QuadBit = 0x20000000u;
  static constexpr Ref TriangleMask = QuadBit - 1; ///< draw triangles: < 2^29
  static constexpr int ChunkShift = 24;            ///< ≤ 64 chunks
  static constexpr Ref ClippedIndexMask = (1u << ChunkShift) - 1;
  static constexpr Ref None = 0xFFFFFFFFu; ///< no triangle (no such chunk)

  struct Chunk
  {
    std::vector<Triangle> Clipped;                ///< triangles made by clipping, over Extra
    std::vector<ClippedVertex> Extra;             ///< vertices made by clipping
    std::vector<Screen> ExtraScreen;              ///< and their window coordinates
    std::vector<std::vector<Ref>> Bins;           ///< per tile, in submission order
    std::size_t Binned = 0, ClippedSources = 0;   ///< triangles binned; triangles clipped
    int MinX = 0, MinY = 0, MaxX = -1, MaxY = -1; ///< union of its triangles' pixel boxes
  };

  /// A triangle as the edge functions see it: window-space vertices counter-clockwise, the
  /// vertex indices behind them (the draw's, or its chunk's Extra when clipped), face, facing.
  struct Resolved
  {
    const Screen* Q[3];
    std::uint32_t Index[3];
    const Chunk* ClippedIn; ///< the chunk of a clipped triangle, else nullptr
    std::int32_t Face;
    bool Front;
  };

  /// One tile's visibility buffer for one draw: for each pixel the visible fragment's triangle
  /// and screen-space barycentrics (its depth is in the framebuffer already). Rasterising into
  /// it first and shading afterwards shades each pixel once, from L1/L2-resident buffers.
  struct TileBuffers
  {
    int X0 = 0, Y0 = 0;                           ///< the tile's first pixel
    int MinX = 0, MinY = 0, MaxX = -1, MaxY = -1; ///< pixels that may hold a fragment
    std::vector<float> L0, L1;                    ///< TileSize² each, row by row
    std::vector<Ref> Triangle;
  };

private:
  void setup(const Framebuffer& fb, const Vertices& vertices,
    const std::vector<Triangle>& triangles, const Options& options);
  /// The triangle `ref` names, counter-clockwise.
  Resolved resolve(Ref ref, const std::vector<Triangle>& triangles) const;
  /// Coverage and depth of one tile into tb; returns the fragments that passed the depth test.
  std::size_t rasterizeTile(Framebuffer& fb, const std::vector<Triangle>& triangles, int tile,
    TileBuffers& tb, const Options& options) const;
  /// Shades the visible fragments of tb and writes them into fb.
  template <typename Shader>
  void shadeTile(Framebuffer& fb, const std::vector<Triangle>& triangles, const TileBuffers& tb,
    const Shader& shader) const;

  std::vector<Chunk> Chunks;
  tbb::enumerable_thread_specific<TileBuffers> Scratch; ///< one visibility buffer per thread
  std::vector<Screen> Projected;   ///< window coordinates of the draw's vertices, once each
  std::vector<std::uint8_t> Flags; ///< their outcodes and NeedsClip
  /// Pieces [first, end) of the vertices to project (all, or those of the drawn blocks).
  std::vector<std::pair<std::size_t, std::size_t>> Pieces;
  void planProjection(const Vertices& vertices, std::size_t triangles, const Options& options);
  int TilesX = 0, TilesY = 0;
};

} // namespace raster
} // namespace phong

#include "RasterizerTile.h" // the templated tile loop
