// SPDX-License-Identifier: BSD-3-Clause
// RunReport: the sweep, the comparisons and the files (see PhongReport.h).
#include "PhongReport.h"

#include "AnalyticTruth.h"
#include "ReportAreaScene.h"
#include "ReportEdges.h"
#include "ReportFigures.h"
#include "ReportMesh.h"
#include "ReportMethods.h"
#include "ReportOrders.h"
#include "ReportReference.h"
#include "ReportScene.h"
#include "ReportWriter.h"

#include "vtkPhongOffscreenWindows.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkVersion.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace phong
{
namespace report
{
namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// "step k of N", the row, elapsed and an estimate of what is left (weighted by triangles).
class Progress
{
public:
  explicit Progress(double totalWeight)
    : Total(totalWeight)
    , Tty(isatty(fileno(stdout)) != 0)
  {
  }
  void Step(int k, int n, const std::string& method, const std::string& level, double weight)
  {
    const double elapsed = Seconds(this->Start);
    const double left = this->Done > 0 ? elapsed * (this->Total - this->Done) / this->Done : 0.0;
    std::cout << (this->Tty ? "\r\033[K" : "") << "[" << k << "/" << n << "] " << method << " at "
              << level << ", " << std::fixed << std::setprecision(1) << elapsed << " s elapsed";
    if (this->Done > 0)
    {
      std::cout << ", about " << left << " s left";
    }
    std::cout << std::defaultfloat << (this->Tty ? "" : "\n") << std::flush;
    this->Done += weight;
  }
  void Finish()
  {
    if (this->Tty)
    {
      std::cout << "\n";
    }
  }

private:
  Clock::time_point Start = Clock::now();
  double Total, Done = 0;
  bool Tty;
};

std::string CpuModel()
{
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
  {
    if (line.rfind("model name", 0) == 0)
    {
      return line.substr(line.find(':') + 2);
    }
  }
  return "unknown CPU";
}

std::vector<MethodSpec> Selected(const Options& o)
{
  std::vector<MethodSpec> out;
  for (const MethodSpec& m : MethodsOf(o.Scene))
  {
    const bool named = std::find(o.Methods.begin(), o.Methods.end(), m.Name) != o.Methods.end();
    if (o.Methods.empty() ? !(o.Textbook && m.NeedsVTKEquation()) : named)
    {
      out.push_back(m);
    }
  }
  return out;
}

/// Moves the finished files from the staging folder into the output folder.
bool Publish(const fs::path& staging, const fs::path& out, std::string& error)
{
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(staging, ec))
  {
    const fs::path target = out / entry.path().filename();
    fs::remove_all(target, ec);
    fs::rename(entry.path(), target, ec);
    if (ec)
    {
      error =
        "cannot move " + entry.path().string() + " to " + target.string() + ": " + ec.message();
      return false;
    }
  }
  fs::remove_all(staging, ec);
  return true;
}

/// Everything one report run carries between its steps.
struct Run
{
  const Options& O;
  ReportScene Scene;
  vtkSmartPointer<vtkPolyData> MeshFile; ///< triangulated, when a mesh was given
  std::unique_ptr<MethodRunner> Runner;
  Reference Ref;
  std::vector<ReportRow> Rows;
  std::map<std::string, std::vector<unsigned char>> Coarse; ///< images at the figure's level
  Image Phong; ///< the pass's per-pixel Phong image of the level being swept
  int FigureLevel = 0;
  fs::path Staging;
  std::string Error;

  explicit Run(const Options& o)
    : O(o)
    , Scene(o.Scene)
  {
  }

  /// "16 segments", or with a mesh file "25% of triangles".
  std::string Name(int level) const { return LevelName(level, !this->O.Mesh.empty()); }

  vtkSmartPointer<vtkPolyData> Level(int segments) const
  {
    return this->MeshFile ? DecimatedLevel(this->MeshFile, segments)
                          : this->Scene.Tessellate(segments);
  }

  /// One method at one level: run, compare, write its image and heat map.
  bool Row(const MethodSpec& method, vtkPolyData* mesh, int segments, const EdgeSet& edges)
  {
    MethodRun r = this->Runner->Run(method, mesh, segments);
    ReportRow row;
    row.Method = r.Method;
    row.Segments = segments;
    row.Triangles = r.Triangles;
    row.Width = this->O.Width;
    row.Height = this->O.Height;
    row.PreprocessMs = r.PreprocessMs;
    row.PreprocessMinMs = r.PreprocessMinMs;
    row.PreprocessMaxMs = r.PreprocessMaxMs;
    row.RenderMs = r.RenderMs;
    row.RenderMinMs = r.RenderMinMs;
    row.RenderMaxMs = r.RenderMaxMs;
    row.TotalMs = r.PreprocessMs + r.RenderMs;
    row.FromHDR = r.FromHDR;
    row.Statistics = r.Statistics;
    row.Tolerance = method.Tolerance;
    row.AdaptiveGouraudPixels = r.AdaptiveGouraudPixels;
    row.AdaptivePhongPixels = r.AdaptivePhongPixels;
    row.Error = compare(r.Picture, this->Ref.Picture, this->Ref.Info, edges.Edges, edges.Shows);
    row.MaxAbsToPhong = compare(r.Picture, this->Phong, TruthInfo(), {}, nullptr).MaxAbs;
    this->Rows.push_back(row);

    const std::string name = method.Name + "_" + std::to_string(segments) + ".png";
    if (!WritePng(r.Rgb8, this->O.Width, this->O.Height, (this->Staging / "images" / name).string(),
          this->Error))
    {
      return false;
    }
    std::vector<float> map = errorMap(r.Picture, this->Ref.Picture);
    for (float& v : map)
    {
      v *= 255.0f;
    }
    if (!writeHeatmap(map, this->O.Width, this->O.Height, 16.0,
          "|" + method.Name + " - " + (this->O.Mesh.empty() ? "truth" : "reference") + "|, " +
            this->Name(segments),
          (this->Staging / "heatmaps" / name).string(), this->Error, "1/255"))
    {
      return false;
    }
    if (segments == this->FigureLevel)
    {
      this->Coarse[method.Name] = r.Rgb8;
    }
    return true;
  }

  bool Sweep()
  {
    const std::vector<MethodSpec> methods = Selected(this->O);
    double total = 0;
    for (int s : this->O.Segments)
    {
      total += methods.size() * (2e4 + 8.0 * s * s);
    }
    Progress progress(total);
    int k = 0;
    const int n = static_cast<int>(methods.size() * this->O.Segments.size());
    vtkNew<vtkCamera> camera;
    this->Scene.SetupCamera(camera);
    const truth::Camera rays = this->Scene.TruthCamera(camera, this->O.Width, this->O.Height);
    for (int s : this->O.Segments)
    {
      vtkSmartPointer<vtkPolyData> mesh = this->Level(s);
      MethodRunner::PassImage phong = this->Runner->RenderPhong(mesh, false);
      const EdgeSet edges = BuildEdges(
        mesh, rays, [this](const double* w, double* p) { this->Runner->Project(w, p); },
        phong.Depth);
      this->Phong = std::move(phong.Picture);
      for (const MethodSpec& m : methods)
      {
        progress.Step(++k, n, m.Name, this->Name(s), 2e4 + 8.0 * s * s);
        if (!this->Row(m, mesh, s, edges))
        {
          return false;
        }
      }
    }
    progress.Finish();
    return true;
  }

  bool Figures(ReportContext& c)
  {
    std::map<std::string, Curve> curves;
    for (const ReportRow& r : this->Rows)
    {
      Curve& curve = curves[r.Method];
      curve.Name = MethodLabel(r.Method, r.Tolerance);
      curve.X.push_back(r.TotalMs);
      curve.Y.push_back(r.Error.Rmse);
      curve.Labels.push_back(std::to_string(r.Segments) + (this->O.Mesh.empty() ? "" : "%"));
    }
    std::vector<Curve> list;
    for (const MethodSpec& m : MethodsOf(this->O.Scene))
    {
      if (curves.count(m.Name))
      {
        list.push_back(curves[m.Name]);
      }
    }
    const std::string points = this->O.Mesh.empty() ? "segments" : "% of triangles kept";
    if (!writeLogLogPlot(list, "Error against run time (points: " + points + ")",
          "total time per frame (ms)",
          std::string("RMSE against the ") + (this->O.Mesh.empty() ? "truth" : "reference") +
            " (display units)",
          (this->Staging / "error_vs_time.png").string(), 1000,
          this->O.Scene == SceneKind::Area ? 900 : 700, this->Error))
    {
      return false;
    }
    c.Figures.push_back("error_vs_time.png");
    c.FigureCaptions.push_back("RMSE against total time (preprocess + render), log-log, one "
                               "curve per method, each point labelled with its " +
      points +
      (this->O.Scene == SceneKind::Area
          ? "; each NAME_point curve (the point approximation) in its NAME's colour, dashed, "
            "with a cross or a plus for a marker (NAME: solid, a circle, square or diamond)"
          : ""));

    return this->Comparison(c);
  }

  /// truth | flat | Gouraud | Phong | VTK at the figure's level (the area scene: truth |
  /// Gouraud | Phong with the rectangle | Phong with its point approximation | VTK), and the
  /// same enlarged about the sphere's highlight.
  bool Comparison(ReportContext& c)
  {
    const bool area = this->O.Scene == SceneKind::Area;
    std::vector<Panel> panels = { { this->O.Mesh.empty() ? "truth (ray-cast)"
                                                         : "reference (pass, full mesh)",
      this->O.Width, this->O.Height, this->Ref.Rgb8 } };
    const std::vector<std::pair<std::string, std::string>> wanted = area
      ? std::vector<std::pair<std::string, std::string>>{ { "pass_gouraud", "Gouraud" },
          { "pass_phong", "Phong, rectangle" }, { "pass_phong_point", "Phong, point" },
          { "vtk_phong", "VTK" } }
      : std::vector<std::pair<std::string, std::string>>{ { "pass_flat", "flat" },
          { "pass_gouraud", "Gouraud" }, { "pass_phong", "Phong" }, { "vtk_phong", "VTK" } };
    std::string names;
    for (const auto& w : wanted)
    {
      if (this->Coarse.count(w.first))
      {
        panels.push_back({ w.second + " (" + w.first + ")", this->O.Width, this->O.Height,
          this->Coarse[w.first] });
        names += " | " + w.second;
      }
    }
    if (panels.size() < 2)
    {
      return true;
    }
    const std::string lvl = this->Name(this->FigureLevel);
    if (!writeSideBySide(panels, (this->Staging / "comparison.png").string(), this->Error))
    {
      return false;
    }
    c.Figures.push_back("comparison.png");
    c.FigureCaptions.push_back(
      "At " + lvl + ": " + (this->O.Mesh.empty() ? "truth" : "reference") + names);
    const int W = this->O.Width, H = this->O.Height;
    const int crop[4] = { area ? W / 5 : W / 8, area ? H / 3 : H / 4, W / 4, H / 2 };
    if (!writeSideBySide(
          panels, (this->Staging / "comparison_zoom.png").string(), this->Error, crop, 2))
    {
      return false;
    }
    c.Figures.push_back("comparison_zoom.png");
    c.FigureCaptions.push_back(area
        ? "The same, the sphere's highlight enlarged 2x: the rectangle's broad, dimmer highlight "
          "against the point approximation's small bright one"
        : "The same, the sphere's lit side enlarged 2x: flat's facets, Gouraud's bands "
          "and lost highlight");
    return true;
  }
};

/// What the markdown says about the run besides its rows.
ReportContext Describe(Run& run)
{
  ReportContext c;
  c.Scene = run.O.Mesh.empty()
    ? run.Scene.Describe()
    : "the mesh " + run.O.Mesh + " (" + std::to_string(run.MeshFile->GetNumberOfPolys()) +
      " triangles), framed by its bounds, with the built-in "
      "scene's lights and material";
  c.Truth = DescribeTruth(run.Ref, run.O);
  c.Shapes = run.O.Scene == SceneKind::Area ? DescribeAreaRows() : std::string();
  c.Equation = run.O.Textbook
    ? "the textbook equation (phong::shade: ambient light Ia, Phong R·V) for our methods and the "
      "truth. VTK's rows are left out: VTK computes its own equation, so their error would be "
      "model difference, not discretisation."
    : "VTK 9.2's OpenGL2 equation (phong::shadeVTK) for every method and for the truth, so each "
      "error is discretisation, not a difference of models.";
  c.LevelsMeaning = run.O.Mesh.empty()
    ? "`segments` s: the sphere has 2s × s quads (vtkSphereSource theta 2s, phi s), the torus 2s "
      "around the ring and s around the tube, each quad two triangles, with exact point normals "
      "(as VTK's sources give them); the filter rows compute their own (OpenMesh, "
      "angle-weighted)."
    : "`segments` = the percentage of the mesh's triangles kept by vtkQuadricDecimation, with "
      "angle-weighted normals (vtkOpenMeshNormals).";
  c.Machine = std::to_string(std::thread::hardware_concurrency()) + " cores (" + CpuModel() +
    "); OpenGL renderer:" + run.Runner->RendererString() + "; VTK " + vtkVersion::GetVTKVersion();
  c.PercentLevels = !run.O.Mesh.empty();
  c.Repetitions = run.O.Repetitions;
  c.TruthMs = run.Ref.Ms;
  return c;
}
}

int RunReport(const Options& o)
{
  const auto start = Clock::now();
  Run run(o);
  auto fail = [&](const std::string& message)
  {
    std::error_code ec;
    if (!run.Staging.empty())
    {
      fs::remove_all(run.Staging, ec);
    }
    std::cerr << "phongshade: " << message << "\n";
    return 2;
  };
  std::error_code ec;
  const fs::path out = o.Output;
  fs::create_directories(out, ec);
  run.Staging = out / ".phongshade-partial";
  fs::remove_all(run.Staging, ec);
  if (!fs::create_directories(run.Staging / "images", ec) ||
    !fs::create_directories(run.Staging / "heatmaps", ec))
  {
    run.Staging.clear();
    return fail(
      "cannot write to the output folder '" + o.Output + "'" + (ec ? ": " + ec.message() : ""));
  }
  if (!o.Mesh.empty())
  {
    std::string error;
    run.MeshFile = ReadMesh(o.Mesh, error);
    if (!run.MeshFile)
    {
      return fail(error);
    }
    run.Scene.FrameBounds(run.MeshFile->GetBounds());
  }
  setWindowPreparer(
    [](vtkRenderWindow* w) { return vtkPhongOffscreenWindows::UseSharedDisplay(w); });
  run.Runner.reset(new MethodRunner(run.Scene, o.Width, o.Height, !o.Textbook, o.Repetitions));
  run.Ref = o.Mesh.empty() ? AnalyticReference(run.Scene, o)
                           : MeshReference(*run.Runner, DecimatedLevel(run.MeshFile, 100), o);
  const std::vector<int>& levels = o.Segments;
  run.FigureLevel = std::find(levels.begin(), levels.end(), 16) != levels.end()
    ? 16
    : *std::min_element(levels.begin(), levels.end());

  const std::string what = o.Scene == SceneKind::Area
    ? "area scene (sphere + torus, one rectangle light)"
    : "built-in scene (sphere + torus, 2 lights)";
  std::cout << "phongshade: " << (o.Mesh.empty() ? what : o.Mesh) << ", " << Selected(o).size()
            << " methods x " << levels.size() << " levels, " << o.Width << "x" << o.Height
            << (o.Textbook ? ", textbook equation" : ", VTK's equation") << "\n";
  std::cout << "  " << TruthLine(run.Ref) << "\n";
  if (!run.Sweep())
  {
    return fail(run.Error);
  }
  ReportContext c = Describe(run);
  if (!run.Figures(c))
  {
    return fail(run.Error);
  }
  c.WallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::string error;
  const std::vector<OrderFit> orders = FitOrders(run.Rows, c.PercentLevels);
  if (!WriteCsv(run.Rows, (run.Staging / "report.csv").string(), error) ||
    !WriteOrdersCsv(orders, c.PercentLevels, (run.Staging / "convergence.csv").string(), error) ||
    !WriteMarkdown(run.Rows, c, (run.Staging / "report.md").string(), error) ||
    !Publish(run.Staging, out, error))
  {
    return fail(error);
  }
  for (const std::string& line : ReadNumbers(run.Rows, c.PercentLevels))
  {
    std::cout << "  " << line << "\n";
  }
  std::cout << "  " << OrdersLine(orders) << "\n";
  for (const std::string& line : LeftOut(run.Rows, false, c.PercentLevels))
  {
    std::cout << "  " << line << "\n";
  }
  std::cout << "phongshade: report in " << fs::absolute(out).string() << " (" << std::fixed
            << std::setprecision(1) << c.WallSeconds << " s)\n";
  return 0;
}

} // namespace report
} // namespace phong
