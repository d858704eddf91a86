// SPDX-License-Identifier: BSD-3-Clause
// The brute-force rasteriser reference shared by TestTinyTriangles.cxx and the rasteriser
// fuzzer (Testing/Fuzz/FuzzRasterizer.cxx): triangles at exact sub-pixel positions, coverage
// of each pixel centre by exact integer edge functions under the top-left rule, and the
// LEQUAL depth test in submission order. No VTK; header-only.
#pragma once

#include "Rasterizer.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace raster_reference
{
constexpr int Sub = 256; ///< sub-pixel units per pixel (the rasteriser's 8 sub-pixel bits)

/// A triangle at exact sub-pixel positions, with a constant depth.
struct Tri
{
  long long X[3], Y[3];
  float Z;
};

/// Twice the signed area in sub-pixel units², positive when counter-clockwise (y up).
inline long long Area2(const Tri& t)
{
  return (t.X[1] - t.X[0]) * (t.Y[2] - t.Y[0]) - (t.Y[1] - t.Y[0]) * (t.X[2] - t.X[0]);
}

/// Owner of a sample exactly on edge a→b of a counter-clockwise triangle (y up): left edges
/// (going down) and top edges (horizontal, going left).
inline bool Owns(long long dx, long long dy)
{
  return dy < 0 || (dy == 0 && dx < 0);
}

/// Whether the centre of pixel (x, y) lies in t under the top-left rule.
inline bool Covers(const Tri& t, int x, int y)
{
  const long long px = static_cast<long long>(x) * Sub + Sub / 2,
                  py = static_cast<long long>(y) * Sub + Sub / 2;
  long long X[3] = { t.X[0], t.X[1], t.X[2] }, Y[3] = { t.Y[0], t.Y[1], t.Y[2] };
  const long long area = Area2(t);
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

/// What the reference finds at one pixel: covering triangles, the visible one (−1: none) and
/// its depth (2 when none).
struct Pixel
{
  int Hits = 0, Winner = -1;
  float Depth = 2.f;
};

/// The brute-force answer at pixel (x, y): every triangle in submission order, LEQUAL depth.
/// cullBack: clockwise triangles (negative area) are not drawn (Options::CullBackFaces).
inline Pixel Reference(const std::vector<Tri>& tris, int x, int y, bool cullBack = false)
{
  Pixel r;
  const long long px = static_cast<long long>(x) * Sub + Sub / 2,
                  py = static_cast<long long>(y) * Sub + Sub / 2;
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    // Cheap reject by the triangle's box before the exact test.
    const Tri& t = tris[i];
    if (px < std::min({ t.X[0], t.X[1], t.X[2] }) || px > std::max({ t.X[0], t.X[1], t.X[2] }) ||
      py < std::min({ t.Y[0], t.Y[1], t.Y[2] }) || py > std::max({ t.Y[0], t.Y[1], t.Y[2] }) ||
      (cullBack && Area2(t) < 0) || !Covers(t, x, y))
    {
      continue;
    }
    ++r.Hits;
    if (t.Z <= r.Depth) // LEQUAL, in submission order
    {
      r.Depth = t.Z;
      r.Winner = static_cast<int>(i);
    }
  }
  return r;
}

/// Reference() at every pixel of a width × height screen (row by row, bottom first), the same
/// answers in one pass per triangle over its pixel box: what a fuzzer can afford per input.
inline std::vector<Pixel> ReferenceImage(
  const std::vector<Tri>& tris, int width, int height, bool cullBack = false)
{
  std::vector<Pixel> image(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  // Floor of v / Sub for negative v too.
  auto floorDiv = [](long long v) { return v >= 0 ? v / Sub : -((-v + Sub - 1) / Sub); };
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    const Tri& t = tris[i];
    if (cullBack && Area2(t) < 0)
    {
      continue;
    }
    // Pixels whose centre x·Sub + Sub/2 lies in [min, max].
    const long long x0 =
      std::max(0LL, floorDiv(std::min({ t.X[0], t.X[1], t.X[2] }) - Sub / 2 + Sub - 1));
    const long long y0 =
      std::max(0LL, floorDiv(std::min({ t.Y[0], t.Y[1], t.Y[2] }) - Sub / 2 + Sub - 1));
    const long long x1 =
      std::min<long long>(width - 1, floorDiv(std::max({ t.X[0], t.X[1], t.X[2] }) - Sub / 2));
    const long long y1 =
      std::min<long long>(height - 1, floorDiv(std::max({ t.Y[0], t.Y[1], t.Y[2] }) - Sub / 2));
    for (long long y = y0; y <= y1; ++y)
    {
      for (long long x = x0; x <= x1; ++x)
      {
        if (!Covers(t, static_cast<int>(x), static_cast<int>(y)))
        {
          continue;
        }
        Pixel& r = image[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
          static_cast<std::size_t>(x)];
        ++r.Hits;
        if (t.Z <= r.Depth) // LEQUAL, in submission order
        {
          r.Depth = t.Z;
          r.Winner = static_cast<int>(i);
        }
      }
    }
  }
  return image;
}

/// The rasteriser's input for tris on a width × height screen: clip coordinates that project
/// exactly onto the sub-pixel positions (x / (width·256) rounds back exactly), multiplied by
/// w (a power of two keeps them exact); the window position of each vertex in pixels (for
/// PositionShader); triangle i has face id i.
struct Draw
{
  std::vector<glm::vec4> Clip;
  std::vector<glm::vec3> Position;
  std::vector<phong::raster::Triangle> Triangles;
};

inline Draw MakeDraw(const std::vector<Tri>& tris, int width, int height, float w = 1.f)
{
  Draw d;
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    const Tri& t = tris[i];
    for (int k = 0; k < 3; ++k)
    {
      const glm::vec4 c(2.f * (float(t.X[k]) / float(width * Sub)) - 1.f,
        2.f * (float(t.Y[k]) / float(height * Sub)) - 1.f, 2.f * t.Z - 1.f, 1.f);
      d.Clip.push_back(c * w);
      d.Position.emplace_back(float(t.X[k]) / Sub, float(t.Y[k]) / Sub, t.Z);
    }
    const std::uint32_t v = static_cast<std::uint32_t>(3 * i);
    d.Triangles.push_back({ { v, v + 1, v + 2 }, static_cast<std::int32_t>(i) });
  }
  return d;
}

/// Colour = the interpolated window position in pixels: x + ½ and y + ½ at a centre.
struct PositionShader
{
  const std::vector<glm::vec3>* P;
  glm::vec3 operator()(const phong::raster::Fragment& f) const
  {
    return phong::raster::interpolate(this->P->data(), f);
  }
};
} // namespace raster_reference
