/**
 * \file vtkPhongPrimitiveDraw.h
 * \brief Lines and points of the software pass, drawn as the screen-space quads OpenGL's
 *        rasterisation rules describe, through the same rasteriser and fragment shader.
 *
 * Private to PhongShading::Rendering (not installed). What VTK's OpenGL2 draws as GL_LINES
 * and GL_POINTS (vertex and line cells; the faces in the wireframe and points
 * representations) becomes, per frame, two triangles per segment or point:
 * - a segment of width w is the parallelogram of OpenGL's non-antialiased wide-line rule
 *   (section 14.5.2.2 of the 4.6 spec): the segment displaced by ±w/2 pixels along the minor
 *   axis (y for an x-major line), ends perpendicular to the major axis. Its pixels are those
 *   whose centres it covers, with the rasteriser's top-left rule: for w = 1 exactly one pixel
 *   per column (x-major) between the ends, the documented stand-in for the diamond-exit rule
 *   (which differs at most in the end pixels). Mesa draws VTK's wide lines by the same rule;
 * - a point of size s is the s × s square centred on it (OpenGL's non-antialiased points);
 * - segments are clipped to the near plane first (in clip space, attributes with them);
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
  /// segment or point that survives near-plane clipping.
  void Build();
  std::size_t Vertices() const { return this->In.Out.Clip.size(); }
};

} // namespace pass
} // namespace phong

#endif
