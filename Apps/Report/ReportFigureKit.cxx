// SPDX-License-Identifier: BSD-3-Clause
#include "ReportFigureKit.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkStdString.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

namespace phong
{
namespace report
{
namespace
{
WindowPreparer Prepare; // see setWindowPreparer

/// Without a preparer, every window of the process shares one X connection: on Xvfb + Mesa a
/// fresh connection after a destroyed GLX window sometimes fails, and VTK aborts. It belongs to
/// a window that is never rendered nor deleted (it must outlive them all); GetScreenSize() makes
/// it connect. Off X the generic display id stays null and each window opens its own.
void ShareDisplay(vtkRenderWindow* window)
{
  static vtkRenderWindow* const keeper = []
  {
    vtkRenderWindow* w = vtkRenderWindow::New();
    w->SetOffScreenRendering(1);
    w->GetScreenSize();
    return w;
  }();
  if (void* display = keeper->GetGenericDisplayId())
  {
    window->SetDisplayId(display);
  }
}
}

void setWindowPreparer(WindowPreparer prepare)
{
  Prepare = std::move(prepare);
}

namespace figures
{
namespace fs = std::filesystem;

bool Fail(std::string& error, const std::string& message)
{
  error = message;
  return false;
}

bool CheckWritable(const std::string& path, std::string& error)
{
  const fs::path file(path);
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  if (path.empty() || !fs::is_directory(folder, ec))
  {
    return Fail(error, path.empty() ? "no output path" : "no such folder: " + folder.string());
  }
  // Permission bits do not tell (root, ACLs, read-only mounts): open the file itself. That
  // fails for a folder too.
  const bool existed = fs::exists(file, ec);
  if (!std::ofstream(file, std::ios::binary | std::ios::app))
  {
    return Fail(error, "cannot write " + path);
  }
  if (!existed)
  {
    fs::remove(file, ec);
  }
  return true;
}

bool WriteImage(vtkImageData* image, const std::string& path, std::string& error)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->SetCompressionLevel(1); // twice as fast as the default 5, files about 1/3 larger
  writer->Write();
  return writer->GetErrorCode() == 0 || Fail(error, "could not write " + path);
}

bool PrepareWindow(vtkRenderWindow* window, int width, int height, std::string& error)
{
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  // VTK's default of 8 samples costs ~150 ms per window on llvmpipe, and the chart's text then
  // picks up fringes of its neighbours; lines and text are smooth without.
  window->SetMultiSamples(0);
  if (!Prepare)
  {
    ShareDisplay(window);
  }
  return !Prepare || Prepare(window) || Fail(error, "could not prepare an offscreen window");
}

bool RenderToPng(vtkRenderWindow* window, const std::string& path, std::string& error)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff(); // offscreen: the frame is in the back buffer
  grab->ShouldRerenderOff();
  grab->Update();
  return WriteImage(grab->GetOutput(), path, error);
}

/// Up to three significant digits: tick and legend labels.
std::string Number(double v)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

void StyleText(vtkTextProperty* text, int size, bool bold)
{
  text->SetFontFamilyToArial();
  text->SetFontSize(size);
  text->SetBold(bold);
  text->SetItalic(false);
  text->SetShadow(false);
  text->SetColor(0.1, 0.1, 0.1);
}

/// Pixel size of `text` (0 × 0 without a FreeType text renderer).
vtkVector2i TextSize(vtkTextProperty* property, const std::string& text)
{
  int box[4] = { 0, -1, 0, -1 };
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!text.empty() && renderer)
  {
    renderer->GetBoundingBox(property, text, box, 72);
  }
  return vtkVector2i(box[1] - box[0] + 1, box[3] - box[2] + 1);
}
} // namespace figures
} // namespace report
} // namespace phong
