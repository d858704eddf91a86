// SPDX-License-Identifier: BSD-3-Clause
// The report's heat maps and side-by-side panels (ReportFigures.h).
#include "ReportFigureKit.h"

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkImageMapper.h"
#include "vtkNew.h"
#include "vtkRect.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
#include "vtkVector.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace phong
{
namespace report
{
using namespace figures;
// ---------------------------------------------------------------------------------------------
// Heat map

namespace
{
/// Viridis (matplotlib, CC0) at 17 of its 256 samples: t, r, g, b.
const double Viridis[17][4] = { { 0.0000, 0.267004, 0.004874, 0.329415 },
  { 0.0627, 0.282327, 0.094955, 0.417331 }, { 0.1255, 0.278826, 0.175490, 0.483397 },
  { 0.1882, 0.258965, 0.251537, 0.524736 }, { 0.2510, 0.229739, 0.322361, 0.545706 },
  { 0.3137, 0.199430, 0.387607, 0.554642 }, { 0.3765, 0.172719, 0.448791, 0.557885 },
  { 0.4392, 0.149039, 0.508051, 0.557250 }, { 0.5020, 0.127568, 0.566949, 0.550556 },
  { 0.5647, 0.120638, 0.625828, 0.533488 }, { 0.6275, 0.157851, 0.683765, 0.501686 },
  { 0.6902, 0.246070, 0.738910, 0.452024 }, { 0.7529, 0.369214, 0.788888, 0.382914 },
  { 0.8157, 0.515992, 0.831158, 0.294279 }, { 0.8784, 0.678489, 0.863742, 0.189503 },
  { 0.9412, 0.845561, 0.887322, 0.099702 }, { 1.0000, 0.993248, 0.906157, 0.143936 } };
const double Grey = 0.62; // not compared: no viridis colour is this neutral

/// Viridis over [0, maxValue], clamped (larger values take the top colour), NaN grey, and the
/// legend's annotations: five values, the top one "≥ max".
vtkSmartPointer<vtkColorTransferFunction> ViridisColors(double maxValue)
{
  auto colors = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (const auto& p : Viridis)
  {
    colors->AddRGBPoint(p[0] * maxValue, p[1], p[2], p[3]);
  }
  colors->SetNanColor(Grey, Grey, Grey);
  colors->ClampingOn();
  for (int i = 0; i <= 4; ++i)
  {
    colors->SetAnnotation(
      vtkVariant(maxValue * i / 4), (i == 4 ? "≥ " : "") + Number(maxValue * i / 4));
  }
  return colors;
}

/// The error as RGB8 through a 256-entry table (far quicker than a lookup per pixel).
vtkSmartPointer<vtkImageData> ColourImage(const std::vector<float>& values, int width, int height,
  double maxValue, vtkColorTransferFunction* colors)
{
  const unsigned char* table = colors->GetTable(0.0, maxValue, 256); // RGB
  const unsigned char grey[3] = { static_cast<unsigned char>(Grey * 255 + 0.5),
    static_cast<unsigned char>(Grey * 255 + 0.5), static_cast<unsigned char>(Grey * 255 + 0.5) };
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  for (size_t i = 0; i < values.size(); ++i, out += 3)
  {
    const double t = std::min(std::max(values[i] * 255.0 / maxValue, 0.0), 255.0);
    const unsigned char* rgb = std::isnan(values[i]) ? grey : table + 3 * static_cast<int>(t + 0.5);
    std::copy(rgb, rgb + 3, out);
  }
  return image;
}

/// Vertical colour legend. The bar fills its frame (bar ratio 1) and, with the text position
/// "precede", the annotations and the NaN swatch's sit right of the bar, away from the image;
/// the title ends at the bar's right edge.
vtkSmartPointer<vtkScalarBarActor> ColourLegend(
  vtkColorTransferFunction* colors, const std::string& title, bool showNan)
{
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(colors);
  bar->SetTitle(title.c_str());
  bar->SetOrientationToVertical();
  bar->SetTextPositionToPrecedeScalarBar();
  bar->SetBarRatio(1.0);
  bar->SetDrawTickLabels(false); // the annotations carry the numbers, with the "≥"
  bar->SetDrawAnnotations(true);
  bar->SetFixedAnnotationLeaderLineColor(true);
  bar->SetDrawNanAnnotation(showNan);
  bar->SetNanAnnotation("not compared");
  bar->SetMaximumNumberOfColors(256);
  bar->SetUnconstrainedFontSize(true);
  bar->SetAnnotationTextScaling(false);
  bar->SetVerticalTitleSeparation(6);
  StyleText(bar->GetTitleTextProperty(), 15, true);
  StyleText(bar->GetAnnotationTextProperty(), 14);
  return bar;
}

/// Puts `bar`'s frame on the pixel box (x, y, w, h) of a window of `window` pixels.
void PlaceLegend(vtkScalarBarActor* bar, int x, int y, int w, int h, const int window[2])
{
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(double(x) / window[0], double(y) / window[1]);
  bar->SetWidth(double(w) / window[0]);
  bar->SetHeight(double(h) / window[1]);
}
}

bool writeHeatmap(const std::vector<float>& error, int width, int height, double maxValue,
  const std::string& title, const std::string& pngPath, std::string& error_,
  const std::string& unit)
{
  if (width <= 0 || height <= 0 || error.size() != static_cast<size_t>(width) * height)
  {
    return Fail(error_,
      "heat map: " + std::to_string(error.size()) + " values for " + std::to_string(width) + "x" +
        std::to_string(height) + " pixels");
  }
  if (!(maxValue > 0) || !std::isfinite(maxValue))
  {
    return Fail(error_, "heat map: maxValue must be positive, not " + std::to_string(maxValue));
  }
  auto colors = ViridisColors(maxValue);
  const bool hasNan =
    std::any_of(error.begin(), error.end(), [](float v) { return std::isnan(v); });
  auto legend = ColourLegend(colors, unit.empty() ? "error" : "error (" + unit + ")", hasNan);
  vtkNew<vtkTextActor> heading;
  heading->SetInput(title.c_str());
  StyleText(heading->GetTextProperty(), 18, true);
  heading->GetTextProperty()->SetVerticalJustificationToTop();

  // Pixels: the image unscaled at (margin, margin), top-aligned under the title line; the bar
  // far enough right for its title to clear the image, at least `minBody` tall so that small
  // images still get a readable scale; the annotations right of the bar.
  vtkTextProperty* notes = legend->GetAnnotationTextProperty();
  const int margin = 10, titleBand = 34, barWidth = 30, minBody = 260;
  const int titleWidth = TextSize(legend->GetTitleTextProperty(), legend->GetTitle())[0];
  const int notesWidth = 24 +
    std::max(TextSize(notes, "≥ " + Number(maxValue))[0],
      hasNan ? TextSize(notes, legend->GetNanAnnotation())[0] : 0);
  const int barX = margin + width + std::max(16, 16 + titleWidth - barWidth);
  const int body = std::max(height, minBody), legendHeight = std::min(body, 420);
  const int headingWidth = TextSize(heading->GetTextProperty(), title)[0];
  const int window[2] = { std::max(barX + barWidth + notesWidth, margin + headingWidth) + margin,
    body + titleBand + 2 * margin };
  PlaceLegend(legend, barX, margin + body - legendHeight, barWidth, legendHeight, window);
  heading->SetPosition(margin, window[1] - margin);

  vtkNew<vtkRenderWindow> renderWindow;
  if (!CheckWritable(pngPath, error_) || !PrepareWindow(renderWindow, window[0], window[1], error_))
  {
    return false;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  renderWindow->AddRenderer(renderer);
  vtkNew<vtkImageMapper> mapper; // draws image pixels 1:1 at the actor's pixel position
  mapper->SetInputData(ColourImage(error, width, height, maxValue, colors));
  mapper->SetColorWindow(255);
  mapper->SetColorLevel(127.5);
  vtkNew<vtkActor2D> picture;
  picture->SetMapper(mapper);
  picture->SetPosition(margin, margin + body - height);
  renderer->AddActor2D(picture);
  renderer->AddActor2D(heading);
  renderer->AddActor2D(legend);
  return RenderToPng(renderWindow, pngPath, error_);
}

// ---------------------------------------------------------------------------------------------
// Side by side

namespace
{
/// Blends `text`, rendered by FreeType, into the RGB8 `canvas` with its anchor at (x, y).
bool DrawText(
  vtkImageData* canvas, vtkTextProperty* property, const std::string& text, int x, int y)
{
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  vtkNew<vtkImageData> glyphs; // RGBA, its extent relative to the anchor
  int dims[2], e[6], size[3];
  if (!renderer || !renderer->RenderString(property, text, glyphs, dims, 72))
  {
    return false;
  }
  glyphs->GetExtent(e);
  canvas->GetDimensions(size);
  for (int j = std::max(e[2], -y); j <= std::min(e[3], size[1] - 1 - y); ++j)
  {
    for (int i = std::max(e[0], -x); i <= std::min(e[1], size[0] - 1 - x); ++i)
    {
      const auto* src = static_cast<unsigned char*>(glyphs->GetScalarPointer(i, j, 0));
      auto* dst = static_cast<unsigned char*>(canvas->GetScalarPointer(x + i, y + j, 0));
      for (int k = 0; k < 3; ++k)
      {
        dst[k] =
          static_cast<unsigned char>((dst[k] * (255 - src[3]) + src[k] * src[3] + 127) / 255);
      }
    }
  }
  return true;
}

/// Copies `r` of the panel, each pixel as a zoom × zoom block, with its top-left at (x, top).
void Blit(vtkImageData* canvas, const Panel& p, const vtkRecti& r, int zoom, int x, int top)
{
  for (int j = 0; j < r.GetHeight() * zoom; ++j)
  {
    const unsigned char* row =
      &p.Rgb[3 * (static_cast<size_t>(r.GetY() + j / zoom) * p.Width + r.GetX())];
    auto* dst =
      static_cast<unsigned char*>(canvas->GetScalarPointer(x, top - r.GetHeight() * zoom + j, 0));
    for (int i = 0; i < r.GetWidth() * zoom; ++i, dst += 3)
    {
      std::copy(row + 3 * (i / zoom), row + 3 * (i / zoom) + 3, dst);
    }
  }
}
}

bool writeSideBySide(const std::vector<Panel>& panels, const std::string& pngPath,
  std::string& error, const int* crop, int zoom)
{
  if (panels.empty() || zoom < 1 || zoom > 64)
  {
    return Fail(
      error, panels.empty() ? "no panels" : "zoom must be 1 to 64, not " + std::to_string(zoom));
  }
  std::vector<vtkRecti> shown;
  for (const Panel& p : panels)
  {
    if (p.Width <= 0 || p.Height <= 0 || p.Rgb.size() != size_t(p.Width) * p.Height * 3)
    {
      return Fail(error,
        "panel \"" + p.Label + "\": " + std::to_string(p.Rgb.size()) + " bytes for " +
          std::to_string(p.Width) + "x" + std::to_string(p.Height) + " RGB");
    }
    // All of the panel, or the crop clipped to it.
    const int x0 = crop ? std::max(crop[0], 0) : 0, y0 = crop ? std::max(crop[1], 0) : 0;
    const int x1 = crop ? std::min(crop[0] + crop[2], p.Width) : p.Width;
    const int y1 = crop ? std::min(crop[1] + crop[3], p.Height) : p.Height;
    shown.emplace_back(x0, y0, x1 - x0, y1 - y0);
    if (x1 <= x0 || y1 <= y0)
    {
      return Fail(error, "the crop lies outside panel \"" + p.Label + "\"");
    }
  }
  if (!CheckWritable(pngPath, error))
  {
    return false;
  }
  vtkNew<vtkTextProperty> text;
  StyleText(text, 20, true);
  text->SetJustificationToCentered();
  text->SetVerticalJustificationToBottom();

  // Columns as wide as their panel or label, a gap between; a band above for the labels.
  const int gap = 12;
  std::vector<int> columns;
  int labelHeight = 0, panelHeight = 0, width = gap;
  for (size_t k = 0; k < panels.size(); ++k)
  {
    const vtkVector2i size = TextSize(text, panels[k].Label);
    columns.push_back(std::max(shown[k].GetWidth() * zoom, size[0] + 16));
    labelHeight = std::max(labelHeight, size[1]);
    panelHeight = std::max(panelHeight, shown[k].GetHeight() * zoom);
    width += columns.back() + gap;
  }
  const int band = labelHeight + 14, top = gap + panelHeight; // panels hang from `top`
  vtkNew<vtkImageData> canvas;
  canvas->SetDimensions(width, top + band, 1);
  canvas->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(canvas->GetScalarPointer());
  std::fill(pixels, pixels + size_t(width) * (top + band) * 3, 255);
  int x = gap;
  for (size_t k = 0; k < panels.size(); x += columns[k++] + gap)
  {
    Blit(canvas, panels[k], shown[k], zoom, x + (columns[k] - shown[k].GetWidth() * zoom) / 2, top);
    if (!panels[k].Label.empty() &&
      !DrawText(canvas, text, panels[k].Label, x + columns[k] / 2, top + 7))
    {
      return Fail(error, "could not render text (is VTK::RenderingFreeType initialised?)");
    }
  }
  return WriteImage(canvas, pngPath, error);
}

} // namespace report
} // namespace phong
