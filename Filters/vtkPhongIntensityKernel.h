// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongIntensityKernel
 * @brief   vtkPhongIntensityFilter's per-element work, in slices (private to the module).
 *
 * Evaluates the equation at every element of one execution and writes PhongIntensity and
 * PhongColor. Per slice of elements (ten on inputs of more than 100000, for progress and
 * abort), the spot lights whose cone misses the slice's bounds are left out
 * (vtkPhongLightSelection): the same bits, fewer light evaluations, which it counts.
 *
 * Shaped lights (spheres, rectangles: LightShapes.h) are kept apart from the point lights, so a
 * scene without one runs the point equation's loop as it always did. Where there are some, each
 * element adds, per shaped light, kd·Cd·Diffuse + ks·Cs·Specular of phong::shapeTerms(), or of
 * the point approximation phong::shapePointFactors() where the bound phong::shapePointBound() at
 * the element (its normal, reach 0) gives max(Ip)·(kd·max(Cd)·B.Diffuse + ks·max(Cs)·B.Specular)
 * ≤ LightShapeTolerance (≤ 0: never); it counts both. Elements go in blocks of 64: where the
 * bound over the block's bounding sphere and the cone of its normals already holds (far from a
 * small source), its elements skip their own bound. The VTK-compatible equation treats shapes
 * as shadeVTK() does its point lights: the normal flipped towards the eye on back faces, no Ia,
 * Phong's lobe whatever the model, against the per-point eye vector; VTK's floor of 1e-5 on R·V
 * is left out (it would add at most ks·Cs·1e-5^n times the source's unweighted irradiance).
 * Shaped lights have no cone: no slice ever leaves one out.
 */
#ifndef vtkPhongIntensityKernel_h
#define vtkPhongIntensityKernel_h

#include "LightShapes.h" // for phong::ShapeOptions
#include "PhongLighting.h"
#include "vtkPhongLightSelection.h"
#include "vtkType.h"

class vtkAlgorithm;

/// Everything the per-element kernel reads: built once per execution.
struct vtkPhongShadingSetup
{
  using Vec3 = phong::Vec3<double>;
  phong::Material<double> Material;
  vtkPhongLightSelection::Lights Lights;
  phong::Scene<double> Scene; ///< Scene.Lights is set on the copy each slice shades with
  bool VTKCompatible = false;
  bool ParallelProjection = false;
  Vec3 Ambient{ 0 }; ///< what an element without a normal (or without lights) gets

  /// The shaped lights (positional, no cone), apart from Lights (the point ones).
  vtkPhongLightSelection::Lights ShapedLights;
  /// The point path's tolerance (per channel, intensity units; ≤ 0: always the exact shape).
  double LightShapeTolerance = 0;
  phong::ShapeOptions<double> ShapeOptions;

  /// What Evaluate() did with the shaped lights at one element.
  struct ShapeTally
  {
    vtkIdType PointPath = 0, Exact = 0, Failed = 0;
  };

  /// I at point p with normal n (zero: ambient only); VTK mode lights back faces flipped. The
  /// point lights only: the loop of scenes without shaped lights.
  Vec3 Evaluate(const Vec3& p, Vec3 n) const;
  /// Evaluate() with the shaped lights too, counted in `tally`. `region` (or nullptr): per
  /// shaped light, whether RegionTakesPointPath() holds for a region holding p.
  Vec3 EvaluateWithShapes(const Vec3& p, Vec3 n, ShapeTally& tally, const char* region) const;
  /// Per shaped light, whether the point path is within the tolerance at every element [b, e)
  /// of positions P and normals N: the bound over their bounding sphere and the cone of their
  /// normals (shapePointBoundCone). Then no element of the block needs a bound of its own.
  void RegionTakesPointPath(
    const double* P, const double* N, vtkIdType b, vtkIdType e, char* region) const;

private:
  Vec3 Facing(const Vec3& p, const Vec3& n) const;
  /// Σ over the shaped lights of kd·Cd·diffuse + ks·Cs·specular at p, unit normal n (facing).
  Vec3 Shapes(const Vec3& p, const Vec3& n, ShapeTally& tally, const char* region) const;
  /// The point path, by the bound within `reach` of p for the normals within `halfAngle` of n
  /// (nullptr: any normal); one element: reach 0, its normal, half-angle 0.
  bool TakesPointPath(const phong::Light<double>& light, const Vec3& p, double reach, const Vec3* n,
    double halfAngle, phong::SpecularModel model, bool specular) const;
};

class vtkPhongIntensityKernel
{
public:
  const vtkPhongShadingSetup* Setup = nullptr;
  const double* P = nullptr; ///< positions of the elements (unread when no light is left)
  const double* N = nullptr; ///< their normals (likewise)
  vtkIdType First = 0;       ///< unshaded tuples before the elements (ambient)
  vtkIdType Count = 0;       ///< elements
  double* I = nullptr;       ///< First + Count RGB intensities
  unsigned char* C = nullptr;
  bool CullSlices = false; ///< leave out, per slice, the spot lights that miss it

  /// The counts of the last Run(); shaped-light evaluations by the point path and exactly, and
  /// those whose shape could not be evaluated (non-finite, contributing nothing).
  vtkIdType Evaluations = 0, DirectionalEvaluations = 0, CulledInSlices = 0;
  vtkIdType PointPathEvaluations = 0, ExactShapeEvaluations = 0, FailedShapeEvaluations = 0;

  /// Everything; false when aborted (self's CheckAbort) between slices.
  bool Run(vtkAlgorithm* self);

  /// NaN or Inf values written by Run() (without a light evaluated, all are the ambient term's).
  vtkIdType CountNonFinite() const;

private:
  void Write(vtkIdType t, const phong::Vec3<double>& v) const;
  void Slice(vtkIdType b, vtkIdType e);
  void ShapedSlice(const vtkPhongShadingSetup& local, vtkIdType b, vtkIdType e);
  /// Tuples [b, e) get the ambient term.
  void Fill(vtkIdType b, vtkIdType e) const;
};

#endif
