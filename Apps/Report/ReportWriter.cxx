// SPDX-License-Identifier: BSD-3-Clause
#include "ReportWriter.h"

#include "ReportMethods.h"
#include "ReportOrders.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace phong
{
namespace report
{
std::string LevelName(int level, bool percent)
{
  return std::to_string(level) + (percent ? "% of triangles" : " segments");
}

namespace
{
std::string Num(double v, int digits = 4)
{
  if (!std::isfinite(v))
  {
    return "nan";
  }
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

/// In 1/255 units, for prose.
std::string In255(double v)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(v * 255 < 10 ? 2 : 1) << v * 255 << "/255";
  return os.str();
}

/// A tolerance in 1/255 units as it was set: "0.5/255", "4/255".
std::string Tolerance(double t)
{
  return Num(t * 255, 3) + "/255";
}
}

std::string MethodLabel(const std::string& method, double tolerance)
{
  return tolerance > 0 ? method + " (" + Tolerance(tolerance) + ")" : method;
}

namespace
{
std::string Ms(double v)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(v < 10 ? 2 : 1) << v << " ms";
  return os.str();
}

std::map<std::string, std::vector<const ReportRow*>> ByMethod(const std::vector<ReportRow>& rows)
{
  std::map<std::string, std::vector<const ReportRow*>> m;
  for (const ReportRow& r : rows)
  {
    m[r.Method].push_back(&r);
  }
  return m;
}

const ReportRow* Find(const std::vector<ReportRow>& rows, const std::string& method, int segments)
{
  for (const ReportRow& r : rows)
  {
    if (r.Method == method && r.Segments == segments)
    {
      return &r;
    }
  }
  return nullptr;
}

void CheapestFor(const std::vector<ReportRow>& rows, bool percent, std::vector<std::string>& out)
{
  for (double target : { 4.0 / 255, 2.0 / 255, 1.0 / 255 })
  {
    const ReportRow* best = nullptr;
    for (const ReportRow& r : rows)
    {
      if (r.Error.InteriorRmse <= target && (!best || r.TotalMs < best->TotalMs))
      {
        best = &r;
      }
    }
    std::ostringstream os;
    os << "Interior RMSE ≤ " << In255(target) << ": ";
    if (best)
    {
      os << "cheapest is `" << best->Method << "` at " << LevelName(best->Segments, percent) << " ("
         << Ms(best->TotalMs) << " in all, interior RMSE " << In255(best->Error.InteriorRmse)
         << ").";
    }
    else
    {
      os << "no method reaches it at the levels measured.";
    }
    out.push_back(os.str());
  }
}

void CoarsePhongAgainstFineGouraud(
  const std::vector<ReportRow>& rows, bool percent, std::vector<std::string>& out)
{
  for (const auto& pair :
    { std::make_pair("pass_phong", "pass_gouraud"), std::make_pair("pass_phong", "filter_gouraud"),
      std::make_pair("vtk_phong", "filter_gouraud") })
  {
    const ReportRow *bestP = nullptr, *bestG = nullptr;
    for (const ReportRow& p : rows)
    {
      for (const ReportRow& g : rows)
      {
        if (p.Method == pair.first && g.Method == pair.second && g.Segments > p.Segments &&
          p.TotalMs <= g.TotalMs && p.Error.Rmse < g.Error.Rmse &&
          (!bestP || g.Segments / p.Segments > bestG->Segments / bestP->Segments))
        {
          bestP = &p;
          bestG = &g;
        }
      }
    }
    if (bestP)
    {
      std::ostringstream os;
      os << "`" << bestP->Method << "` at " << LevelName(bestP->Segments, percent) << " ("
         << Ms(bestP->TotalMs) << ", RMSE " << In255(bestP->Error.Rmse)
         << ") is both cheaper and closer to the truth than `" << bestG->Method << "` at "
         << LevelName(bestG->Segments, percent) << " (" << Ms(bestG->TotalMs) << ", RMSE "
         << In255(bestG->Error.Rmse) << ").";
      out.push_back(os.str());
    }
  }
}

void VTKAndHighlights(
  const std::vector<ReportRow>& rows, bool percent, std::vector<std::string>& out)
{
  int coarsest = 1 << 30, finest = 0;
  for (const ReportRow& r : rows)
  {
    coarsest = std::min(coarsest, r.Segments);
    finest = std::max(finest, r.Segments);
  }
  for (const char* vtk : { "vtk_phong", "vtk_phong_msaa8" })
  {
    const ReportRow* v = Find(rows, vtk, finest);
    const ReportRow* p = Find(rows, "pass_phong", finest);
    if (v)
    {
      std::ostringstream os;
      os << "VTK's built-in lighting (`" << vtk << "`) at " << LevelName(finest, percent) << " is "
         << In255(v->Error.Rmse) << " RMSE / " << In255(v->Error.InteriorRmse)
         << " interior from the truth (the 8-bit floor is 1/510 per pixel, RMSE 0.29/255)";
      if (p)
      {
        os << "; the pass's per-pixel Phong at the same level: " << In255(p->Error.Rmse) << " / "
           << In255(p->Error.InteriorRmse);
      }
      os << ".";
      out.push_back(os.str());
    }
  }
  for (const char* method : { "filter_gouraud", "pass_gouraud", "pass_phong", "vtk_phong" })
  {
    const ReportRow* r = Find(rows, method, coarsest);
    if (r && std::isfinite(r->Error.HighlightPeakRatio))
    {
      out.push_back("At " + LevelName(coarsest, percent) + " `" + method + "` reaches " +
        Num(100 * r->Error.HighlightPeakRatio, 3) + "% of the truth's highlight peak" +
        " (shifted " + Num(r->Error.HighlightShiftPx, 3) + " px).");
    }
  }
  for (const char* method : { "pass_flat", "pass_gouraud", "pass_phong" })
  {
    const ReportRow* r = Find(rows, method, coarsest);
    if (r && std::isfinite(r->Error.EdgeJump))
    {
      out.push_back("Across the edges at " + LevelName(coarsest, percent) + " `" + method +
        "` steps by " + In255(r->Error.EdgeJump) +
        " on average beyond the truth (edge_jump) and bends by " + In255(r->Error.EdgeKink) +
        " per pixel (edge_kink).");
    }
  }
}
}

/// Where ADAPTIVE (Gouraud where its bound allows, else Phong) lands between the pass's Gouraud
/// and Phong at each tolerance, in render time and RMSE: at the coarsest level, at the level
/// where it interpolates the largest share of its fragments, and at the finest.
void AdaptiveBetween(
  const std::vector<ReportRow>& rows, bool percent, std::vector<std::string>& out)
{
  for (const char* method : { "pass_adaptive", "pass_adaptive_4" })
  {
    std::vector<const ReportRow*> mine;
    const ReportRow* most = nullptr;
    for (const ReportRow& r : rows)
    {
      if (r.Method == method)
      {
        mine.push_back(&r);
        most = !most || r.InterpolatedShare() > most->InterpolatedShare() ? &r : most;
      }
    }
    if (mine.empty())
    {
      continue;
    }
    std::sort(mine.begin(), mine.end(),
      [](const ReportRow* a, const ReportRow* b) { return a->Segments < b->Segments; });
    std::ostringstream os;
    os << "`" << method << "` (Gouraud where a derived bound keeps it within "
       << Tolerance(mine.front()->Tolerance) << " of Phong)";
    int told = 0;
    for (const ReportRow* a : mine)
    {
      const ReportRow* g = Find(rows, "pass_gouraud", a->Segments);
      const ReportRow* p = Find(rows, "pass_phong", a->Segments);
      if (!g || !p || (a != mine.front() && a != mine.back() && a != most))
      {
        continue;
      }
      const double share = a->InterpolatedShare();
      os << (told++ ? "; at " : " at ") << LevelName(a->Segments, percent) << " interpolates "
         << (std::isfinite(share) ? Num(100 * share, 3) + "%" : "n/a")
         << " of its fragments, renders in " << Ms(a->RenderMs) << " (Gouraud " << Ms(g->RenderMs)
         << ", Phong " << Ms(p->RenderMs) << ") with RMSE " << In255(a->Error.Rmse) << " (Gouraud "
         << In255(g->Error.Rmse) << ", Phong " << In255(p->Error.Rmse) << ") and is at most "
         << In255(a->MaxAbsToPhong) << " from Phong's image";
    }
    if (told)
    {
      out.push_back(os.str() + ".");
    }
  }
}

/// The area scene: each method with the rectangle against its point approximation, at the
/// coarsest and the finest level (RMSE and total time).
void ShapeAgainstPoint(
  const std::vector<ReportRow>& rows, bool percent, std::vector<std::string>& out)
{
  int coarsest = 1 << 30, finest = 0;
  for (const ReportRow& r : rows)
  {
    coarsest = std::min(coarsest, r.Segments);
    finest = std::max(finest, r.Segments);
  }
  std::ostringstream os;
  int told = 0;
  for (const MethodSpec& m : AllMethods())
  {
    const ReportRow *fine = Find(rows, m.Name, finest),
                    *finePt = Find(rows, m.Name + "_point", finest);
    if (!fine || !finePt)
    {
      continue;
    }
    const ReportRow *coarse = Find(rows, m.Name, coarsest),
                    *coarsePt = Find(rows, m.Name + "_point", coarsest);
    os << (told++ ? "; `" : "`") << m.Name << "` " << In255(fine->Error.Rmse) << " in "
       << Ms(fine->TotalMs) << " against `" << m.Name << "_point` " << In255(finePt->Error.Rmse)
       << " in " << Ms(finePt->TotalMs);
    if (coarse && coarsePt && coarsest != finest)
    {
      os << " (at " << coarsest << ": " << In255(coarse->Error.Rmse) << " against "
         << In255(coarsePt->Error.Rmse) << ")";
    }
  }
  if (told)
  {
    out.push_back("The rectangle against its point approximation, RMSE and total time at " +
      LevelName(finest, percent) + ": " + os.str() +
      ". VTK's rows see point lights only (the rectangle's vtkLight without its emitter "
      "cosine, or the point approximation).");
  }
}

std::vector<std::string> ReadNumbers(const std::vector<ReportRow>& rows, bool percent)
{
  std::vector<std::string> out;
  ShapeAgainstPoint(rows, percent, out);
  CheapestFor(rows, percent, out);
  CoarsePhongAgainstFineGouraud(rows, percent, out);
  VTKAndHighlights(rows, percent, out);
  AdaptiveBetween(rows, percent, out);
  return out;
}

bool WriteCsv(const std::vector<ReportRow>& rows, const std::string& path, std::string& error)
{
  std::ofstream csv(path);
  csv << CsvHeader() << "\n";
  for (const ReportRow& r : rows)
  {
    const ErrorFigures& e = r.Error;
    csv << r.Method << ',' << r.Segments << ',' << r.Triangles << ',' << r.Width << ',' << r.Height
        << ',' << Num(r.PreprocessMs, 6) << ',' << Num(r.RenderMs, 6) << ',' << Num(r.TotalMs, 6)
        << ',' << Num(e.Rmse, 6) << ',' << Num(e.MaxAbs, 6) << ',' << Num(e.P99Abs, 6) << ','
        << Num(e.InteriorRmse, 6) << ',' << Num(e.HighlightPeakRatio, 6) << ','
        << Num(e.HighlightShiftPx, 6) << ',' << Num(e.EdgeJump, 6) << ',' << Num(e.EdgeKink, 6)
        << ',' << e.CoverageMismatch << ',' << Num(r.MaxAbsToPhong, 6) << "\n";
  }
  csv.close();
  if (!csv)
  {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

bool WritePng(const std::vector<unsigned char>& rgb, int width, int height, const std::string& path,
  std::string& error)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> px;
  px->SetNumberOfComponents(3);
  px->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  std::copy(rgb.begin(), rgb.end(), px->GetPointer(0));
  image->GetPointData()->SetScalars(px);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

namespace
{
void Definitions(std::ostream& md, const ReportContext& c)
{
  md
    << "## What each figure is\n\n"
    << "- `pass_adaptive` and `pass_adaptive_4` are the pass's ADAPTIVE shading at two "
       "tolerances (vtkSoftwarePhongPass::SetAdaptiveTolerance): 0.5/255 (the default) and "
       "4/255. Each face is drawn with Gouraud's interpolated colours where a derived, "
       "conservative bound keeps it within the tolerance of Phong at every point, per pixel "
       "elsewhere.\n"
    << "- Errors are in display units (each channel clamped to [0, 1]). The pass's rows use its "
       "unclamped float image, clamped; VTK's and the filters' rows read the window's 8-bit pixels "
       "divided by 255, which puts a quantisation floor of 1/510 per pixel (RMSE ≈ 0.29/255) under "
       "them.\n"
    << "- Per pixel, e = max over R, G, B of |method − truth|, over pixels covered by both. `rmse` "
       "= "
       "√mean e², `max_abs` = max e, `p99_abs` = the 99th percentile of e, `interior_rmse` = "
       "`rmse` over "
       "pixels ≥ 2 px (Chebyshev) from every silhouette and occlusion contour (the truth's, and "
       "every "
       "coverage edge of either image). `coverage_mismatch` = pixels covered by exactly one of the "
       "two "
       "(left out of every error).\n"
    << "- `max_abs_to_phong` = max e against the pass's per-pixel Phong image of the same level "
       "(`pass_phong`'s image: 0 on its row), over the pixels both cover. For the adaptive rows "
       "it is at most the tolerance: the bound's guarantee, seen in the image.\n"
    << "- `highlight_peak_ratio` = the method's brightest pixel over the truth's brightest, both "
       "within "
       "the truth's specular lobe (pixels whose specular term exceeds half its maximum), intensity "
       "= "
       "mean of R, G, B; below 1 is Gouraud's lost highlight. `highlight_shift_px` = distance "
       "between "
       "the two brightest lobe pixels.\n"
    << "- Mach bands, sampled across the mesh's interior edges whose two triangles face the eye "
       "and "
       "are ≥ 5 px from the edge on screen, at ¼, ½, ¾ of each edge: on each side a line through "
       "the "
       "pixels nearest 1.5 and 3.5 px from the edge (both showing that side's triangle, checked by "
       "a ray "
       "against the triangle and the drawn depth) gives the value at the edge and the slope. Step "
       "Δ = value₊ − value₋, kink κ = slope₊ − slope₋ (per pixel), for the method and the truth at "
       "the "
       "same pixels. `edge_jump` = mean |Δ_method − Δ_truth| (flat shading's facets), `edge_kink` "
       "= "
       "mean |κ_method − κ_truth| (Gouraud's first-derivative discontinuity, seen as bands). Empty "
       "(`nan`) when no edge is big enough on screen.\n"
    << "- Time: `preprocess_ms` = normals + intensities for the filter rows (a cold "
       "vtkPhongIntensityFilter execution: OpenMesh angle-weighted normals, then the equation), "
       "the "
       "pass's mesh preparation (triangulation, float copies, normal cones: its per-mesh cache) "
       "for the "
       "pass rows, 0 for VTK (its buffer upload happens in the warm-up frame). `render_ms` = the "
       "whole "
       "`vtkRenderWindow::Render()` until the GL work is done (`WaitForCompletion`), of the same "
       "window, "
       "median of "
    << c.Repetitions
    << " frames after one warm-up frame (min–max in the tables). "
       "`total_ms` = preprocess + render.\n\n";
}

void Table(std::ostream& md, const std::vector<ReportRow>& rows, bool percent)
{
  md << "| method | " << (percent ? "% of triangles" : "segments")
     << " | triangles | preprocess ms (min–max) | render ms (min–max) | total ms | rmse | "
        "interior rmse | max | p99 | peak ratio | shift px | edge jump | edge kink | coverage "
        "mismatch | max to Phong |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ReportRow& r : rows)
  {
    const ErrorFigures& e = r.Error;
    md << "| " << r.Method << " | " << r.Segments << " | " << r.Triangles << " | "
       << Num(r.PreprocessMs, 3) << " (" << Num(r.PreprocessMinMs, 3) << "–"
       << Num(r.PreprocessMaxMs, 3) << ") | " << Num(r.RenderMs, 3) << " (" << Num(r.RenderMinMs, 3)
       << "–" << Num(r.RenderMaxMs, 3) << ") | " << Num(r.TotalMs, 3) << " | " << Num(e.Rmse, 3)
       << " | " << Num(e.InteriorRmse, 3) << " | " << Num(e.MaxAbs, 3) << " | " << Num(e.P99Abs, 3)
       << " | " << Num(e.HighlightPeakRatio, 3) << " | " << Num(e.HighlightShiftPx, 3) << " | "
       << Num(e.EdgeJump, 3) << " | " << Num(e.EdgeKink, 3) << " | " << e.CoverageMismatch << " | "
       << Num(r.MaxAbsToPhong, 3) << " |\n";
  }
  md << "\n";
}
}

std::vector<std::string> LeftOut(const std::vector<ReportRow>& rows, bool everyLevel, bool percent)
{
  std::vector<std::string> out;
  int finest = 0;
  for (const ReportRow& r : rows)
  {
    finest = std::max(finest, r.Segments);
  }
  for (const ReportRow& r : rows)
  {
    if (!r.Statistics.empty() && (everyLevel || r.Segments == finest))
    {
      out.push_back(
        "left out by " + r.Method + " at " + LevelName(r.Segments, percent) + ": " + r.Statistics);
    }
  }
  return out;
}

bool WriteMarkdown(const std::vector<ReportRow>& rows, const ReportContext& c,
  const std::string& path, std::string& error)
{
  std::ofstream md(path);
  md << "# Phong shading: error against run time\n\n"
     << "**Scene.** " << c.Scene << "\n\n"
     << "**Truth.** " << c.Truth << "\n\n"
     << (c.Shapes.empty() ? std::string() : "**Light shapes.** " + c.Shapes + "\n\n")
     << "**Equation.** " << c.Equation << "\n\n"
     << "**Levels.** " << c.LevelsMeaning << "\n\n"
     << "**Machine.** " << c.Machine << "\n\n"
     << "**Run.** " << rows.size() << " rows; the truth took " << Ms(c.TruthMs)
     << "; the whole report " << std::fixed << std::setprecision(1) << c.WallSeconds << " s.\n\n"
     << std::defaultfloat;
  md << "## Reading\n\n";
  for (const std::string& line : ReadNumbers(rows, c.PercentLevels))
  {
    md << "- " << line << "\n";
  }
  md << "\n";
  for (std::size_t i = 0; i < c.Figures.size(); ++i)
  {
    md << "![" << c.FigureCaptions[i] << "](" << c.Figures[i] << ")\n\n*" << c.FigureCaptions[i]
       << "*\n\n";
  }
  WriteOrdersMarkdown(md, FitOrders(rows, c.PercentLevels), c.PercentLevels);
  md << "## Rows\n\n";
  Table(md, rows, c.PercentLevels);
  md << "\n## What each method left out\n\n"
     << "From the filters' and the pass's statistics (GetLastStatistics()) of the timed "
        "runs.\n\n";
  for (const std::string& line : LeftOut(rows, true, c.PercentLevels))
  {
    md << "- " << line << "\n";
  }
  md << "\n";
  Definitions(md, c);
  md << "Every image is in `images/METHOD_SEGMENTS.png`, its per-pixel error in "
        "`heatmaps/METHOD_SEGMENTS.png`; the rows in `report.csv`.\n";
  md.close();
  if (!md)
  {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

} // namespace report
} // namespace phong
