// SPDX-License-Identifier: BSD-3-Clause
// The main job: every method over a sweep of tessellation levels, each image against the
// analytic ray-cast truth, written as report.md, report.csv, a log-log plot and the images.
#pragma once

#include "ImageMetrics.h"
#include "ReportScene.h" // SceneKind

#include <string>
#include <vector>

namespace phong
{
namespace report
{

struct Options
{
  std::vector<int> Segments{ 8, 16, 32, 64, 128, 256 };
  std::vector<std::string> Methods; ///< empty: all (less VTK's rows with Textbook)
  int Width = 800, Height = 500;
  bool Textbook = false; ///< textbook equation instead of VTK's
  int Repetitions = 5;   ///< timed frames (and preprocess runs) per row, after warm-up
  std::string Output = "out";
  std::string Mesh; ///< a mesh file: no analytic truth, decimation sweep
  /// The built-in scene's lights: Default (key + fill) or Area (one rectangle light, each
  /// method also as NAME_point under its point approximation; ReportAreaScene.h).
  SceneKind Scene = SceneKind::Default;
};

/// One CSV row: a method at a level, its cost and its error against the truth.
struct ReportRow
{
  std::string Method;
  int Segments = 0;
  long Triangles = 0;
  int Width = 0, Height = 0;
  double PreprocessMs = 0, RenderMs = 0, TotalMs = 0;
  double PreprocessMinMs = 0, PreprocessMaxMs = 0, RenderMinMs = 0, RenderMaxMs = 0;
  ErrorFigures Error;
  bool FromHDR = false;
  std::string Statistics; ///< what the method left out (filter and pass rows)
  double Tolerance = 0;   ///< adaptive's tolerance (MethodSpec::Tolerance), 0 for the others
  /// max e against the pass's per-pixel Phong image of the same level (pass_phong's image), over
  /// the pixels both cover: adaptive's guarantee, seen in the image (column max_abs_to_phong).
  double MaxAbsToPhong = NAN;
  long AdaptiveGouraudPixels = -1, AdaptivePhongPixels = -1; ///< adaptive's split, else -1
  /// The share of adaptive's fragments drawn with Gouraud's colours; NaN for other methods.
  double InterpolatedShare() const
  {
    const long all = this->AdaptiveGouraudPixels + this->AdaptivePhongPixels;
    return this->AdaptiveGouraudPixels >= 0 && all > 0
      ? static_cast<double>(this->AdaptiveGouraudPixels) / all
      : NAN;
  }
};

/// The area scene's defaults for what the command line leaves unset: levels 8 to 64 (the
/// default scene's size and repetitions). The filters' rectangle rows cost far more than point
/// lights (83 s per execution of filter_flat at 256 segments, 6 s at 64): so the run stays under
/// 3 minutes (about 1.5 on 2 cores; with the default scene's levels, 13).
Options AreaDefaults();

/// The exact CSV header.
const char* CsvHeader();

/// Parses the command line into `options`; false with a message for anything invalid.
bool ParseArguments(int argc, char* argv[], Options& options, std::string& error, bool& help);
std::string Usage();

/// Runs the report; returns 0, or 2 with one clear message on stderr (nothing half-written is
/// left: the folder's report files appear only when all are written).
int RunReport(const Options& options);

} // namespace report
} // namespace phong
