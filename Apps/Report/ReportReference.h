// SPDX-License-Identifier: BSD-3-Clause
// What every row of the report is compared with: the analytic truth of the built-in scene
// (AnalyticTruth.h; the area scene's by ReportAreaTruth.h) or, for a mesh file, the pass's
// per-pixel Phong of the full mesh.
#pragma once

#include "ImageMetrics.h"
#include "PhongReport.h"
#include "ReportAreaTruth.h"

#include <vector>

class vtkPolyData;

namespace phong
{
namespace report
{
class MethodRunner;
class ReportScene;

struct Reference
{
  Image Picture;
  TruthInfo Info;
  std::vector<unsigned char> Rgb8;
  double Ms = 0;
  bool Area = false; ///< the area scene's truth: AreaError is its estimate
  truth::AreaTruthError AreaError;
};

/// An image in display units as 8-bit RGB.
std::vector<unsigned char> ToBytes(const Image& im);

/// The exact sphere and torus ray-cast and lit by the scene's lights (the area scene's
/// rectangle integrated by ReportAreaTruth, its error estimated).
Reference AnalyticReference(const ReportScene& scene, const Options& o);

/// No exact surface: the pass's per-pixel Phong of the full mesh, its specular-only render for
/// the lobe, and contours where the drawn depth jumps.
Reference MeshReference(MethodRunner& runner, vtkPolyData* full, const Options& o);

/// The truth's paragraph in report.md and its one line on the terminal.
std::string DescribeTruth(const Reference& ref, const Options& o);
std::string TruthLine(const Reference& ref);

} // namespace report
} // namespace phong
