/**
 * \file Rasterizer.h
 * \brief A CPU triangle rasteriser in the spirit of tinyrenderer's our_gl, made watertight and
 *        parallel (no VTK).
 *
 * Stages, one line each in rasterizeTile():
 *   clip space → (near-plane and guard-band clipping) → NDC → window coordinates snapped to
 *   8 sub-pixel bits → edge functions with the top-left fill rule → barycentrics →
 *   perspective-correct varyings → depth test (LEQUAL) → shader → colour and depth writes.
 *
 * The screen is cut into 64×64 tiles; triangles are set up and binned in a fixed number of
 * chunks (independent of the thread count) and each tile replays its chunks in submission
 * order, so the image is bit-identical for any number of threads. Rows go bottom-up, as
 * OpenGL's framebuffer. A triangle is front-facing when counter-clockwise on screen.
 */
#pragma once

#include "PhongLighting.h" // for phong::toByte

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace phong
{
namespace raster
{

/// What is interpolated across a triangle: position and normal (for per-pixel lighting) and the
/// front/back colours (for Gouraud). Linear in clip space, so clipping can interpolate it too.
struct Varying
{
  glm::vec3 P{ 0.f }, N{ 0.f }, FrontColor{ 0.f }, BackColor{ 0.f };
};

inline Varying lerp(const Varying& a, const Varying& b, float t)
{
  return { a.P + t * (b.P - a.P), a.N + t * (b.N - a.N), a.FrontColor + t * (b.FrontColor - a.FrontColor),
    a.BackColor + t * (b.BackColor - a.BackColor) };
}

/// A vertex after the vertex stage.
struct ClipVertex
{
  glm::vec4 Clip{ 0.f }; ///< clip-space position (OpenGL convention: −w ≤ z ≤ w is visible)
  Varying V;
};

/// A triangle of vertex indices with the id the shader is told (a face id).
struct Triangle
{
  std::uint32_t Index[3];
  std::int32_t Face;
};

/// Float RGB colour and window depth, bottom row first.
struct Framebuffer
{
  int Width = 0, Height = 0;
  std::vector<float> Color;        ///< 3 floats per pixel, unclamped
  std::vector<float> Depth;        ///< window depth in [0,1]; 1 where nothing was drawn
  std::vector<std::int32_t> Face;  ///< face id of the visible fragment, −1 for background (if enabled)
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
  void clear(const glm::vec3& background);

private:
  glm::vec3 Background{ 0.f };
  bool Cleared = false; ///< the buffers hold Background outside [MinX, MaxX] × [MinY, MaxY]
};

struct Options
{
  bool CullBackFaces = false;
  bool CountHits = false; ///< also count every covered sample (watertightness tests)
  bool DepthTest = true;
};

/// Counters of the last draw, for tests and benchmarks.
struct Statistics
{
  std::size_t TrianglesIn = 0, TrianglesClipped = 0, TrianglesRasterized = 0, Fragments = 0;
};

/// The per-fragment shader: colour from the interpolated varyings, the face id and the facing.
/// (tinyrenderer's IShader::fragment, as a template parameter so the hot loop inlines it.)
///   glm::vec3 operator()(const Varying& v, std::int32_t face, bool frontFacing) const;
///   bool UsesColor() const; // whether v.FrontColor / v.BackColor are read (else not interpolated)

/// Triangle set-up and binning for one draw; rasterize() then shades every tile.
class Rasterizer
{
public:
  /// Draws the triangles into fb with `shader`; may be called several times per frame (one
  /// call per actor); depth testing spans calls.
  template <typename Shader>
  Statistics draw(Framebuffer& fb, const std::vector<ClipVertex>& vertices,
    const std::vector<Triangle>& triangles, const Shader& shader, const Options& options);

  static constexpr int TileSize = 64;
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
  /// A triangle ready for edge functions: counter-clockwise vertex indices (into the draw's
  /// vertices, or from their count on into its chunk's clipped extras) and a pixel box.
  struct Setup
  {
    std::uint32_t Index[3];
    std::int32_t Face;
    std::int16_t MinX, MinY, MaxX, MaxY;
    bool Front;
  };
  struct Chunk
  {
    std::vector<Setup> Triangles;
    std::vector<ClipVertex> Extra;                 ///< vertices made by clipping
    std::vector<Screen> ExtraScreen;               ///< and their window coordinates
    std::vector<std::vector<std::uint32_t>> Bins;  ///< per tile: indices into Triangles
    std::size_t Clipped = 0;
    int MinX = 0, MinY = 0, MaxX = -1, MaxY = -1;  ///< union of its triangles' pixel boxes
  };

private:
  void setup(const Framebuffer& fb, const std::vector<ClipVertex>& vertices,
    const std::vector<Triangle>& triangles, const Options& options);
  std::vector<Chunk> Chunks;
  std::vector<Screen> Projected; ///< window coordinates of the draw's vertices, once each
  std::vector<std::uint8_t> Flags; ///< their outcodes and NeedsClip
  int TilesX = 0, TilesY = 0;
};

} // namespace raster
} // namespace phong

#include "RasterizerTile.h" // the templated tile loop
