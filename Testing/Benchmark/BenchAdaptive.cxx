// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (issue 26): ADAPTIVE shading against PHONG and GOURAUD at 1920x1080, per scene and
// per tolerance (0.5, 2 and 8 /255): the report's default scene at 32 and 64 segments, a
// 1M-triangle sphere and a coarse scene of three spheres (BenchAdaptiveScenes.h). CPU time of
// the software renderer (vertex stage + decision + rasterise and shade; the per-mesh caches are
// built before timing), the share of pixels ADAPTIVE shades per pixel, the floors any
// per-pixel and any per-face decision has, and max |ADAPTIVE − PHONG| over the HDR image, which
// must stay within the tolerance (else "EXCEEDS" and exit status 1; the times never fail).
// Then the issue's targets beside the measured ratios. Window-less (no X needed).
//   BenchAdaptive [--quick] [--csv FILE] [--frames N]
#include "BenchAdaptiveScenes.h"
#include "vtkPhongSoftwareRenderer.h"

#include "vtkRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace
{
using Renderer = vtkPhongSoftwareRenderer;
using benchadaptive::BenchScene;

const double Tolerances[] = { 0.5, 2.0, 8.0 }; ///< in 1/255 (AdaptiveTolerance = t / 255)
const std::size_t NumberOfTolerances = sizeof(Tolerances) / sizeof(Tolerances[0]);

struct Options
{
  bool Quick = false;
  int Width = 1920, Height = 1080;
  /// Each configuration (GOURAUD, PHONG, ADAPTIVE per tolerance) has Warmup frames, then
  /// Frames timed frames interleaved with the others' frames, one of each in turn (the machine
  /// is shared: a slow phase hits every configuration alike; switching costs nothing, the
  /// caches are per mesh).
  int Warmup = 2, Frames = 41;
  std::string Csv;
  /// ADAPTIVE's Settings::AdaptiveMinPartPixels and AdaptiveMinInterpolatedShare (negative: the
  /// renderer's defaults), to measure what they trade.
  double PartPixels = -1, MinShare = -1, SavingOverCost = -1;
  bool CullLights = true; ///< Settings::CullLights (--no-cull-lights: off, for PHONG too)
};

bool ParseOptions(int argc, char* argv[], Options& o)
{
  int frames = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--quick")
    {
      o.Quick = true;
    }
    else if (a == "--csv" && i + 1 < argc)
    {
      o.Csv = argv[++i];
    }
    else if (a == "--frames" && i + 1 < argc && (frames = std::atoi(argv[++i])) > 0)
    {
    }
    else if (a == "--part-pixels" && i + 1 < argc)
    {
      o.PartPixels = std::atof(argv[++i]);
    }
    else if (a == "--saving-over-cost" && i + 1 < argc)
    {
      o.SavingOverCost = std::atof(argv[++i]);
    }
    else if (a == "--no-cull-lights")
    {
      o.CullLights = false;
    }
    else if (a == "--min-share" && i + 1 < argc)
    {
      o.MinShare = std::atof(argv[++i]);
    }
    else
    {
      return false;
    }
  }
  // The CTest smoke test: the coarse scene, every tolerance, one frame each, at 960x540, where
  // 8/255 decides per triangle (at 320x180 every tolerance is drawn per pixel without deciding,
  // and the check of max|A-P| would hold trivially). Well under a second.
  if (o.Quick)
  {
    o.Width = 960;
    o.Height = 540;
    o.Warmup = 1;
    o.Frames = 1;
  }
  o.Frames = frames > 0 ? frames : o.Frames;
  return true;
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0;
  }
  std::sort(v.begin(), v.end());
  return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
}

/// One configuration's frames: their times, and the last frame's report.
struct Samples
{
  std::vector<double> Ms, DecisionMs;
  Renderer::Report Report;
};

/// Configuration c of a scene: 0 GOURAUD, 1 PHONG, 2 + i ADAPTIVE at Tolerances[i].
Renderer::Settings ConfigSettings(std::size_t c, const Options& o)
{
  Renderer::Settings s;
  s.AdaptiveMinPartPixels = o.PartPixels >= 0 ? o.PartPixels : s.AdaptiveMinPartPixels;
  s.AdaptiveMinInterpolatedShare = o.MinShare >= 0 ? o.MinShare : s.AdaptiveMinInterpolatedShare;
  s.CullLights = o.CullLights;
  s.AdaptiveMinSavingOverCost =
    o.SavingOverCost >= 0 ? o.SavingOverCost : s.AdaptiveMinSavingOverCost;
  s.ShadingOverride = c == 0 ? Renderer::GOURAUD : c == 1 ? Renderer::PHONG : Renderer::ADAPTIVE;
  s.Bytes = false;
  if (c >= 2)
  {
    s.AdaptiveTolerance = Tolerances[c - 2] / 255.0;
  }
  return s;
}

/// One frame of configuration c, timed or not.
void RunFrame(Renderer& software, vtkRenderer* renderer, const Options& o, std::size_t c,
  bool timed, Samples& out)
{
  out.Report = software.Render(renderer, o.Width, o.Height, ConfigSettings(c, o));
  if (timed)
  {
    out.Ms.push_back(out.Report.SetupMs + out.Report.RasterMs);
    out.DecisionMs.push_back(out.Report.AdaptiveDecisionMs);
  }
}

/// What a scene's tolerances are measured against (rendered once per scene).
struct SceneImages
{
  std::vector<float> Gouraud, Phong, PhongDepth; ///< HDR colour (3 per pixel), window depth
  std::vector<std::int32_t> Face;                ///< the face ADAPTIVE decides on, −1: none
};

double MaxAbsDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double most = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    most = std::max(most, double(std::abs(a[i] - b[i])));
  }
  return a.size() == b.size() ? most : HUGE_VAL;
}

/// The floors any per-triangle decision has at tolerance `tol` (HDR units): the share of the
/// covered pixels where Gouraud itself is off by more than tol (they must be shaded per pixel,
/// whatever the bound), and with a decision per face, the share of covered pixels in the faces
/// holding such a pixel.
struct Floors
{
  double Pixel = 0, Face = 0;
};

Floors ComputeFloors(const SceneImages& img, double tol)
{
  const std::size_t n = img.PhongDepth.size();
  std::int32_t most = -1;
  for (std::int32_t f : img.Face)
  {
    most = std::max(most, f);
  }
  std::vector<std::uint8_t> faceNeedsPhong(static_cast<std::size_t>(most + 1), 0);
  std::vector<std::uint8_t> pixelNeedsPhong(n, 0);
  std::size_t covered = 0, needPhong = 0, inSuchFaces = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (img.PhongDepth[i] < 1.f)
    {
      ++covered;
      double d = 0;
      for (std::size_t k = 0; k < 3; ++k)
      {
        d = std::max(d, double(std::abs(img.Gouraud[3 * i + k] - img.Phong[3 * i + k])));
      }
      pixelNeedsPhong[i] = d > tol;
      needPhong += pixelNeedsPhong[i];
      if (pixelNeedsPhong[i] && img.Face[i] >= 0)
      {
        faceNeedsPhong[static_cast<std::size_t>(img.Face[i])] = 1;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    inSuchFaces += img.PhongDepth[i] < 1.f && img.Face[i] >= 0 &&
      faceNeedsPhong[static_cast<std::size_t>(img.Face[i])];
  }
  const double all = double(std::max<std::size_t>(1, covered));
  return { double(needPhong) / all, double(inSuchFaces) / all };
}

/// One line of the table: a scene at one tolerance.
struct Row
{
  std::string Name;
  BenchScene::Kind What = BenchScene::REPORT;
  int Segments = 0;
  std::size_t Triangles = 0;
  double Tolerance = 0; ///< 1/255
  double GouraudMs = 0, AdaptiveMs = 0, PhongMs = 0, DecisionMs = 0;
  double AdaptivePerPixel = 0; ///< share of ADAPTIVE's shaded pixels drawn per pixel
  Floors Floor;
  double BestMs = 0;  ///< a perfect per-face decision's time
  double MaxDiff = 0; ///< max |ADAPTIVE − PHONG|, HDR units
  bool Exceeds() const { return !(this->MaxDiff <= this->Tolerance / 255.0); }
};

/// The share of the shaded pixels ADAPTIVE drew per pixel.
double PerPixelShare(const Renderer::Report& r)
{
  return double(r.AdaptivePhongPixels) /
    double(std::max<std::size_t>(1, r.AdaptivePhongPixels + r.AdaptiveGouraudPixels));
}

Row MakeRow(const BenchScene& scene, std::size_t t, const std::vector<Samples>& samples,
  const SceneImages& img, double maxDiff)
{
  const Samples& a = samples[2 + t];
  Row row;
  row.Name = scene.Name;
  row.What = scene.What;
  row.Segments = scene.Segments;
  row.Triangles = a.Report.Triangles;
  row.Tolerance = Tolerances[t];
  row.GouraudMs = Median(samples[0].Ms);
  row.PhongMs = Median(samples[1].Ms);
  row.AdaptiveMs = Median(a.Ms);
  row.DecisionMs = Median(a.DecisionMs);
  row.AdaptivePerPixel = PerPixelShare(a.Report);
  row.Floor = ComputeFloors(img, row.Tolerance / 255.0);
  // A perfect per-face decision: Gouraud's frame plus per-pixel shading of that share.
  row.BestMs =
    std::min(row.PhongMs, row.GouraudMs + row.Floor.Face * (row.PhongMs - row.GouraudMs));
  row.MaxDiff = maxDiff;
  return row;
}

/// GOURAUD and PHONG once, ADAPTIVE at each tolerance; the warm-up frames give the images.
std::vector<Row> MeasureScene(const BenchScene& scene, const Options& o)
{
  Renderer software;
  SceneImages img;
  Renderer::Settings ids = ConfigSettings(1, o);
  ids.FaceIds = true; // also builds the per-mesh caches before any timing
  software.Render(scene.Renderer, o.Width, o.Height, ids);
  img.Face = software.GetFramebuffer().Face;
  std::vector<Samples> samples(2 + NumberOfTolerances);
  std::vector<double> maxDiff(NumberOfTolerances, 0);
  for (std::size_t c = 0; c < samples.size(); ++c)
  {
    for (int k = 0; k < o.Warmup; ++k)
    {
      RunFrame(software, scene.Renderer, o, c, false, samples[c]);
    }
    const phong::raster::Framebuffer& fb = software.GetFramebuffer();
    if (c == 0)
    {
      img.Gouraud = fb.Color;
    }
    else if (c == 1)
    {
      img.Phong = fb.Color;
      img.PhongDepth = fb.Depth;
    }
    else
    {
      maxDiff[c - 2] = MaxAbsDifference(fb.Color, img.Phong);
    }
  }
  for (int k = 0; k < o.Frames; ++k)
  {
    for (std::size_t c = 0; c < samples.size(); ++c)
    {
      RunFrame(software, scene.Renderer, o, c, true, samples[c]);
    }
  }
  std::vector<Row> rows;
  for (std::size_t t = 0; t < NumberOfTolerances; ++t)
  {
    rows.push_back(MakeRow(scene, t, samples, img, maxDiff[t]));
  }
  return rows;
}

void PrintHeader(const Options& o)
{
  std::printf("Adaptive shading benchmark, %dx%d, VTK-compatible equation, median of %d frames "
              "after %d warm-up (the configurations' frames interleaved; ms: vertex stage + "
              "decision + rasterise and shade)\n\n",
    o.Width, o.Height, o.Frames, o.Warmup);
  const char* format =
    "%-20s %7s %4s | %7s %7s %7s %5s | %8s | %9s %9s | %7s %6s | %7s %6s | %8s\n";
  std::printf(format, "scene", "tri-", "tol", "Gouraud", "ADAPT.", "Phong", "A/P", "ADAPT.",
    "|G-P|>tol", "in faces", "best", "best/P", "decide", "A-d/P", "max|A-P|");
  std::printf(format, "", "angles", "/255", "ms", "ms", "ms", "", "per-px", "pixels", "with it",
    "ms", "", "ms", "", "x255");
}

void PrintRow(const Row& r)
{
  std::printf("%-20s %7zu %4g | %7.2f %7.2f %7.2f %5.2f | %7.1f%% | %8.1f%% %8.1f%% | %7.2f "
              "%6.2f | %7.2f %6.2f | %8.3f%s\n",
    r.Name.c_str(), r.Triangles, r.Tolerance, r.GouraudMs, r.AdaptiveMs, r.PhongMs,
    r.AdaptiveMs / r.PhongMs, 100 * r.AdaptivePerPixel, 100 * r.Floor.Pixel, 100 * r.Floor.Face,
    r.BestMs, r.BestMs / r.PhongMs, r.DecisionMs, (r.AdaptiveMs - r.DecisionMs) / r.PhongMs,
    255 * r.MaxDiff, r.Exceeds() ? "  EXCEEDS the tolerance" : "");
  std::fflush(stdout);
}

void WriteCsvHeader(std::FILE* csv)
{
  std::fprintf(csv,
    "scene,triangles,width,height,frames,tolerance_x255,gouraud_ms,adaptive_ms,phong_ms,"
    "adaptive_over_phong,adaptive_per_pixel_pct,gouraud_off_by_more_than_tol_pct,"
    "in_faces_with_it_pct,perfect_per_face_ms,perfect_per_face_over_phong,decision_ms,"
    "max_abs_adaptive_minus_phong_x255,within_tolerance\n");
}

void WriteCsvRow(std::FILE* csv, const Row& r, const Options& o)
{
  std::fprintf(csv,
    "\"%s\",%zu,%d,%d,%d,%g,%.3f,%.3f,%.3f,%.4f,%.2f,%.2f,%.2f,%.3f,%.4f,%.3f,%.4f,%s\n",
    r.Name.c_str(), r.Triangles, o.Width, o.Height, o.Frames, r.Tolerance, r.GouraudMs,
    r.AdaptiveMs, r.PhongMs, r.AdaptiveMs / r.PhongMs, 100 * r.AdaptivePerPixel,
    100 * r.Floor.Pixel, 100 * r.Floor.Face, r.BestMs, r.BestMs / r.PhongMs, r.DecisionMs,
    255 * r.MaxDiff, r.Exceeds() ? "no" : "yes");
}

/// One of the issue's timing targets: where it applies, the ratio measured and its limit.
struct Target
{
  const char* Text;
  const char* RatioName;
  double Limit;
  std::function<bool(const Row&)> Applies;
  std::function<double(const Row&)> Ratio;
};

std::vector<Target> IssueTargets()
{
  const auto overPhong = [](const Row& r) { return r.AdaptiveMs / r.PhongMs; };
  return {
    { "ADAPTIVE within 1.1x of the perfect per-face time wherever that is below 0.9x Phong",
      "A/best", 1.1, [](const Row& r) { return r.BestMs < 0.9 * r.PhongMs; },
      [](const Row& r) { return r.AdaptiveMs / r.BestMs; } },
    { "32 segments at 0.5/255: <= 0.6x Phong", "A/P", 0.6,
      [](const Row& r)
      { return r.What == BenchScene::REPORT && r.Segments == 32 && r.Tolerance == 0.5; },
      overPhong },
    { "coarse scene at 8/255: <= 0.5x Phong", "A/P", 0.5,
      [](const Row& r) { return r.What == BenchScene::COARSE && r.Tolerance == 8.0; }, overPhong },
    { "never above 1.05x Phong", "A/P", 1.05, [](const Row&) { return true; }, overPhong },
  };
}

void PrintTargets(const std::vector<Row>& rows)
{
  std::printf("\nIssue 26's targets (informational: the times never fail the run):\n");
  int met = 0, applicable = 0;
  for (const Target& t : IssueTargets())
  {
    std::printf("  %s\n", t.Text);
    bool any = false;
    for (const Row& r : rows)
    {
      if (!t.Applies(r))
      {
        continue;
      }
      any = true;
      const double ratio = t.Ratio(r);
      const bool ok = ratio <= t.Limit;
      met += ok;
      ++applicable;
      std::printf("    %-20s %4g/255: %-6s %5.3f (<= %.2f)  %s\n", r.Name.c_str(), r.Tolerance,
        t.RatioName, ratio, t.Limit, ok ? "met" : "not met");
    }
    if (!any)
    {
      std::printf("    (no row applies)\n");
    }
  }
  std::printf("  %d of %d met\n", met, applicable);
}

void PrintLegend()
{
  std::printf(
    "\nms: median CPU time of a frame (vertex stage + decision + rasterise and shade; the "
    "per-mesh\n  caches are built before timing); GOURAUD and PHONG once per scene, ADAPTIVE per "
    "tolerance.\nA/P: ADAPTIVE's time over PHONG's. ADAPT. per-px: the share of ADAPTIVE's "
    "shaded pixels drawn\n  per pixel (AdaptivePhongPixels / (AdaptivePhongPixels + "
    "AdaptiveGouraudPixels)).\n|G-P|>tol: the per-pixel floor, the share of the covered pixels "
    "where GOURAUD's colour is off\n  PHONG's by more than the tolerance (any scheme shades these "
    "per pixel); in faces with it: the\n  per-face floor, the covered pixels of the faces holding "
    "such a pixel (a perfect per-face\n  decision shades these per pixel, no fewer); with parts a "
    "triangle's interpolant is finer\n  "
    "than Gouraud's, so ADAPTIVE can go below both.\nbest: the "
    "perfect per-face time, Gouraud's ms + that share of (Phong - Gouraud), at most\n  Phong's; "
    "decide: ADAPTIVE's decision time (part of its ms, with the sample); A-d/P: ADAPTIVE's\n  "
    "time without it, over Phong's (what a free decision would give at the same choices).\n"
    "max|A-P|: the largest |ADAPTIVE - PHONG| "
    "over the HDR image, per channel, in 1/255; at most the\n  tolerance, else EXCEEDS (a "
    "correctness failure: exit status 1).\n");
}

/// The scenes, each made when its turn comes (the 1M-triangle sphere is not held longer).
std::vector<std::function<BenchScene()>> Scenes(const Options& o)
{
  std::vector<std::function<BenchScene()>> scenes;
  if (!o.Quick)
  {
    scenes.push_back([] { return benchadaptive::MakeReportScene(32); });
    scenes.push_back([] { return benchadaptive::MakeReportScene(64); });
    scenes.push_back(benchadaptive::MakeMillionTriangleSphere);
  }
  scenes.push_back(benchadaptive::MakeCoarseScene);
  return scenes;
}

} // namespace

int main(int argc, char* argv[])
{
  Options o;
  if (!ParseOptions(argc, argv, o))
  {
    std::fprintf(stderr,
      "usage: %s [--quick] [--csv FILE] [--frames N] [--part-pixels P] [--min-share S] "
      "[--no-cull-lights]\n",
      argv[0]);
    return 2;
  }
  std::FILE* csv = nullptr;
  if (!o.Csv.empty() && !(csv = std::fopen(o.Csv.c_str(), "w")))
  {
    std::perror(o.Csv.c_str());
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  PrintHeader(o);
  if (csv)
  {
    WriteCsvHeader(csv);
  }
  std::vector<Row> rows;
  for (const auto& make : Scenes(o))
  {
    const BenchScene scene = make();
    for (const Row& r : MeasureScene(scene, o))
    {
      PrintRow(r);
      if (csv)
      {
        WriteCsvRow(csv, r, o);
      }
      rows.push_back(r);
    }
  }
  if (csv && std::fclose(csv) != 0)
  {
    std::perror(o.Csv.c_str());
    return 2;
  }
  PrintTargets(rows);
  PrintLegend();
  const long exceeding =
    std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.Exceeds(); });
  std::printf("\nrun time %.1f s\n",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (exceeding > 0)
  {
    std::printf("FAILED: max|ADAPTIVE - PHONG| EXCEEDS the tolerance in %ld row(s)\n", exceeding);
    return 1;
  }
  return 0;
}
