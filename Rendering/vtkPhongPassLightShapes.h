// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongPassLightShapes.h
 * \brief The software pass's shaped lights (sphere, rectangle: LightShapes.h): the frame's list,
 *        their terms at a lit point, and where each is drawn exact or as a point light.
 *
 * Private to PhongShading::Rendering (not installed). A frame's switched-on lights whose
 * vtkPhongLightShape can be used are taken out of the point lights' scene (the phong::Scene the
 * point equation evaluates) into ShapeLights; ActorLighting::Evaluate adds their terms,
 * kd·Cd·Σ Ip·Diffuse + ks·Cs·Σ Ip·Specular, to the point equation's colour (ambient and point
 * lights as before: a frame without shaped lights takes exactly the paths it took before). A light
 * whose shape cannot be used (on a directional light, r ≤ 0, u ∥ v) is drawn as the point or
 * directional light VTK draws, with an error naming it (Errors()).
 *
 * Each term is either the shape's integrals (phong::shapeFactors in double, to Tolerance
 * relative: within 3e-6 of the long-double reference at TestPassLightShapes' pixel centres, the
 * float rounding of the fragments' points; in float the core's own target is 1.2e-4, above the
 * 1e-4 the pass is held to, and no faster: BenchLightShapes, the quadrature dominates) or its point
 * approximation (phong::shapePointFactors), taken where a bound of |shape − point| keeps the
 * error within the pass's AdaptiveTolerance shared among the shaped lights (n lights:
 * tolerance/n each, so the image stays within the tolerance of the exact one):
 * - per block side (PHONG and ADAPTIVE, vtkPhongBlockLights.h), LightShapeBound.h over the
 *   block's bounding ball and normal cone (every view): the approximation then joins the block's
 *   scene as the point light of attenuation (0, 0, 1) it is, a rectangle's as a spot giving its
 *   emitter cosine (FoldedCone; VTKCompatible: VTK's floor of R·V at 1e-5 adds at most
 *   1e-5^n/d²; both counted in the bound), and lights that provably add nothing to the block
 *   (LightCulling.h) are left out; where the block's bound fails, each fragment decides;
 * - per evaluation (those fragments, GOURAUD's vertices, FLAT's faces, lines and points), at the
 *   point with its normal and view: LightShapeBound.h, and for Phong's lobe LobeAside() (the
 *   lobe's largest value on the source's directions: far from the highlight the specular term is
 *   negligible either way). Where both terms are within the share, the point approximation;
 *   where only the specular one is, the diffuse term exact (a closed form, ~1 µs) and the
 *   specular the point's (the exact specular term is a quadrature: 2 to 15 µs); else exact.
 * With the textbook equation the lobe is the scene's (Phong or Blinn); with VTKCompatible it is
 * Phong's, without VTK's floor (VTK's own OpenGL sees point lights: it draws no shape).
 * Evaluations are counted by path (Evaluations()).
 */
#ifndef vtkPhongPassLightShapes_h
#define vtkPhongPassLightShapes_h

#include "LightShapeBound.h"
#include "LightShapes.h"
#include "PhongLighting.h"

#include <glm/vec3.hpp>
#include <tbb/enumerable_thread_specific.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkLight;

namespace phong
{
namespace pass
{

/// How one block side's fragments get the frame's shaped lights. Bit i of each mask is shaped
/// light i, of the first ShapeLights::MaxPerBlock (the others are decided per evaluation); a
/// light in none of the masks adds nothing to the block (left out).
struct ShapePaths
{
  std::uint32_t Exact = 0;  ///< the shape's integrals, at every fragment
  std::uint32_t Folded = 0; ///< the point approximation, a point (or spot) light of the scene
  /// Decided per fragment, at its point with its normal and view (ShapeLights::Terms()): where
  /// the block's bound does not hold (a block across a terminator or a highlight, say).
  std::uint32_t Decide = 0;
  /// One fragment's evaluations on the block's paths (Decide's are counted by Terms()), and the
  /// shapes Terms() evaluates.
  std::uint16_t PointCount = 0, ExactCount = 0, Evaluated = 0;

  void Count();
  bool Reaches() const { return (this->Exact | this->Folded | this->Decide) != 0; }
};

/// What the choice of path reads of a side's material: kd·max(Cd) (scalar colours, at most 1:
/// kd), ks·max(Cs), the shininess, and whether the specular term is computed at all.
struct ShapeWeights
{
  double Diffuse = 0, Specular = 0, Shininess = 1;
  bool HasSpecular = false;
};
ShapeWeights WeightsOf(const phong::Material<float>& m, bool scalarColors);

/// Where a block side's fragments can be, in the lighting frame: within Radius of Centre, with
/// normals within HalfAngle of Axis (Bounded false: any unit normal).
struct ShapeRegion
{
  glm::dvec3 Centre{ 0.0 };
  double Radius = 0;
  bool Bounded = false;
  glm::dvec3 Axis{ 0.0, 0.0, 1.0 };
  double HalfAngle = 0;
};

/// One shaped light of the frame.
struct ShapedLight
{
  phong::Light<double> Light;  ///< the lighting frame: Position relative to the frame's origin
  phong::Light<float> Culling; ///< the same in float with its shape (LightCulling reads it)
  /// Its point approximation as the point equation's light (ShapeLights::FoldedCone): attenuation
  /// (0, 0, 1); a sphere's no cone, a rectangle's the emitter cosine as a spot of exponent 1.
  phong::Light<float> AsPoint;
  double MaxIp = 0; ///< the largest channel of Ip
  double Reach = 0; ///< its points' largest distance from Position
};

class ShapeLights
{
public:
  /// Block sides keep the paths of this many shaped lights (masks of 32 bits).
  static constexpr std::size_t MaxPerBlock = 32;
  /// The exact path's targets: the quadrature's (relative), the rounding Arvo's closed form may
  /// carry (relative), and the core's bounded-absolute path, a specular factor within
  /// AbsoluteTolerance·Le·Ω (Ω the source's solid angle: 1e-7 of a full highlight, far below a
  /// float image's step; measured ~1e-9 of the factor). The core's defaults (1e-10, 1e-13, off)
  /// cost 3 to 30 times as much for digits a float image does not hold (BenchLightShapes). A
  /// sphere takes the bounded path only without the leave-out (AdaptiveTolerance ≤ 0): the
  /// evaluations the leave-out leaves exact are near the highlight, where it was 1.6 times
  /// slower than the relative one (BenchLightShapes' near sphere: 12 s against 7.5 s of core
  /// time), while over every fragment it is 5 times faster.
  static constexpr double Tolerance = 1e-6, ClosedFormTolerance = 1e-7, AbsoluteTolerance = 1e-7;
  /// A rectangle's point light: a spot along its normal of this half-angle (degrees) and
  /// exponent 1 lights with the emitter cosine max(n_e·(p − c)/|p − c|, 0) wherever the cosine
  /// exceeds cos(FoldedCone) (1.7e-6; spotFactor() in float), and not below it: the bound counts
  /// that as cos(FoldedCone)·Ip/d² more.
  static constexpr float FoldedCone = 89.9999f;

  ShapeLights();
  ShapeLights(const ShapeLights&) = delete;
  ShapeLights& operator=(const ShapeLights&) = delete;

  /// A new frame: no light, counts zero. `tolerance` ≤ 0: always exact.
  void Begin(double tolerance, bool vtkCompatible, phong::SpecularModel model,
    const phong::Vec3<float>& eye);
  /// Takes `light` (light `index` of the renderer; `converted` by vtkPhongScene::ConvertLight)
  /// when it has a usable shape, relative to `origin`; false for a point light and for a shape
  /// that cannot be used (the light is then drawn as VTK draws it, and Errors() says so).
  bool Add(
    vtkLight* light, int index, const phong::Light<double>& converted, const glm::dvec3& origin);

  bool Empty() const { return this->List.empty(); }
  std::size_t Size() const { return this->List.size(); }
  const std::vector<ShapedLight>& Lights() const { return this->List; }
  /// The shapes that cannot be used, and what shaped lights do not use (attenuation, cones), each
  /// "light i: ..." joined by "; " (empty when none).
  const std::string& Errors() const { return this->ErrorText; }
  const std::string& Ignored() const { return this->IgnoredText; }

  /// The shaped lights' terms at p (lighting frame) with unit normal n (flipped already for a
  /// back side), lit with material m (scalar colour in): kd·Cd·Σ Ip·D + ks·Cs·Σ Ip·S. `paths`:
  /// the block side's; null: each light decided here, at p with n, and counted.
  phong::Vec3<float> Terms(const phong::Material<float>& m, const phong::Vec3<float>& p,
    const phong::Vec3<float>& n, const ShapePaths* paths) const;

  /// A block's paths for each side (0 front, 1 back), shaped lights with bit i of culled[side]
  /// left out.
  void DecideBlock(const ShapeRegion region[2], const ShapeWeights weights[2],
    const std::uint32_t culled[2], ShapePaths paths[2]) const;

  /// Adds evaluations to this thread's counts: by the point path, exact, and of the exact ones
  /// those whose specular term took the point path.
  void Count(std::size_t point, std::size_t exact, std::size_t specularPoint = 0) const
  {
    std::array<std::size_t, 3>& c = this->Counts.local();
    c[0] += point;
    c[1] += exact;
    c[2] += specularPoint;
  }
  /// This frame's evaluations so far: by the point path, exact (the diffuse term at least), and
  /// of those, the ones whose specular term took the point path.
  std::array<std::size_t, 3> Evaluations() const;

private:
  enum class Evaluation
  {
    Point,         ///< both terms the point light's
    SpecularPoint, ///< the diffuse term exact, the specular term the point light's
    Exact
  };
  Evaluation Choose(const ShapedLight& s, const glm::dvec3& p, const glm::dvec3& n,
    const glm::dvec3& v, const ShapeWeights& w, bool blinnBounded) const;
  static double LobeAside(const ShapedLight& s, const glm::dvec3& p, const glm::dvec3& n,
    const glm::dvec3& v, double shininess);

  /// Whether light s may be evaluated as its point light over the ball (p, reach) and the
  /// normals within halfAngle of *axis (null: every normal), for weights w; `folded`: as a point
  /// light of the scene (VTKCompatible: with VTK's floor of R·V); `viewChecked`: N·V ≥ 0 is
  /// known (Blinn's lobe is bounded only then; a block's fragments are not known to be).
  bool PointWithin(const ShapedLight& s, const glm::dvec3& p, double reach, const glm::dvec3* axis,
    double halfAngle, const ShapeWeights& w, bool folded, bool viewChecked) const;

  std::vector<ShapedLight> List;
  std::string ErrorText, IgnoredText;
  double Total = 0;    ///< the pass's AdaptiveTolerance
  double PerLight = 0; ///< the part of it each light's point path may use
  bool VTKCompatible = true;
  phong::SpecularModel Model = phong::SpecularModel::Phong;
  glm::dvec3 Eye{ 0.0 };
  phong::ShapeOptions<double> Options;
  using CountsPerThread = tbb::enumerable_thread_specific<std::array<std::size_t, 3>,
    tbb::cache_aligned_allocator<std::array<std::size_t, 3>>, tbb::ets_key_per_instance>;
  mutable CountsPerThread Counts;
};

} // namespace pass
} // namespace phong

#endif
