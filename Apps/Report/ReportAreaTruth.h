// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file ReportAreaTruth.h
 * \brief The truth of the report's area scene (`phongshade --scene area`): the exact sphere and
 *        torus ray-cast as AnalyticTruth.h does, lit by a rectangle light whose diffuse and
 *        specular integrals are computed by adaptive quadrature in long double over the
 *        emitting surface: no closed form, nothing shared with the methods' evaluator
 *        (Filters/Core/LightShapes.h). No VTK.
 *
 * The model is issue 25's (docs/distributed-lights.md): radiance Le = Ip / A, A = 4|u × v|,
 * one-sided towards u × v, no occlusion; per unit Ip
 *
 *   D = (1/A) ∫ max(N·ω, 0) cosθ_e / |y − p|² dA,
 *   S = (1/A) ∫ [N·ω > 0] max(ω·R_V, 0)^n cosθ_e / |y − p|² dA,
 *
 * ω = (y − p)/|y − p|, θ_e the emitter's angle, R_V = 2(N·V)N − V (Phong's R_ω·V = ω·R_V), and the
 * pixel's colour is the ambient term of the run's equation plus kd·Cd·Ip·D + ks·Cs·Ip·S (both
 * equations agree on a shaped light's terms here: VTK's 1e-5 floor on R·V adds 1e-160 at n = 32).
 *
 * The quadrature: in the rectangle's parameters y = c + σu + τv (c the centre relative to p),
 * dω = h/|y|³ dA with h the point's height above the plane; for each σ the τ-interval where
 * N·y ≥ 0, split where ω·R_V = 0 and where ω·R_V peaks along the line, so every piece is smooth
 * and the lobe cannot hide between nodes; σ is split where those lines meet the edges τ = ±1 or
 * each other, and where the lobe's axis meets the plane. Both levels are global adaptive
 * Gauss–Kronrod (7, 15) in long double, D and S together: an interval is split until the sum of
 * |K15 − G7| (pessimistic: K15's own error is far smaller) is below Tolerance × (|D| + |S|). A
 * point within 2% of the smaller edge from the plane (where h/|y|³ peaks) is handed to the
 * independent reference (Testing/Cxx/LightShapesReference.h, ref::rectangle, 1e-14). The stated
 * error compares, on a sample of pixels, with that reference and with a 1000× tighter tolerance.
 */
#pragma once

#include "AnalyticTruth.h"

#include <glm/vec3.hpp>

namespace phong
{
namespace truth
{

/// A rectangle (parallelogram) light: centre Position, half-edges U and V (corners
/// Position ± U ± V), emitting towards U × V; Color = Ip per channel.
struct RectangleLight
{
  glm::dvec3 Position{ 0 }, U{ 0.5, 0, 0 }, V{ 0, 0.5, 0 }, Color{ 1 };
};

/// The two integrals per unit Ip at one point, and what they cost.
struct AreaIntegrals
{
  long double Diffuse = 0, Specular = 0;
  long Evaluations = 0;   ///< integrand evaluations (the truth's own quadrature only)
  bool Reference = false; ///< computed by ref::rectangle (near the plane)
};

/// D and S (Phong lobe, shininess n) at point p, unit normal n, unit view vector v, to relative
/// tolerance `tolerance` of D + S.
AreaIntegrals rectangleIntegrals(const RectangleLight& light, const glm::dvec3& p,
  const glm::dvec3& n, const glm::dvec3& v, double shininess, long double tolerance);

/// The same by the independent reference (ref::rectangle, its tolerance 1e-14).
AreaIntegrals referenceIntegrals(const RectangleLight& light, const glm::dvec3& p,
  const glm::dvec3& n, const glm::dvec3& v, double shininess);

/// The pixel colour (unclamped) from the integrals: ambient + Ip·(kd·Cd·D + ks·Cs·S).
glm::dvec3 areaColor(const RectangleLight& light, const Material<double>& material,
  const glm::dvec3& ambient, const AreaIntegrals& a);

struct AreaTruthOptions
{
  long double Tolerance = 1e-9L; ///< relative, of D + S per pixel
  int Samples = 400;             ///< pixels of the error estimate
};

/// What the truth's error is, measured on a sample of covered pixels (Samples − 8 evenly spaced
/// in the image's order, and the 8 with the brightest highlight): the largest difference, in
/// display units (max over R, G, B, unclamped), from ref::rectangle (1e-14), and from the truth
/// itself at Tolerance / 1000.
struct AreaTruthError
{
  long double Tolerance = 0;
  int Samples = 0;
  double MaxToReference = 0, MaxToTighter = 0;
  double MeanEvaluations = 0; ///< per pixel, over the whole image
  long ReferencePixels = 0;   ///< pixels near the light's plane, given to ref::rectangle
  double SampleMs = 0;        ///< what the estimate cost
};

/// renderTruth()'s geometry and ambient (the scene `ambient` with no lights, in the run's
/// equation), plus the rectangle light's integrals at every covered pixel, rows in parallel
/// (oneTBB). Specular = the mean over RGB of ks·Cs·Ip·S. `error` (optional) gets the estimate.
TruthImage renderAreaTruth(const AnalyticScene& scene, const Camera& camera,
  const Material<double>& material, const Scene<double>& ambient, const RectangleLight& light,
  bool vtkCompatible, const AreaTruthOptions& options, AreaTruthError* error = nullptr);

} // namespace truth
} // namespace phong
