// SPDX-License-Identifier: BSD-3-Clause
// What the report's figures share: output checks, offscreen windows, PNG writing and text
// metrics (internal to ReportPlot.cxx and ReportFigures.cxx).
#pragma once

#include "ReportFigures.h"

#include "vtkVector.h"

#include <string>

class vtkImageData;
class vtkRenderWindow;
class vtkTextProperty;

namespace phong
{
namespace report
{
namespace figures
{
/// Sets `error` and returns false.
bool Fail(std::string& error, const std::string& message);
/// Fails before any rendering when the PNG cannot be written.
bool CheckWritable(const std::string& path, std::string& error);
bool WriteImage(vtkImageData* image, const std::string& path, std::string& error);
/// Offscreen, `width` × `height`, no multisampling, through the process's window preparer.
bool PrepareWindow(vtkRenderWindow* window, int width, int height, std::string& error);
bool RenderToPng(vtkRenderWindow* window, const std::string& path, std::string& error);
/// Up to three significant digits: tick and legend labels.
std::string Number(double v);
void StyleText(vtkTextProperty* text, int size, bool bold = false);
/// Pixel size of `text` (0 × 0 without a FreeType text renderer).
vtkVector2i TextSize(vtkTextProperty* property, const std::string& text);
} // namespace figures
} // namespace report
} // namespace phong
