// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSurfaceSetup.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"

namespace phong
{
namespace pass
{
SurfaceChoice ChooseSurface(vtkProperty* property, vtkPolyData* pd, ScalarColors& colors,
  const vtkPhongSoftwareRenderer::Settings& settings)
{
  SurfaceChoice c;
  c.Mode = ShadingOf(property, settings);
  if (c.Mode == ADAPTIVE && (colors.Any() || !(settings.AdaptiveTolerance > 0)))
  {
    // Scalar colours (Phong interpolates them and lights per pixel) and a zero tolerance:
    // per pixel everywhere, PHONG's image bit for bit.
    c.Mode = PHONG;
    c.FromAdaptive = true;
  }
  // EdgeVisibility: VTK 9.2 mixes the edges into the surface per fragment
  // (vtkPhongSurfaceEdges.h), so per pixel, on widened corner triangles; flat then lights with
  // each triangle's plane, as VTK's flat shading does.
  c.Edges = property->GetEdgeVisibility() != 0;
  const bool flatEdges = c.Edges && c.Mode == FLAT;
  c.Mode = c.Edges ? PHONG : c.Mode;
  // VTK's flat shading interpolates point colours per fragment (only the normal is the
  // face's): per pixel with face normals, as Phong without point normals draws.
  const bool flatNormalsOnly =
    flatEdges || (c.Mode == FLAT && settings.VTKCompatible && colors.Any() && colors.CellFlag == 0);
  c.Mode = flatNormalsOnly ? PHONG : c.Mode;
  c.PointNormals = c.Mode != FLAT && !flatNormalsOnly ? pd->GetPointData()->GetNormals() : nullptr;
  // Shared vertices when every attribute is per point (flat shading reads none: its colours are
  // per face; Phong without point normals reads its triangles' own normals); else one vertex
  // per triangle corner.
  c.OwnPlanes = c.Mode == PHONG && !c.PointNormals;
  c.Shared = !c.Edges &&
    (c.Mode == FLAT ||
      ((c.PointNormals || c.OwnPlanes) && (!colors.Any() || colors.CellFlag == 0)));
  colors.PerPixel = c.Mode == PHONG; // texture colours: looked up per pixel, else per vertex
  return c;
}

ActorLighting LightingOf(vtkProperty* property, vtkProperty* backProperty, bool scalarColors,
  const phong::Scene<float>& scene, const ShapeLights* shapes, bool twoSided, bool vtkCompatible)
{
  ActorLighting lighting;
  lighting.Front = MaterialOf(property);
  lighting.Back = backProperty ? MaterialOf(backProperty) : lighting.Front;
  lighting.Scene = &scene;
  lighting.Shapes = shapes && !shapes->Empty() ? shapes : nullptr;
  // No light switched on: VTK's light complexity 0, the unlit colour (ka·Ca + kd·Cd).
  lighting.Lighting = property->GetLighting() && (scene.NumberOfLights > 0 || lighting.Shapes);
  lighting.VTKCompatible = vtkCompatible;
  lighting.TwoSided = twoSided;
  lighting.ScalarColors = scalarColors;
  if (scalarColors && vtkCompatible)
  {
    lighting.Back = lighting.Front; // VTK 9.2's shader ignores the back property with scalars
  }
  lighting.Prepare();
  return lighting;
}
} // namespace pass
} // namespace phong
