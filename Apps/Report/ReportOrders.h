// SPDX-License-Identifier: BSD-3-Clause
// Each method's order of convergence, fitted to the report's rows: the least-squares slope of
// log(interior RMSE) against log(mesh size h) over the finest levels, beside the lecture's
// expectation (flat O(h), Gouraud and Phong O(h²)). Written to report.md and convergence.csv.
// Header-only: the fit is a few lines of arithmetic on ReportRow.
#pragma once

#include "PhongReport.h"
#include "ReportMethods.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace phong
{
namespace report
{

/// How many of the finest usable levels the fit uses (all of them when there are fewer; the
/// markdown says "three").
constexpr int OrderFitLevels = 3;

/// One method's fitted order: interior RMSE ≈ C·h^Order.
struct OrderFit
{
  std::string Method;
  double Order = NAN;       ///< NaN with fewer than two usable levels
  int Expected = 2;         ///< the lecture's: 1 for flat, 2 for Gouraud, Phong and adaptive
  std::vector<int> Levels;  ///< the levels fitted, coarse to fine
  double FinestError = NAN; ///< interior RMSE at the finest level fitted
  bool EightBit = false;    ///< read from the window's 8-bit pixels (filter_ and vtk_ rows)
  /// Adaptive rows: the least and largest share of fragments interpolated at the levels fitted
  /// (a share that changes with the level bends the slope); NaN for other methods.
  double MinShare = NAN, MaxShare = NAN;
  /// An 8-bit row whose finest fitted error is below 1/255: near the quantisation floor, where
  /// the error stops falling and the slope flattens.
  bool NearFloor() const { return this->EightBit && this->FinestError < 1.0 / 255; }
};

/// h for one row: 1/segments for the built-in scene (the triangles' edge length scales so),
/// √(1/triangles) for a mesh file's decimations (`percent`).
inline double MeshSize(const ReportRow& r, bool percent)
{
  return percent ? std::sqrt(1.0 / std::max(1L, r.Triangles)) : 1.0 / r.Segments;
}

/// Every method's order, in the rows' order. A level is usable when its interior RMSE is finite
/// and > 0; with a mesh file the 100% level is left out (it is the reference mesh itself). The
/// fit uses the finest OrderFitLevels usable levels.
inline std::vector<OrderFit> FitOrders(const std::vector<ReportRow>& rows, bool percent)
{
  std::vector<OrderFit> fits;
  for (const ReportRow& r : rows)
  {
    if (std::none_of(
          fits.begin(), fits.end(), [&](const OrderFit& f) { return f.Method == r.Method; }))
    {
      OrderFit f;
      f.Method = r.Method;
      const MethodSpec* m = FindMethod(r.Method);
      f.Expected = m && m->Shading == 0 ? 1 : 2;
      f.EightBit = !r.FromHDR;
      fits.push_back(f);
    }
  }
  for (OrderFit& f : fits)
  {
    std::vector<const ReportRow*> use;
    for (const ReportRow& r : rows)
    {
      const double e = r.Error.InteriorRmse;
      if (r.Method == f.Method && std::isfinite(e) && e > 0 && !(percent && r.Segments >= 100))
      {
        use.push_back(&r);
      }
    }
    std::sort(use.begin(), use.end(),
      [](const ReportRow* a, const ReportRow* b) { return a->Segments < b->Segments; });
    if (use.size() > static_cast<std::size_t>(OrderFitLevels))
    {
      use.erase(use.begin(), use.end() - OrderFitLevels);
    }
    double mx = 0, my = 0;
    for (const ReportRow* r : use)
    {
      f.Levels.push_back(r->Segments);
      if (std::isfinite(r->InterpolatedShare()))
      {
        f.MinShare = std::isfinite(f.MinShare) ? std::min(f.MinShare, r->InterpolatedShare())
                                               : r->InterpolatedShare();
        f.MaxShare = std::isfinite(f.MaxShare) ? std::max(f.MaxShare, r->InterpolatedShare())
                                               : r->InterpolatedShare();
      }
      mx += std::log(MeshSize(*r, percent)) / use.size();
      my += std::log(r->Error.InteriorRmse) / use.size();
    }
    double sxy = 0, sxx = 0;
    for (const ReportRow* r : use)
    {
      const double dx = std::log(MeshSize(*r, percent)) - mx;
      sxy += dx * (std::log(r->Error.InteriorRmse) - my);
      sxx += dx * dx;
    }
    if (use.size() >= 2 && sxx > 0)
    {
      f.Order = sxy / sxx;
    }
    if (!use.empty())
    {
      f.FinestError = use.back()->Error.InteriorRmse;
    }
  }
  return fits;
}

/// "64, 128, 256" or "25%, 50%".
inline std::string FittedLevels(const OrderFit& f, bool percent, const char* separator = ", ")
{
  std::string out;
  for (std::size_t i = 0; i < f.Levels.size(); ++i)
  {
    out += (i ? separator : "") + std::to_string(f.Levels[i]) + (percent ? "%" : "");
  }
  return out;
}

inline std::string FormatOrder(double order)
{
  if (!std::isfinite(order))
  {
    return "nan";
  }
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << order;
  return os.str();
}

/// The markdown section: what is fitted and how, and the table.
inline void WriteOrdersMarkdown(std::ostream& md, const std::vector<OrderFit>& fits, bool percent)
{
  md << "## Order of convergence\n\n"
     << "If the interior RMSE falls as C·h^p, p is the method's order: here the least-squares "
        "slope of log(`interior_rmse`) against log h over the finest three levels (all of "
        "them when there are fewer, at least two), "
     << (percent ? "h ∝ √(1/triangles) (a decimation's mean edge length; the 100% level is left "
                   "out, it is the reference mesh itself, and the error is against that mesh's "
                   "per-pixel Phong, not a true surface)"
                 : "h ∝ 1/segments (the triangles' edge length)")
     << ". The lecture's expectation: flat O(h), Gouraud and Phong O(h²) (adaptive: Phong's, "
        "Gouraud's faces being within the tolerance of it). Below the asymptotic range the slope "
        "is lower (Gouraud misses the highlights inside triangles until the triangles are "
        "smaller than the highlight); rows read from the window's 8-bit pixels flatten near the "
        "quantisation floor (noted). The same table is in `convergence.csv`.\n\n"
     << "| method | order (fitted) | expected | levels used | note |\n"
     << "|---|---:|---:|---|---|\n";
  for (const OrderFit& f : fits)
  {
    std::ostringstream note;
    if (f.NearFloor())
    {
      note << "8-bit pixels, finest interior RMSE " << std::fixed << std::setprecision(2)
           << 255 * f.FinestError << "/255: near the floor";
    }
    else if (f.Levels.size() < 2)
    {
      note << "fewer than two levels to fit";
    }
    else if (std::isfinite(f.MinShare))
    {
      note << std::setprecision(3) << "interpolates " << 100 * f.MinShare;
      if (f.MaxShare > f.MinShare)
      {
        note << "–" << 100 * f.MaxShare;
      }
      note << "% of its fragments at these levels";
    }
    md << "| " << f.Method << " | " << FormatOrder(f.Order) << " | " << f.Expected
       << (f.Expected == 1 ? " (O(h))" : " (O(h²))") << " | " << FittedLevels(f, percent) << " | "
       << note.str() << " |\n";
  }
  md << "\n";
}

/// convergence.csv: method,order,expected_order,levels,h (levels separated by spaces).
inline bool WriteOrdersCsv(
  const std::vector<OrderFit>& fits, bool percent, const std::string& path, std::string& error)
{
  std::ofstream csv(path);
  csv << "method,order,expected_order,levels,h\n";
  for (const OrderFit& f : fits)
  {
    std::ostringstream order;
    order << std::setprecision(6) << f.Order;
    csv << f.Method << ',' << (std::isfinite(f.Order) ? order.str() : "nan") << ',' << f.Expected
        << ',' << FittedLevels(f, false, " ") << ','
        << (percent ? "sqrt(1/triangles)" : "1/segments") << "\n";
  }
  csv.close();
  if (!csv)
  {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

/// One line for the terminal: "order of convergence, fitted (expected): pass_flat 0.93 (1), …".
inline std::string OrdersLine(const std::vector<OrderFit>& fits)
{
  std::string out = "order of convergence of the interior RMSE, fitted (expected):";
  for (std::size_t i = 0; i < fits.size(); ++i)
  {
    out += std::string(i ? ", " : " ") + fits[i].Method + " " + FormatOrder(fits[i].Order) + " (" +
      std::to_string(fits[i].Expected) + ")";
  }
  return out;
}

} // namespace report
} // namespace phong
