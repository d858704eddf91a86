// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongIntensityKernel
 * @brief   vtkPhongIntensityFilter's per-element work, in slices (private to the module).
 *
 * Evaluates the equation at every element of one execution and writes PhongIntensity and
 * PhongColor. Per slice of elements (ten on inputs of more than 100000, for progress and
 * abort), the spot lights whose cone misses the slice's bounds are left out
 * (vtkPhongLightSelection): the same bits, fewer light evaluations, which it counts.
 */
#ifndef vtkPhongIntensityKernel_h
#define vtkPhongIntensityKernel_h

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

  /// I at point p with normal n (zero: ambient only); VTK mode lights back faces flipped.
  Vec3 Evaluate(const Vec3& p, Vec3 n) const;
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

  /// The counts of the last Run().
  vtkIdType Evaluations = 0, DirectionalEvaluations = 0, CulledInSlices = 0;

  /// Everything; false when aborted (self's CheckAbort) between slices.
  bool Run(vtkAlgorithm* self);

  /// NaN or Inf values written by Run() (without a light evaluated, all are the ambient term's).
  vtkIdType CountNonFinite() const;

private:
  void Write(vtkIdType t, const phong::Vec3<double>& v) const;
  void Slice(vtkIdType b, vtkIdType e);
  /// Tuples [b, e) get the ambient term.
  void Fill(vtkIdType b, vtkIdType e) const;
};

#endif
