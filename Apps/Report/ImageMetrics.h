// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file ImageMetrics.h
 * \brief How far a rendered image is from the analytic truth (no VTK): the figures in the
 * error-against-run-time report's CSV columns
 * `rmse,max_abs,p99_abs,interior_rmse,highlight_peak_ratio,highlight_shift_px,edge_jump,edge_kink,
 * coverage_mismatch`.
 *
 * Conventions. Images are W×H, row-major, row 0 at the BOTTOM (VTK's order); pixel (i, j) is
 * element j·W + i and has its centre at window coordinates (i + 0.5, j + 0.5). Colours are in
 * display units, already clamped to [0,1] by the caller. The "intensity" of a pixel, for the
 * scalar figures (highlights, edges), is the mean of its R, G, B.
 *
 * Definitions (these are the report's):
 *
 * - Per-pixel error e = max over R, G, B of |method − truth|, over the pixels covered in BOTH
 *   images. coverage_mismatch = pixels covered in exactly one of the two; they are counted, not
 *   put in the error. rmse = sqrt(mean e²); max_abs = max e; p99_abs = the 99th percentile of e,
 *   nearest rank (the ⌈0.99·N⌉-th smallest of the N compared pixels).
 *
 * - Silhouette pixels = the truth's Contour pixels plus every pixel whose coverage, in either
 *   image, differs from that of one of its 8 neighbours (neighbours inside the image only: the
 *   image border is not a silhouette). interior_rmse = rmse over the compared pixels at Chebyshev
 *   distance >= 2 from every silhouette pixel (distance 0 or 1 is excluded): rasterisation puts
 *   its unavoidable errors on silhouettes, and this figure shows the shading error without them.
 *
 * - Highlight. lobe = compared pixels of the 8-connected region, around the truth's strongest
 *   specular pixel, of pixels whose truth Specular > 0.5 × (max Specular over the pixels covered
 *   in the truth): the strongest highlight, not the peak of another one. highlight_peak_ratio =
 * (max over the lobe of the method's intensity) / (max over the lobe of the truth's intensity);
 * highlight_shift_px = Euclidean distance in pixels between the two argmax pixels within the lobe
 * (ties: the first in row-major order, i.e. the smallest j·W + i). Both NaN, LobePixels 0, when the
 * truth has no specular (Specular empty or all 0) or the lobe is empty; the ratio is NaN when the
 * truth's lobe peak is 0. Flat and Gouraud shading lose or smear highlights that fall inside
 * triangles (ratio < 1, shift > 0); per-pixel Phong keeps them (ratio ≈ 1, shift ≈ 0).
 *
 * - Edges (Mach bands). For each edge and each sample point s = A + u(B − A), u ∈ {0.25, 0.5,
 *   0.75}: n = the unit normal of the edge (which of the two does not change the figures). On
 *   each side σ ∈ {−1, +1} take the pixels containing s + σ·1.5·n and s + σ·3.5·n; their centres'
 *   signed distances d1, d2 to the edge line (along n) and intensities I1, I2 define a line fit:
 *   the side's slope g_σ = (I2 − I1)/(d2 − d1) (a derivative along +n on both sides, since d is
 *   signed: a linear ramp across the edge has the same slope on both sides) and its value at the
 *   edge I_σ(0) = I1 − d1·g_σ. The step Δ = I_+(0) − I_−(0) and the kink κ = g_+ − g_−.
 *   A sample is used only if all four pixels are inside the image, covered in both images and
 *   not silhouette pixels; |d2 − d1| >= 1 on both sides; on each side exactly one of Left/Right
 *   is confirmed by `shows` for the first pixel (the side's triangle) and `shows` confirms it for
 *   the second pixel too; and the two sides' triangles differ (Left on one side, Right on the
 *   other). Edges with a negative or equal Left/Right, or of zero length, give no samples.
 *   Δ and κ are computed for the method image AND for the truth image at the same pixels;
 *   edge_jump = mean over the used samples of |Δ_method − Δ_truth|, edge_kink = mean of
 *   |κ_method − κ_truth|; EdgeSamples = the number used; both NaN when none.
 *   Why: flat shading has a step at every edge (large edge_jump), Gouraud and Phong are
 *   continuous (edge_jump ≈ 0); Gouraud's intensity has a gradient discontinuity across edges
 *   (Mach bands), Phong's is much smaller, so edge_kink(Gouraud) > edge_kink(Phong). Comparing
 *   with the truth at the same pixels removes the scene's own curvature and real creases.
 *
 * Every figure is finite or NaN as documented. Empty inputs (0×0 images, nothing covered, no
 * edges) give zeros and NaNs. Sizes that disagree (Rgb not 3·W·H, Covered not W·H, the two images
 * not the same W×H, a non-empty Contour or Specular not W·H) and a missing `shows` with edges to
 * measure throw std::invalid_argument.
 */
#pragma once

#include <glm/vec2.hpp>

#include <cmath>
#include <functional>
#include <vector>

namespace phong::report
{

/// A method's image or the truth's.
struct Image
{
  int Width = 0, Height = 0;
  std::vector<float> Rgb;             ///< 3 per pixel, [0,1]
  std::vector<unsigned char> Covered; ///< 1 where a surface was drawn (not background)
};

/// Extra per-pixel data the truth image has. Either vector may be empty (= none).
struct TruthInfo
{
  std::vector<unsigned char> Contour; ///< 1 on the truth's silhouettes and occlusion contours
  std::vector<double> Specular;       ///< the truth's specular term alone (mean RGB), >= 0
};

/// A mesh edge between two drawn triangles, in window coordinates.
struct ScreenEdge
{
  glm::dvec2 A, B;
  int Left = -1, Right = -1; ///< the triangle ids on either side (any order)
};

/// Whether pixel (i, j) of the method's image shows triangle `triangle` (the caller checks it
/// with a ray against the triangle and the method's depth image). Samples failing it are not
/// used.
using ShowsTriangle = std::function<bool(int triangle, int i, int j)>;

struct ErrorFigures
{
  double Rmse = 0, MaxAbs = 0, P99Abs = 0, InteriorRmse = 0;
  long CoverageMismatch = 0, ComparedPixels = 0, InteriorPixels = 0;
  double HighlightPeakRatio = NAN, HighlightShiftPx = NAN;
  long LobePixels = 0;
  double EdgeJump = NAN, EdgeKink = NAN;
  long EdgeSamples = 0;
};

/// All the figures above for one method's image against the truth's.
ErrorFigures compare(const Image& method, const Image& truth, const TruthInfo& info,
  const std::vector<ScreenEdge>& edges, const ShowsTriangle& shows);

/// The per-pixel error map (for heat maps): e as defined above per pixel, NaN where not compared
/// (not covered in both images). W·H values, row 0 at the bottom.
std::vector<float> errorMap(const Image& method, const Image& truth);

} // namespace phong::report
