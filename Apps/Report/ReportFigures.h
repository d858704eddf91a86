// SPDX-License-Identifier: BSD-3-Clause
// Figures of the error-against-run-time report, drawn offscreen with VTK into PNG files: a
// log-log chart, per-pixel error heat maps and side-by-side image panels.
//
// Every function makes and destroys its own window (the side-by-side figure needs none), checks
// that the PNG can be written before drawing, and returns false with a message on failure.
#pragma once

#include <functional>
#include <string>
#include <vector>

class vtkRenderWindow;

namespace phong
{
namespace report
{

/// One method's points. Points with X <= 0, Y <= 0 or NaN are skipped (log axes).
struct Curve
{
  std::string Name;                ///< legend entry (a method name)
  std::vector<double> X, Y;        ///< same length
  std::vector<std::string> Labels; ///< one per point or none, drawn next to it (e.g. "8", "16")
};

/// Log-log chart (vtkChartXY in a vtkContextView): one polyline with markers per curve in
/// distinct colours and marker shapes, a legend right of the plot, every point labelled with its
/// text in its curve's colour (placed to avoid markers, lines and other labels), axis titles and
/// a title on white. False when the path is not writable or no point is drawable.
bool writeLogLogPlot(const std::vector<Curve>& curves, const std::string& title,
  const std::string& xTitle, const std::string& yTitle, const std::string& pngPath, int width,
  int height, std::string& error);

/// Heat map of a per-pixel error: `width`×`height` floats, row 0 at the bottom, NaN = not
/// compared (neutral grey). Colours run from 0 to `maxValue` (viridis); larger values take the
/// top colour, which the legend marks "≥". The image keeps its size (1 image pixel = 1 screen
/// pixel), with a title line above and a colour legend (vtkScalarBarActor) to the right whose
/// title is "error" followed by ` (unit)` when `unit` is given, e.g. "1/255".
bool writeHeatmap(const std::vector<float>& error, int width, int height, double maxValue,
  const std::string& title, const std::string& pngPath, std::string& error_,
  const std::string& unit = std::string());

/// An RGB8 image (row 0 at the bottom) and the label drawn above it.
struct Panel
{
  std::string Label;
  int Width = 0, Height = 0;
  std::vector<unsigned char> Rgb; ///< Width * Height * 3 bytes
};

/// Panels side by side on white, top-aligned, each with its label (FreeType text) centred above
/// it: "truth | flat | Gouraud | Phong | VTK". With `crop` = {x0, y0, w, h} (panel pixels, y0
/// from the bottom row) every panel shows only that rectangle, clipped to the panel, enlarged
/// `zoom` times by pixel replication so facets and bands stay visible. Needs no render window.
bool writeSideBySide(const std::vector<Panel>& panels, const std::string& pngPath,
  std::string& error, const int* crop = nullptr, int zoom = 1);

/// Called on every window these functions create, before its first render, e.g. with
/// vtkPhongOffscreenWindows::UseSharedDisplay; returning false fails the figure. Without one
/// (the default) the windows share one X connection, opened once for the process: on Xvfb +
/// Mesa a fresh connection after a destroyed GLX window sometimes fails, and VTK aborts.
using WindowPreparer = std::function<bool(vtkRenderWindow*)>;
void setWindowPreparer(WindowPreparer prepare);

}
}
