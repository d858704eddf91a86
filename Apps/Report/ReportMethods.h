// SPDX-License-Identifier: BSD-3-Clause
// The methods the report compares, each rendering one tessellation level of the scene into an
// image in display units, with its cost measured the same way for all.
#pragma once

#include "ImageMetrics.h"
#include "ReportScene.h"

#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkPolyData;

namespace phong
{
namespace report
{

/// A method by its CSV name: filter_flat filter_gouraud pass_flat pass_gouraud pass_phong
/// pass_adaptive pass_adaptive_4 vtk_flat vtk_phong vtk_phong_msaa8; in the area scene each
/// also as NAME_point, lit by the rectangle's point approximation instead of the rectangle.
struct MethodSpec
{
  enum Kind
  {
    Filter, ///< vtkPhongIntensityFilter's PhongColor shown by VTK with lighting off
    Pass,   ///< vtkSoftwarePhongPass (its unclamped HDR image, clamped to [0,1])
    VTK     ///< VTK's own OpenGL2 lighting
  };
  std::string Name;
  Kind Type = Filter;
  int Shading = 0; ///< 0 flat, 1 Gouraud, 2 Phong, 3 adaptive (the pass only)
  int MultiSamples = 0;
  /// Adaptive's tolerance on |Gouraud − Phong| (vtkSoftwarePhongPass::SetAdaptiveTolerance,
  /// HDR units): 0.5/255 for pass_adaptive, 4/255 for pass_adaptive_4; 0 for other methods.
  double Tolerance = 0;
  /// Lit by ReportScene::Lights(true): the area light's point approximation (NAME_point).
  bool Point = false;
  bool NeedsVTKEquation() const { return this->Type == VTK; }
};

/// Every method, in the report's order.
const std::vector<MethodSpec>& AllMethods();
/// The area scene's methods: each of AllMethods() followed by its NAME_point twin.
const std::vector<MethodSpec>& AreaMethods();
/// AllMethods() for the default scene (and mesh files), AreaMethods() for the area scene.
const std::vector<MethodSpec>& MethodsOf(SceneKind kind);
/// "pass_phong_point" → "pass_phong"; other names unchanged.
std::string ExactName(const std::string& method);
/// The method named `name` (either list), or nullptr.
const MethodSpec* FindMethod(const std::string& name);

/// One method at one level: the image and what it cost (milliseconds).
struct MethodRun
{
  std::string Method;
  int Segments = 0;
  long Triangles = 0;
  double PreprocessMs = 0; ///< median over the timed repetitions
  double PreprocessMinMs = 0, PreprocessMaxMs = 0;
  double RenderMs = 0, RenderMinMs = 0, RenderMaxMs = 0; ///< whole Render(), median/min/max
  Image Picture;                                         ///< display units, row 0 at the bottom
  std::vector<unsigned char> Rgb8;                       ///< the image as written to PNG
  bool FromHDR = false;   ///< unclamped float source (no 8-bit quantisation)
  std::string Statistics; ///< what the filter or the pass left out (GetLastStatistics())
  /// Adaptive's split of the last frame's fragments (-1 for other methods).
  long AdaptiveGouraudPixels = -1, AdaptivePhongPixels = -1;
};

/// The renderer, windows and timing shared by all runs of one report.
class MethodRunner
{
public:
  MethodRunner(const ReportScene& scene, int width, int height, bool vtkEquation, int repetitions);
  ~MethodRunner();

  /// Renders `mesh` (the tessellation at `segments`, with exact point normals) with `method`.
  MethodRun Run(const MethodSpec& method, vtkPolyData* mesh, int segments);

  /// The pass's per-pixel Phong image of `mesh` and its window depth (row 0 at the bottom):
  /// which surface each pixel shows (the same for every method at a level, for the edge
  /// figures), and the reference of mesh-file reports (`specularOnly`: ka = kd = 0, the
  /// highlight lobe).
  struct PassImage
  {
    Image Picture;
    std::vector<float> Depth;
  };
  PassImage RenderPhong(vtkPolyData* mesh, bool specularOnly);

  /// The renderer string of VTK's OpenGL context (for the report).
  std::string RendererString();

  /// World → window (x, y in pixels, z window depth) of the report's camera.
  void Project(const double world[3], double window[3]) const;

private:
  struct Internals;
  std::unique_ptr<Internals> I;
};

} // namespace report
} // namespace phong
