// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongSurfaceSetup.h
 * \brief How the software pass draws one actor's faces: its lighting and its shading path.
 *
 * Private to PhongShading::Rendering (not installed). The choices VTK 9.2's OpenGL2 mapper
 * makes, made once per draw before any per-vertex work: the materials (VTK ignores the back
 * property with scalar colours), lit or not (no light on, or Lighting off: the unlit colour),
 * and the shading path: VTK's per-fragment "Gouraud", flat shading with point colours or with
 * edges per fragment on each triangle's plane, EdgeVisibility per pixel on corner triangles,
 * shared vertices where every attribute is per point.
 */
#ifndef vtkPhongSurfaceSetup_h
#define vtkPhongSurfaceSetup_h

#include "vtkPhongActorDraw.h"

class vtkDataArray;
class vtkPolyData;
class vtkProperty;

namespace phong
{
namespace pass
{
/// The shading path of one actor's faces.
struct SurfaceChoice
{
  int Mode = PHONG;                     ///< FLAT, GOURAUD, PHONG or ADAPTIVE
  vtkDataArray* PointNormals = nullptr; ///< the normals the mode interpolates, if any
  bool Shared = false;       ///< one vertex per point (every attribute per point), else per corner
  bool OwnPlanes = false;    ///< per pixel without point normals: each triangle's plane
  bool Edges = false;        ///< EdgeVisibility: widened corner triangles (vtkPhongSurfaceEdges)
  bool FromAdaptive = false; ///< ADAPTIVE asked for, PHONG given (scalar colours, tolerance 0)
};

/// The path for `property`'s faces of `pd` with `colors` (sets colors.PerPixel).
SurfaceChoice ChooseSurface(vtkProperty* property, vtkPolyData* pd, ScalarColors& colors,
  const vtkPhongSoftwareRenderer::Settings& settings);

/// The lighting of an actor: front and back materials, lit or unlit, the frame's scene and its
/// shaped lights (null or empty: none).
ActorLighting LightingOf(vtkProperty* property, vtkProperty* backProperty, bool scalarColors,
  const phong::Scene<float>& scene, const ShapeLights* shapes, bool twoSided, bool vtkCompatible);
} // namespace pass
} // namespace phong

#endif
