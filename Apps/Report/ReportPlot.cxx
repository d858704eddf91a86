// SPDX-License-Identifier: BSD-3-Clause
// The report's log-log chart (writeLogLogPlot, ReportFigures.h), drawn with vtkChartXY.
#include "ReportFigureKit.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContext2D.h"
#include "vtkContextItem.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h" // VTK 9.1's vtkAxis.h only forward-declares it
#include "vtkPlotPoints.h"
#include "vtkRect.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkVector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace phong
{
namespace report
{
using namespace figures;
namespace
{
/// Tableau 10: distinct on white, readable as text colour.
const unsigned char Palette[10][3] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 },
  { 214, 39, 40 }, { 148, 103, 189 }, { 140, 86, 75 }, { 227, 119, 194 }, { 127, 127, 127 },
  { 188, 189, 34 }, { 23, 190, 207 } };
const int Markers[5] = { vtkPlotPoints::CIRCLE, vtkPlotPoints::SQUARE, vtkPlotPoints::DIAMOND,
  vtkPlotPoints::CROSS, vtkPlotPoints::PLUS };

/// A curve's colour (Palette), marker (vtkPlotPoints) and line.
struct CurveStyle
{
  size_t Colour = 0;
  int Marker = vtkPlotPoints::CIRCLE;
  bool Dashed = false;
};

/// The method a legend entry names ("pass_adaptive_4_point (4/255)" → "pass_adaptive_4") and
/// whether it is a NAME_point curve (the area scene's point approximation).
std::pair<std::string, bool> Family(const std::string& name)
{
  const std::string method = name.substr(0, name.find(' ')), suffix = "_point";
  const bool point = method.size() > suffix.size() &&
    method.compare(method.size() - suffix.size(), suffix.size(), suffix) == 0;
  return { point ? method.substr(0, method.size() - suffix.size()) : method, point };
}

/// Colour and marker by position, as ever; when NAME_point curves are present, each pairs with
/// its NAME: the same colour, NAME with a solid line and a circle, square or diamond, NAME_point
/// dashed with a cross or a plus.
std::vector<CurveStyle> Styles(const std::vector<Curve>& curves)
{
  std::vector<CurveStyle> styles(curves.size());
  const bool paired =
    std::any_of(curves.begin(), curves.end(), [](const Curve& c) { return Family(c.Name).second; });
  std::vector<std::string> families;
  for (size_t c = 0; c < curves.size(); ++c)
  {
    if (!paired)
    {
      styles[c] = { c % 10, Markers[c % 5], false };
      continue;
    }
    const std::pair<std::string, bool> f = Family(curves[c].Name);
    auto it = std::find(families.begin(), families.end(), f.first);
    const size_t k = static_cast<size_t>(it - families.begin());
    if (it == families.end())
    {
      families.push_back(f.first);
    }
    styles[c] = { k % 10, f.second ? Markers[3 + k % 2] : Markers[k % 3], f.second };
  }
  return styles;
}

/// The points a log-log plot can show; curves left without any are dropped.
std::vector<Curve> Drawable(const std::vector<Curve>& curves)
{
  std::vector<Curve> kept;
  for (const Curve& c : curves)
  {
    Curve k;
    k.Name = c.Name;
    for (size_t i = 0; i < std::min(c.X.size(), c.Y.size()); ++i)
    {
      // NaN fails both comparisons; infinity has no place on a log axis either.
      if (c.X[i] > 0 && c.Y[i] > 0 && std::isfinite(c.X[i]) && std::isfinite(c.Y[i]))
      {
        k.X.push_back(c.X[i]);
        k.Y.push_back(c.Y[i]);
        k.Labels.push_back(i < c.Labels.size() ? c.Labels[i] : std::string());
      }
    }
    if (!k.X.empty())
    {
      kept.push_back(std::move(k));
    }
  }
  return kept;
}

float Overlap(const vtkRectf& a, const vtkRectf& b)
{
  const float w = std::min(a.GetRight(), b.GetRight()) - std::max(a.GetLeft(), b.GetLeft());
  const float h = std::min(a.GetTop(), b.GetTop()) - std::max(a.GetBottom(), b.GetBottom());
  return w > 0 && h > 0 ? w * h : 0.f;
}

/// Draws each point's label in its curve's colour at the freest of eight places around it.
/// An item of the scene, not of the chart, so that it paints last, over the plots, in pixels.
class vtkPointLabelsItem : public vtkContextItem
{
public:
  static vtkPointLabelsItem* New();
  vtkTypeMacro(vtkPointLabelsItem, vtkContextItem);
  bool Paint(vtkContext2D* painter) override;

  std::vector<Curve> Curves;
  std::vector<CurveStyle> Style; // per curve
  vtkAxis* XAxis = nullptr;
  vtkAxis* YAxis = nullptr;
  vtkNew<vtkTextProperty> Text;

private:
  float Cost(const vtkRectf& r) const;

  std::vector<std::vector<vtkVector2f>> Points; // in pixels, per curve
  std::vector<vtkRectf> Placed;
  vtkRectf Area; // of the plot, inside the axes
};
vtkStandardNewMacro(vtkPointLabelsItem);

/// Overlapping labels and markers costs most, then lines; leaving the plot area is worst.
float vtkPointLabelsItem::Cost(const vtkRectf& r) const
{
  const float pad = 3, m = 6; // pad: neighbouring labels must not read as one; m: marker size / 2
  const vtkRectf padded(
    r.GetX() - pad, r.GetY() - pad, r.GetWidth() + 2 * pad, r.GetHeight() + 2 * pad);
  float cost = 50 * (r.GetWidth() * r.GetHeight() - Overlap(r, this->Area));
  for (const vtkRectf& p : this->Placed)
  {
    cost += 10 * Overlap(padded, p);
  }
  for (const auto& curve : this->Points)
  {
    for (size_t i = 0; i < curve.size(); ++i)
    {
      const vtkVector2f a = curve[i], b = curve[i ? i - 1 : i];
      cost += 5 * Overlap(r, vtkRectf(a.GetX() - m, a.GetY() - m, 2 * m, 2 * m));
      const int steps = static_cast<int>(std::hypot(b.GetX() - a.GetX(), b.GetY() - a.GetY()) / 2);
      for (int s = 1; s <= steps; ++s) // the segment from the previous point, every 2 pixels
      {
        const float t = static_cast<float>(s) / static_cast<float>(steps);
        const float x = a.GetX() + t * (b.GetX() - a.GetX()),
                    y = a.GetY() + t * (b.GetY() - a.GetY());
        cost +=
          (x > r.GetLeft() && x < r.GetRight() && y > r.GetBottom() && y < r.GetTop()) ? 8.f : 0.f;
      }
    }
  }
  return cost;
}

bool vtkPointLabelsItem::Paint(vtkContext2D* painter)
{
  // Axis value to pixels; the axis range is in log10 units when its log scale is active.
  const auto toScene = [](vtkAxis* axis, double value, int dim)
  {
    const double v = axis->GetLogScaleActive() ? std::log10(value) : value;
    const double t = (v - axis->GetMinimum()) / (axis->GetMaximum() - axis->GetMinimum());
    const float *p1 = axis->GetPoint1(), *p2 = axis->GetPoint2();
    return static_cast<float>(p1[dim] + t * (p2[dim] - p1[dim]));
  };
  const float* x0 = this->XAxis->GetPoint1();
  this->Area = vtkRectf(x0[0], this->YAxis->GetPoint1()[1], this->XAxis->GetPoint2()[0] - x0[0],
    this->YAxis->GetPoint2()[1] - this->YAxis->GetPoint1()[1]);
  this->Points.assign(this->Curves.size(), {});
  for (size_t c = 0; c < this->Curves.size(); ++c)
  {
    for (size_t i = 0; i < this->Curves[c].X.size(); ++i)
    {
      this->Points[c].emplace_back(toScene(this->XAxis, this->Curves[c].X[i], 0),
        toScene(this->YAxis, this->Curves[c].Y[i], 1));
    }
  }
  this->Placed.clear();
  painter->ApplyTextProp(this->Text);
  for (size_t c = 0; c < this->Curves.size(); ++c)
  {
    const unsigned char* rgb = Palette[this->Style[c].Colour % 10];
    painter->GetTextProp()->SetColor(rgb[0] * 0.8 / 255, rgb[1] * 0.8 / 255, rgb[2] * 0.8 / 255);
    for (size_t i = 0; i < this->Points[c].size(); ++i)
    {
      const std::string& label = this->Curves[c].Labels[i];
      if (label.empty())
      {
        continue;
      }
      float b[4];
      painter->ComputeStringBounds(label, b);
      const float w = b[2], h = b[3], x = this->Points[c][i].GetX(), y = this->Points[c][i].GetY();
      const float g = 7; // from the point
      const float places[8][2] = { { x + g, y + 2 }, { x + g, y - h - 2 }, { x - g - w, y + 2 },
        { x - g - w, y - h - 2 }, { x - w / 2, y + g }, { x - w / 2, y - g - h }, { x + g, y + g },
        { x - g - w, y - g - h } };
      vtkRectf best;
      float bestCost = std::numeric_limits<float>::max();
      for (int k = 0; k < 8; ++k)
      {
        const vtkRectf r(places[k][0], places[k][1], w, h);
        const float cost = this->Cost(r) + 0.1f * static_cast<float>(k); // ties: the earlier place
        if (cost < bestCost)
        {
          bestCost = cost;
          best = r;
        }
      }
      painter->DrawString(best.GetX() - b[0], best.GetY() - b[1], label);
      this->Placed.push_back(best);
    }
  }
  return true;
}

void AddCurve(vtkChartXY* chart, const Curve& curve, const CurveStyle& style)
{
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("x");
  y->SetName(curve.Name.c_str());
  for (size_t i = 0; i < curve.X.size(); ++i)
  {
    x->InsertNextValue(curve.X[i]);
    y->InsertNextValue(curve.Y[i]);
  }
  table->AddColumn(x);
  table->AddColumn(y);
  // A line of one point makes vtkContext2D complain; points alone draw the same marker.
  auto* plot = vtkPlotPoints::SafeDownCast(
    chart->AddPlot(curve.X.size() > 1 ? vtkChart::LINE : vtkChart::POINTS));
  plot->SetInputData(table, 0, 1);
  plot->SetLabel(curve.Name);
  const unsigned char* rgb = Palette[style.Colour % 10];
  plot->SetColor(rgb[0], rgb[1], rgb[2], 255);
  plot->SetWidth(2.0);
  if (style.Dashed)
  {
    plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
  }
  plot->SetMarkerStyle(style.Marker);
  plot->SetMarkerSize(9);
}

/// The smallest 1-2-5 step of at least `x`.
double NiceStep(double x)
{
  const double p = std::pow(10.0, std::floor(std::log10(x))), f = x / p;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * p;
}

/// Log-axis ticks over [lo, hi]. Over a decade or more, as vtkAxis makes them: marks at
/// 1…9 × 10^k labelled at 1, 2 and 5, or at 1 alone when `maxLabels` leaves no room. Narrower
/// ranges, where vtkAxis starts at an odd value and may label one mark, get linear 1-2-5 steps.
void SetLogTicks(vtkAxis* axis, double lo, double hi, int maxLabels)
{
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> texts;
  const auto add = [&](double v, bool labelled)
  {
    positions->InsertNextValue(std::log10(v)); // the axis works in log10 units
    texts->InsertNextValue(labelled ? Number(v) : std::string());
  };
  const int k0 = static_cast<int>(std::floor(std::log10(lo))),
            k1 = static_cast<int>(std::ceil(std::log10(hi)));
  const bool detail = 3 * (k1 - k0) <= maxLabels;
  for (int k = k0; hi >= 10 * lo && k <= k1; ++k)
  {
    for (int m = 1; m <= 9; ++m)
    {
      if (m * std::pow(10.0, k) >= lo && m * std::pow(10.0, k) <= hi)
      {
        add(m * std::pow(10.0, k), m == 1 || (detail && (m == 2 || m == 5)));
      }
    }
  }
  const double step = NiceStep((hi - lo) / std::max(maxLabels, 2));
  for (double i = std::ceil(lo / step); hi < 10 * lo && i * step <= hi; ++i)
  {
    add(i * step, true);
  }
  axis->SetCustomTickPositions(positions, texts);
}

/// Log scale over the data, padded so that end markers and their labels clear the axes.
void SetLogAxis(vtkAxis* axis, const std::vector<Curve>& curves, bool x, int maxLabels)
{
  double lo = std::numeric_limits<double>::max(), hi = 0;
  for (const Curve& c : curves)
  {
    for (double v : x ? c.X : c.Y)
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  const double pad = std::pow(10.0, std::max(0.08 * std::log10(hi / lo), 0.1)); // in decades
  axis->SetLogScale(true);
  axis->SetUnscaledRange(lo / pad, hi * pad);
  axis->SetBehavior(vtkAxis::FIXED);
  SetLogTicks(axis, lo / pad, hi * pad, maxLabels);
}

void StyleAxis(vtkAxis* axis, const std::string& title)
{
  axis->SetTitle(title);
  StyleText(axis->GetTitleProperties(), 18, true);
  StyleText(axis->GetLabelProperties(), 15);
  axis->GetGridPen()->SetColor(220, 220, 220, 255);
  axis->GetPen()->SetColor(60, 60, 60, 255);
}
}

bool writeLogLogPlot(const std::vector<Curve>& curves, const std::string& title,
  const std::string& xTitle, const std::string& yTitle, const std::string& pngPath, int width,
  int height, std::string& error)
{
  const std::vector<Curve> kept = Drawable(curves);
  if (width < 300 || height < 200)
  {
    return Fail(error, "plot too small: " + std::to_string(width) + "x" + std::to_string(height));
  }
  if (kept.empty())
  {
    return Fail(error, "no drawable points (log axes need X > 0 and Y > 0)");
  }
  vtkNew<vtkContextView> view;
  vtkRenderWindow* window = view->GetRenderWindow();
  if (!CheckWritable(pngPath, error) || !PrepareWindow(window, width, height, error))
  {
    return false;
  }
  view->GetRenderer()->SetBackground(1, 1, 1);

  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetAutoSize(false); // the scene less a margin: title and legend off the edges
  chart->SetSize(vtkRectf(0, 0, static_cast<float>(width - 12), static_cast<float>(height - 10)));
  chart->SetTitle(title);
  StyleText(chart->GetTitleProperties(), 22, true);
  StyleAxis(chart->GetAxis(vtkAxis::BOTTOM), xTitle);
  StyleAxis(chart->GetAxis(vtkAxis::LEFT), yTitle);
  const std::vector<CurveStyle> styles = Styles(kept);
  for (size_t c = 0; c < kept.size(); ++c)
  {
    AddCurve(chart, kept[c], styles[c]);
  }
  // As many labels as the axes have room for, beside the legend and the titles.
  SetLogAxis(chart->GetAxis(vtkAxis::BOTTOM), kept, true, (width - 300) / 45);
  SetLogAxis(chart->GetAxis(vtkAxis::LEFT), kept, false, (height - 120) / 34);

  chart->SetShowLegend(true);
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetInline(false); // beside the plot, never over the data
  legend->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  legend->SetVerticalAlignment(vtkChartLegend::TOP);
  legend->SetLabelSize(15);
  legend->SetSymbolWidth(36);

  vtkNew<vtkPointLabelsItem> labels;
  labels->Curves = kept;
  labels->Style = styles;
  labels->XAxis = chart->GetAxis(vtkAxis::BOTTOM);
  labels->YAxis = chart->GetAxis(vtkAxis::LEFT);
  StyleText(labels->Text, 13);
  view->GetScene()->AddItem(labels);
  return RenderToPng(window, pngPath, error);
}

} // namespace report
} // namespace phong
