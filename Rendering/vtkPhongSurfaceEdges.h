// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongSurfaceEdges.h
 * \brief vtkProperty's EdgeVisibility on a surface, as VTK 9.2's OpenGL2 mapper draws it.
 *
 * Private to PhongShading::Rendering (not installed). VTK 9.2 draws "surface with edges" in one
 * pass (vtkPolyDataEdgesGS.glsl, vtkOpenGLPolyDataMapper::ReplaceShaderEdges): a geometry shader
 * moves each triangle's vertices 0.5·w/vpDims along the outward bisector of their edges' unit
 * normals (w: the line width, at least 1.1), which widens the triangle by about a quarter of w,
 * and hands the fragment shader each edge's equation in window pixels, measured on the
 * triangle as it was; an edge that is a diagonal of a triangulated polygon (not one of its own
 * edges, VTK's fan: the first and last triangles' outer edges, every triangle's middle one)
 * gets the offset w and does not draw. The fragment shader mixes by
 * emix = clamp(0.5 + 0.5·w − min_i edist_i, 0, 1): ambientColor → edgeColor, diffuseColor → 0;
 * specular stays. Here the widening is applied to the corners' clip positions, and emix from the
 * fragment's window position (its weights over the widened corners).
 *
 * Not emulated: the discard of fragments beyond a diagonal by more than half a pixel (such a
 * pixel of the widened triangle keeps its own shading, continuous with the neighbour's over the
 * same polygon), VTK's edge flags array, and RenderLinesAsTubes' fake tube normals.
 */
#ifndef vtkPhongSurfaceEdges_h
#define vtkPhongSurfaceEdges_h

#include "Rasterizer.h" // for Fragment, Triangle

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace phong
{
namespace pass
{
struct SurfaceEdges
{
  /// 3 per triangle: the edge from corner i to i + 1 as (inward unit normal in window pixels,
  /// offset w for a diagonal else 0, −distance of the line from the window origin).
  std::vector<glm::vec4> Equations;
  const glm::vec4* Clip = nullptr; ///< the corners' widened clip positions
  float Width = 1.1f, W = 1, H = 1;
  glm::vec3 Color{ 0.f };

  /// Widens the corner triangles (corner k of triangle t at clip[3t + k]) of a draw whose
  /// triangle t came from face faceOf[t] by VTK's fan, in a width × height viewport.
  void Widen(std::vector<glm::vec4>& clip, const std::vector<std::int32_t>& faceOf, int width,
    int height, double lineWidth, const glm::vec3& color);

  /// emix at a fragment of triangle `t` (the fragment's Face).
  float Mix(const raster::Fragment& f) const;
};
} // namespace pass
} // namespace phong

#endif
