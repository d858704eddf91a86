// SPDX-License-Identifier: BSD-3-Clause
// The report's files: report.csv, report.md (with a reading of the measured numbers), and PNGs.
#pragma once

#include "PhongReport.h"

#include <string>
#include <vector>

namespace phong
{
namespace report
{

/// What the markdown says about the run besides the rows.
struct ReportContext
{
  std::string Scene;          ///< one paragraph
  std::string Truth;          ///< what the reference is
  std::string Shapes;         ///< the area scene: what NAME and NAME_point rows are (else empty)
  std::string Machine;        ///< cores, CPU, OpenGL renderer, VTK version
  std::string Equation;       ///< which equation, and why VTK rows are (not) there
  std::string LevelsMeaning;  ///< what `segments` counts
  bool PercentLevels = false; ///< a mesh file's levels: % of its triangles kept
  int Repetitions = 0;
  double TruthMs = 0, WallSeconds = 0;
  std::vector<std::string> Figures; ///< (relative path) images to inline, in order
  std::vector<std::string> FigureCaptions;
};

/// A level in prose and figures: "16 segments", or with a mesh file (`percent`) "25% of
/// triangles".
std::string LevelName(int level, bool percent);
/// A method's name for a legend: with adaptive's tolerance, "pass_adaptive_4 (4/255)".
std::string MethodLabel(const std::string& method, double tolerance);

bool WriteCsv(const std::vector<ReportRow>& rows, const std::string& path, std::string& error);
bool WriteMarkdown(const std::vector<ReportRow>& rows, const ReportContext& context,
  const std::string& path, std::string& error);

/// The automatic reading of the rows: cheapest method per error target, coarse Phong against
/// fine Gouraud at equal time, VTK's distance from the truth, Gouraud's lost highlight, where
/// adaptive lands between Gouraud and Phong at each tolerance. `percent`: levels as LevelName.
std::vector<std::string> ReadNumbers(const std::vector<ReportRow>& rows, bool percent);
/// One line per filter or pass row saying what it left out (at every level, or the finest).
std::vector<std::string> LeftOut(const std::vector<ReportRow>& rows, bool everyLevel, bool percent);

/// RGB8 (row 0 at the bottom) to PNG.
bool WritePng(const std::vector<unsigned char>& rgb, int width, int height, const std::string& path,
  std::string& error);

} // namespace report
} // namespace phong
