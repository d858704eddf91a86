// SPDX-License-Identifier: BSD-3-Clause
// The report's scene: exact surfaces (for the ray-cast truth) and their tessellations (for the
// methods), one camera, one material, one set of lights, all derived from one description.
#pragma once

#include "AnalyticTruth.h"
#include "PhongLighting.h"
#include "ReportAreaTruth.h"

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

/// Which lights: the default scene's two, or the area scene's rectangle (ReportAreaScene.h).
enum class SceneKind
{
  Default,
  Area
};

/// The built-in scene: a unit sphere and a torus (ring 0.8, tube 0.35) tilted 60° about x,
/// side by side, lit by a warm directional key light and a cool positional fill light (Default)
/// or by one rectangle light close to both (Area).
class ReportScene
{
public:
  explicit ReportScene(SceneKind kind = SceneKind::Default);
  SceneKind Kind() const { return this->Which; }

  /// The exact surfaces, placed as the tessellations are.
  const truth::AnalyticScene& Exact() const { return this->Surfaces; }

  /// Sphere (theta 2s, phi s) and torus (2s around the ring, s around the tube), with the exact
  /// point normals a VTK source gives ("Normals"), triangles only. About 8·s² triangles.
  vtkSmartPointer<vtkPolyData> Tessellate(int segments) const;

  /// The camera framing the exact scene (fixed for every level) and the lights.
  void SetupCamera(vtkCamera* camera) const;
  /// The lights; `point`: the area scene's rectangle as its point approximation (the "_point"
  /// rows; the default scene's lights are points already and are returned as they are).
  const std::vector<vtkSmartPointer<vtkLight>>& Lights(bool point = false) const
  {
    return point && this->Which == SceneKind::Area ? this->PointLightList : this->LightList;
  }
  MaterialSpec Material() const { return MaterialSpec(); }

  /// The equation's view of it, as vtkPhongIntensityFilter and the pass resolve it.
  phong::Material<double> EquationMaterial() const;
  phong::Scene<double> EquationScene(
    vtkCamera* camera, std::vector<phong::Light<double>>& storage, bool point = false) const;
  /// The area scene's rectangle as the methods see it (vtkPhongScene::ConvertLight: world
  /// position, axes and Ip), for the truth.
  truth::RectangleLight AreaLight(vtkCamera* camera) const;
  truth::Camera TruthCamera(vtkCamera* camera, int width, int height) const;

  /// Frame a mesh of these bounds instead of the built-in surfaces (mesh-file reports).
  void FrameBounds(const double bounds[6]);

  /// One line for the report.
  std::string Describe() const;

private:
  SceneKind Which = SceneKind::Default;
  truth::AnalyticScene Surfaces;
  std::vector<vtkSmartPointer<vtkLight>> LightList, PointLightList;
  double Center[3] = { 0, 0, 0 }, Radius = 1;
};

/// A torus of nu × nv quads split into outward triangles, with exact normals; seam points
/// shared (VTK 9.2's parametric torus duplicates them, leaving non-manifold seams).
vtkSmartPointer<vtkPolyData> TessellateTorus(double R, double r, int nu, int nv);

} // namespace report
} // namespace phong
