// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongAdaptiveRefinement.h
 * \brief ADAPTIVE below the triangle: a triangle the bound rejects is split into sub-triangles
 *        decided on their own (private to PhongShading::Rendering).
 *
 * A rejected triangle is split at its edges' midpoints into four, in its barycentric
 * coordinates, recursively while a part still covers enough pixels to pay for its decision
 * (docs/adaptive-shading.md, "Below the triangle"). A part within the tolerance is drawn by
 * interpolating the colours Phong's own per-pixel function gives at its three corners (the
 * interpolant of g over the part, so the bound of vtkPhongAdaptiveBound.h applies to the part
 * as to a triangle); the others per pixel. Rasterisation is untouched: a fragment keeps its
 * triangle and its perspective-correct weights, and finds its part by descending the tree.
 *
 * The tree of a triangle is four entries per node, each a leaf (the part is interpolated: its
 * corners' colours), a per-pixel part, or a node one level down. Trees are built in parallel, one
 * arena per thread.
 */
#ifndef vtkPhongAdaptiveRefinement_h
#define vtkPhongAdaptiveRefinement_h

#include "Rasterizer.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phong
{
namespace pass
{
/// The state of a triangle in ADAPTIVE (DrawBuffers::TriangleOK).
enum AdaptiveState : std::uint8_t
{
  AdaptivePerPixel = 0,
  AdaptiveInterpolated = 1, ///< the whole triangle, with its vertices' Gouraud colours
  AdaptiveNotDrawn = 2,     ///< in a skipped block, or a culled back face
  AdaptiveRefined = 3       ///< parts decided on their own (AdaptiveRefinement)
};

struct AdaptiveRefinement
{
  using Vec3 = glm::vec3;
  static constexpr std::uint32_t KindShift = 30, IndexMask = (1u << KindShift) - 1;
  enum Kind : std::uint32_t
  {
    PerPixel = 0,
    Leaf = 1, ///< index: the part's first corner colour in Colors
    Node = 2  ///< index: the node's first entry / 4
  };
  static std::uint32_t Entry(Kind k, std::size_t index)
  {
    return (std::uint32_t(k) << KindShift) | std::uint32_t(index);
  }

  struct Arena
  {
    std::vector<std::uint32_t> Entries; ///< 4 per node: corner 0, 1, 2, then the middle part
    std::vector<Vec3> Colors; ///< per leaf: 3 front colours, then 3 back ones if Sides = 2
  };
  std::vector<Arena> Arenas;
  std::vector<std::uint32_t> Root;    ///< per refined triangle: its root node
  std::vector<std::uint16_t> ArenaOf; ///< per refined triangle: the arena holding its tree
  int Sides = 1;                      ///< 2 when back faces can be drawn (leaves hold both)

  /// The part's corners as barycentric points of the triangle: corner k of child c of the part
  /// with corners b (see Descend for the matching weights).
  static void Child(const glm::dvec3 b[3], int c, glm::dvec3 out[3])
  {
    const glm::dvec3 m01 = 0.5 * (b[0] + b[1]), m12 = 0.5 * (b[1] + b[2]),
                     m20 = 0.5 * (b[2] + b[0]);
    const glm::dvec3 corners[4][3] = { { b[0], m01, m20 }, { m01, b[1], m12 }, { m20, m12, b[2] },
      { m12, m20, m01 } };
    for (int k = 0; k < 3; ++k)
    {
      out[k] = corners[c][k];
    }
  }

  /// The child of a part holding the point with weights w (the part's), and w made the child's.
  static int Descend(float w[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      if (w[k] >= 0.5f)
      {
        for (int j = 0; j < 3; ++j)
        {
          w[j] = j == k ? 2.f * w[j] - 1.f : 2.f * w[j];
        }
        return k;
      }
    }
    for (int j = 0; j < 3; ++j)
    {
      w[j] = 1.f - 2.f * w[j];
    }
    return 3;
  }

  /// The colour of fragment f of refined triangle t (tri: its vertices in the tree's order),
  /// when its part is interpolated; false when the part is drawn per pixel.
  bool Color(std::size_t t, const raster::Fragment& f, const raster::Triangle& tri, Vec3& out) const
  {
    // The rasteriser swaps a back face's last two vertices (counter-clockwise edges).
    const bool swapped = f.Index[1] != tri.Index[1];
    float w[3] = { f.Weight[0], swapped ? f.Weight[2] : f.Weight[1],
      swapped ? f.Weight[1] : f.Weight[2] };
    const Arena& a = this->Arenas[this->ArenaOf[t]];
    std::uint32_t node = this->Root[t];
    for (;;)
    {
      const std::uint32_t e = a.Entries[4 * std::size_t(node) + Descend(w)];
      const std::uint32_t kind = e >> KindShift, index = e & IndexMask;
      if (kind == Node)
      {
        node = index;
        continue;
      }
      if (kind == PerPixel)
      {
        return false;
      }
      const Vec3* c = &a.Colors[index + (!f.Front && this->Sides == 2 ? 3 : 0)];
      out = w[0] * c[0] + w[1] * c[1] + w[2] * c[2];
      return true;
    }
  }
};

} // namespace pass
} // namespace phong

#endif
