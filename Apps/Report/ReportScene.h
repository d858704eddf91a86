// SPDX-License-Identifier: BSD-3-Clause
// The report's scene: exact surfaces (for the ray-cast truth) and their tessellations (for the
// methods), one camera, one material, one set of lights, all derived from one description.
#pragma once

#include "AnalyticTruth.h"
#include "PhongLighting.h"

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkCamera;
class vtkLight;
class vtkPolyData;

namespace phong
{
namespace report
{

/// The material every method uses (vtkProperty / vtkPhongIntensityFilter coefficients).
struct MaterialSpec
{
  double Ambient = 0.1, Diffuse = 0.6, Specular = 0.3, SpecularPower = 32;
};

/// The built-in scene: a unit sphere and a torus (ring 0.8, tube 0.35) tilted 60° about x,
/// side by side, lit by a warm directional key light and a cool positional fill light.
class ReportScene
{
public:
  ReportScene();

  /// The exact surfaces, placed as the tessellations are.
  const truth::AnalyticScene& Exact() const { return this->Surfaces; }

  /// Sphere (theta 2s, phi s) and torus (2s around the ring, s around the tube), with the exact
  /// point normals a VTK source gives ("Normals"), triangles only. About 8·s² triangles.
  vtkSmartPointer<vtkPolyData> Tessellate(int segments) const;

  /// The camera framing the exact scene (fixed for every level) and the lights.
  void SetupCamera(vtkCamera* camera) const;
  const std::vector<vtkSmartPointer<vtkLight>>& Lights() const { return this->LightList; }
  MaterialSpec Material() const { return MaterialSpec(); }

  /// The equation's view of it, as vtkPhongIntensityFilter and the pass resolve it.
  phong::Material<double> EquationMaterial() const;
  phong::Scene<double> EquationScene(
    vtkCamera* camera, std::vector<phong::Light<double>>& storage) const;
  truth::Camera TruthCamera(vtkCamera* camera, int width, int height) const;

  /// Frame a mesh of these bounds instead of the built-in surfaces (mesh-file reports).
  void FrameBounds(const double bounds[6]);

  /// One line for the report.
  std::string Describe() const;

private:
  truth::AnalyticScene Surfaces;
  std::vector<vtkSmartPointer<vtkLight>> LightList;
  double Center[3] = { 0, 0, 0 }, Radius = 1;
};

/// A torus of nu × nv quads split into outward triangles, with exact normals; seam points
/// shared (VTK 9.2's parametric torus duplicates them, leaving non-manifold seams).
vtkSmartPointer<vtkPolyData> TessellateTorus(double R, double r, int nu, int nv);

} // namespace report
} // namespace phong
