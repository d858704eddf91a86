// SPDX-License-Identifier: BSD-3-Clause
// RunReport: the sweep, the comparisons and the files (see PhongReport.h).
#include "PhongReport.h"

#include "AnalyticTruth.h"
#include "ReportEdges.h"
#include "ReportFigures.h"
#include "ReportMesh.h"
#include "ReportMethods.h"
#include "ReportOrders.h"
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

/// What every row is compared with.
struct Reference
{
  Image Picture;
  TruthInfo Info;
  std::vector<unsigned char> Rgb8;
  double Ms = 0;
};

std::vector<unsigned char> ToBytes(const Image& im)
{
  std::vector<unsigned char> out(im.Rgb.size());
  for (std::size_t i = 0; i < out.size(); ++i)
  {
    out[i] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(im.Rgb[i], 0.0f, 1.0f)));
  }
  return out;
}

Reference AnalyticReference(const ReportScene& scene, const Options& o)
{
  const auto t0 = Clock::now();
  vtkNew<vtkCamera> camera;
  scene.SetupCamera(camera);
  std::vector<phong::Light<double>> lights;
  const truth::TruthImage t =
    truth::renderTruth(scene.Exact(), scene.TruthCamera(camera, o.Width, o.Height),
      scene.EquationMaterial(), scene.EquationScene(camera, lights), !o.Textbook);
  Reference ref;
  ref.Ms = 1e3 * Seconds(t0);
  ref.Picture.Width = o.Width;
  ref.Picture.Height = o.Height;
  ref.Picture.Rgb.resize(t.Color.size());
  for (std::size_t i = 0; i < t.Color.size(); ++i)
  {
    ref.Picture.Rgb[i] = static_cast<float>(std::clamp(t.Color[i], 0.0, 1.0));
  }
  ref.Picture.Covered = t.Covered;
  ref.Info.Contour = t.Contour;
  ref.Info.Specular = t.Specular;
  ref.Rgb8 = ToBytes(ref.Picture);
  return ref;
}

/// No exact surface: the pass's per-pixel Phong of the full mesh, its specular-only render for
/// the lobe, and contours where the drawn depth jumps.
Reference MeshReference(MethodRunner& runner, vtkPolyData* full, const Options& o)
{
  const auto t0 = Clock::now();
  MethodRunner::PassImage all = runner.RenderPhong(full, false);
  MethodRunner::PassImage spec = runner.RenderPhong(full, true);
  Reference ref;
  ref.Picture = all.Picture;
  const std::size_t n = static_cast<std::size_t>(o.Width) * o.Height;
  ref.Info.Specular.resize(n);
  ref.Info.Contour.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    ref.Info.Specular[i] =
      (spec.Picture.Rgb[3 * i] + spec.Picture.Rgb[3 * i + 1] + spec.Picture.Rgb[3 * i + 2]) / 3.0;
  }
  for (int j = 0; j + 1 < o.Height; ++j)
  {
    for (int i = 0; i + 1 < o.Width; ++i)
    {
      const std::size_t p = static_cast<std::size_t>(j) * o.Width + i;
      for (std::size_t q : { p + 1, p + static_cast<std::size_t>(o.Width) })
      {
        if (all.Depth[p] < 1 && all.Depth[q] < 1 && std::abs(all.Depth[p] - all.Depth[q]) > 1e-3f)
        {
          ref.Info.Contour[p] = ref.Info.Contour[q] = 1;
        }
      }
    }
  }
  ref.Rgb8 = ToBytes(ref.Picture);
  ref.Ms = 1e3 * Seconds(t0);
  return ref;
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
  for (const MethodSpec& m : AllMethods())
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
    for (const MethodSpec& m : AllMethods())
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
          (this->Staging / "error_vs_time.png").string(), 1000, 700, this->Error))
    {
      return false;
    }
    c.Figures.push_back("error_vs_time.png");
    c.FigureCaptions.push_back("RMSE against total time (preprocess + render), log-log, one "
                               "curve per method, each point labelled with its " +
      points);

    std::vector<Panel> panels = { { this->O.Mesh.empty() ? "truth (ray-cast)"
                                                         : "reference (pass, full mesh)",
      this->O.Width, this->O.Height, this->Ref.Rgb8 } };
    const std::pair<const char*, const char*> wanted[] = { { "pass_flat", "flat" },
      { "pass_gouraud", "Gouraud" }, { "pass_phong", "Phong" }, { "vtk_phong", "VTK" } };
    for (const auto& w : wanted)
    {
      if (this->Coarse.count(w.first))
      {
        panels.push_back({ std::string(w.second) + " (" + w.first + ")", this->O.Width,
          this->O.Height, this->Coarse[w.first] });
      }
    }
    if (panels.size() > 1)
    {
      const std::string lvl = this->Name(this->FigureLevel);
      if (!writeSideBySide(panels, (this->Staging / "comparison.png").string(), this->Error))
      {
        return false;
      }
      c.Figures.push_back("comparison.png");
      c.FigureCaptions.push_back("At " + lvl + ": " +
        (this->O.Mesh.empty() ? "truth" : "reference") + " | flat | Gouraud | Phong | VTK");
      const int crop[4] = { this->O.Width / 8, this->O.Height / 4, this->O.Width / 4,
        this->O.Height / 2 };
      if (!writeSideBySide(
            panels, (this->Staging / "comparison_zoom.png").string(), this->Error, crop, 2))
      {
        return false;
      }
      c.Figures.push_back("comparison_zoom.png");
      c.FigureCaptions.push_back(
        "The same, the sphere's lit side enlarged 2x: flat's facets, Gouraud's bands "
        "and lost highlight");
    }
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
  c.Truth = run.O.Mesh.empty()
    ? "the exact sphere and torus ray-cast at every pixel centre through the same camera (first "
      "hit, exact normal; the torus quartic's smallest positive root, isolated by its "
      "derivative's roots and polished), lit by the same equation in double."
    : "no analytic surface exists for a mesh file: the reference is the software pass's per-pixel"
      " Phong of the full mesh (so `pass_phong` at 100 % is the reference itself), and occlusion "
      "contours are where its depth jumps.";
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

  std::cout << "phongshade: "
            << (o.Mesh.empty() ? "built-in scene (sphere + torus, 2 lights)" : o.Mesh) << ", "
            << Selected(o).size() << " methods x " << levels.size() << " levels, " << o.Width << "x"
            << o.Height << (o.Textbook ? ", textbook equation" : ", VTK's equation") << "\n";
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
