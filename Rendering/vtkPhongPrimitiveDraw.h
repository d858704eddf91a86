// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongPrimitiveDraw.h
 * \brief Lines and points of the software pass, drawn as the screen-space pixels and quads
 *        OpenGL's rasterisation rules describe, through the same rasteriser and fragment shader.
 *
 * Private to PhongShading::Rendering (not installed). What VTK's OpenGL2 draws as GL_LINES
 * and GL_POINTS (vertex and line cells; the faces in the wireframe and points
 * representations) becomes, per frame, triangles:
 * - a segment of width 1 (any width below 1.5: OpenGL rounds non-antialiased widths, at least
 *   1) gives exactly the pixels of the diamond-exit rule (section 14.5.1 of the 4.6 spec, as
 *   Mesa draws it): those whose diamond |x − xc| + |y − yc| < 1/2 the segment leaves, so
 *   one per column (x-major) and not the one whose diamond holds the end; ends and lines on
 *   diamond boundaries settled as the spec's perturbation of the ends by −(ε, ε²) settles
 *   them. Decided exactly in integers on the rasteriser's 1/256-px grid (the ends snapped as
 *   its vertices are) and drawn, when it covers exactly those pixels (or all but the first,
 *   then drawn alone), as the width-1 quad through the snapped ends, its corners on the grid
 *   (the rasteriser's fill rule settles centres on its long edges as the spec does, with a
 *   horizontal quad one sub-pixel step down); else as one rectangle per run of pixels in a row
 *   (column, y-major), its edges between pixel centres;
 * - a wider segment is the parallelogram of OpenGL's non-antialiased wide-line rule
 *   (section 14.5.2.2): the segment displaced by ±w/2 pixels along the minor axis (y for an
 *   x-major line), ends perpendicular to the major axis, two triangles; its pixels are those
 *   whose centres it covers, with the rasteriser's top-left rule. Mesa draws VTK's wide lines
 *   by the same rule;
 * - attributes (depth, colour, normal) vary along the major axis only, as Mesa interpolates
 *   lines: each pixel gets the segment's values at its centre's major-axis coordinate
 *   (perspective-correct; beyond an end, by up to half a pixel, extrapolated unless the depth
 *   would leave the depth range, then the end's);
 * - a point of size s is the s × s square centred on it (OpenGL's non-antialiased points);
 * - segments are clipped to the near plane first (in clip space, attributes with them), width-1
 *   ones to the rasteriser's guard band too;
 * - depth: as projected, plus VTK's coincident-topology offset units/65000 when the mapper
 *   resolves by polygon offset (or the surface is drawn with edges): lines −4, points −8 by
 *   default (vtkMapper's parameters), so they win against coincident faces as in VTK.
 * Shading is VTK's: lit per fragment (PHONG's path, interpolated normal) only where VTK
 * lights them (faces drawn as lines always; lines and points only with point normals and
 * non-flat interpolation), else the unlit colour ka·Ca + kd·Cd (scalar colours replacing Ca
 * and Cd). Wireframe faces without normals take VTK's line normal: perpendicular to the line,
 * as aligned with the view direction as it can be.
 */
#ifndef vtkPhongPrimitiveDraw_h
#define vtkPhongPrimitiveDraw_h

#include "vtkPhongActorDraw.h"

#include <cstdint>
#include <vector>

namespace phong
{
namespace pass
{
/// One set of segments or points of one draw.
struct PrimitiveDraw
{
  enum Kind
  {
    SEGMENTS,
    POINTS
  };
  enum NormalSource
  {
    NO_NORMALS,    ///< unlit
    POINT_NORMALS, ///< the mesh's point normals, interpolated
    VIEW_FACING,   ///< VTK's wireframe normal (faces drawn as lines, no normals)
    CELL_NORMALS   ///< faces drawn as lines with cell normals: each edge its face's
  };
  const MeshCache& Mesh;
  const Transforms& T;
  const ScalarColors& Colors;
  DrawBuffers& In;
  Kind What = SEGMENTS;
  NormalSource Normals = NO_NORMALS;
  const std::uint32_t* Ids = nullptr; ///< 2 per segment or 1 per point (mesh point ids)
  std::size_t Count = 0;              ///< segments or points
  /// Input cell of primitive i, for cell colours: CellIds[i], or CellOf[FaceIds[i]] (edges of
  /// faces), or none.
  const vtkIdType* CellIds = nullptr;
  const std::int32_t* FaceIds = nullptr;
  float Size = 1.f;        ///< line width or point size, pixels
  float DepthOffset = 0.f; ///< added to window depth (VTK's polygon offset units / 65000)
  int Width = 1, Height = 1;
  glm::dmat3 ViewRotation{ 1.0 }; ///< world → view (VIEW_FACING normals)
  bool AlphaPass = false; ///< also each corner's colour opacity (Out.Alpha), for translucency

  /// Fills In.Out (clip, corner points, normals, colours) and In.Triangles: two triangles per
  /// point, wide segment, width-1 segment's quad or run of pixels, for what survives near-plane
  /// clipping.
  void Build();
  std::size_t Vertices() const { return this->In.Out.Clip.size(); }
};

} // namespace pass
} // namespace phong

#endif
