// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: ADAPTIVE shading against PHONG and GOURAUD, side by side in one run, at 1920x1080:
// the report's default scene (sphere + torus, key and fill light) at 32 and 64 segments and a
// 1M-triangle sphere. CPU time of the software renderer (vertex stage + decision + rasterise and
// shade; the per-mesh caches are built before timing), the share of pixels ADAPTIVE shades per
// pixel, and max |ADAPTIVE − PHONG| over the HDR image. Window-less (no X needed).
#include "ReportScene.h"
#include "vtkPhongSoftwareRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
using Renderer = vtkPhongSoftwareRenderer;

/// One more than the largest face id of a face-id plane.
std::size_t FaceCount(const std::vector<std::int32_t>& face)
{
  std::int32_t most = -1;
  for (std::int32_t f : face)
  {
    most = std::max(most, f);
  }
  return static_cast<std::size_t>(most + 1);
}

struct Timing
{
  double Ms = 0;
  Renderer::Report Report;
  std::vector<float> Color, Depth;
};

Timing Time(Renderer& software, vtkRenderer* renderer, int w, int h, int shading, int frames)
{
  Renderer::Settings s;
  s.ShadingOverride = shading;
  s.Bytes = false;
  std::vector<double> t;
  Timing out;
  for (int k = 0; k < frames + 2; ++k)
  {
    out.Report = software.Render(renderer, w, h, s);
    if (k >= 2)
    {
      t.push_back(out.Report.SetupMs + out.Report.RasterMs);
    }
  }
  std::sort(t.begin(), t.end());
  out.Ms = t[t.size() / 2];
  out.Color = software.GetFramebuffer().Color;
  out.Depth = software.GetFramebuffer().Depth;
  return out;
}

void AddActor(vtkRenderer* renderer, vtkPolyData* pd)
{
  const phong::report::MaterialSpec m;
  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetInterpolationToPhong();
  p->SetAmbient(m.Ambient);
  p->SetDiffuse(m.Diffuse);
  p->SetSpecular(m.Specular);
  p->SetSpecularPower(m.SpecularPower);
  renderer->AddActor(actor);
}
} // namespace

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int width = quick ? 320 : 1920, height = quick ? 180 : 1080, frames = quick ? 1 : 7;
  const phong::report::ReportScene scene;
  std::printf(
    "Adaptive shading benchmark, %dx%d, VTK-compatible equation, tolerance 0.5/255, median of %d "
    "frames (ms: vertex stage + decision + rasterise and shade)\n\n",
    width, height, frames);
  std::printf("%-22s %9s | %8s %8s %8s | %7s %7s | %10s %10s %10s %10s %7s | %9s %9s\n", "scene",
    "triangles", "Gouraud", "adaptive", "Phong", "A/P", "A/G", "per-pixel", "per-pixel",
    "|G-P|>tol", "in faces", "best/P", "decision", "max|A-P|");
  std::printf("%-22s %9s | %8s %8s %8s | %7s %7s | %10s %10s %10s %10s %7s | %9s %9s\n", "", "",
    "ms", "ms", "ms", "", "", "triangles", "pixels", "pixels", "with it", "", "ms", "x255");
  struct Case
  {
    std::string Name;
    int Segments;
  };
  std::vector<Case> cases = { { "report scene, 32 seg", 32 }, { "report scene, 64 seg", 64 },
    { "sphere, 1M triangles", 0 } };
  if (quick)
  {
    cases.resize(1);
  }
  for (const Case& c : cases)
  {
    vtkNew<vtkRenderer> renderer;
    vtkSmartPointer<vtkPolyData> pd;
    if (c.Segments > 0)
    {
      pd = scene.Tessellate(c.Segments);
    }
    else
    {
      vtkNew<vtkSphereSource> sphere; // 1000 × 500: 998,000 triangles
      sphere->SetThetaResolution(1000);
      sphere->SetPhiResolution(501);
      sphere->SetCenter(0, 0, 0);
      sphere->SetRadius(1.6);
      sphere->Update();
      pd = sphere->GetOutput();
    }
    AddActor(renderer, pd);
    for (const auto& light : scene.Lights())
    {
      renderer->AddLight(light);
    }
    scene.SetupCamera(renderer->GetActiveCamera());
    Renderer software;
    const Timing g = Time(software, renderer, width, height, Renderer::GOURAUD, frames);
    const Timing a = Time(software, renderer, width, height, Renderer::ADAPTIVE, frames);
    const Timing p = Time(software, renderer, width, height, Renderer::PHONG, frames);
    double maxDiff = 0;
    for (std::size_t i = 0; i < a.Color.size(); ++i)
    {
      maxDiff = std::max(maxDiff, double(std::abs(a.Color[i] - p.Color[i])));
    }
    // The floor any per-triangle decision has: pixels where Gouraud itself is off by more
    // than the tolerance must be shaded per pixel, whatever the bound; and with a decision per
    // face (what ADAPTIVE decides on), every pixel of a face holding such a pixel.
    Renderer::Settings ids;
    ids.ShadingOverride = Renderer::PHONG;
    ids.FaceIds = true;
    software.Render(renderer, width, height, ids);
    const std::vector<std::int32_t> face = software.GetFramebuffer().Face;
    std::vector<std::uint8_t> faceNeedsPhong(FaceCount(face), 0);
    std::size_t covered = 0, needPhong = 0, inSuchFaces = 0;
    std::vector<std::uint8_t> pixelNeedsPhong(p.Depth.size(), 0);
    for (std::size_t i = 0; i < p.Depth.size(); ++i)
    {
      if (p.Depth[i] < 1.f)
      {
        ++covered;
        double d = 0;
        for (int k = 0; k < 3; ++k)
        {
          d = std::max(d, double(std::abs(g.Color[3 * i + k] - p.Color[3 * i + k])));
        }
        pixelNeedsPhong[i] = d > 0.5 / 255;
        needPhong += pixelNeedsPhong[i];
        if (pixelNeedsPhong[i] && face[i] >= 0)
        {
          faceNeedsPhong[static_cast<std::size_t>(face[i])] = 1;
        }
      }
    }
    for (std::size_t i = 0; i < p.Depth.size(); ++i)
    {
      inSuchFaces += p.Depth[i] < 1.f && face[i] >= 0 && faceNeedsPhong[std::size_t(face[i])];
    }
    // A perfect per-face decision: Gouraud's frame plus per-pixel shading of that share.
    const double perFace = double(inSuchFaces) / double(std::max<std::size_t>(1, covered));
    const double best = std::min(p.Ms, g.Ms + perFace * (p.Ms - g.Ms));
    const Renderer::Report& r = a.Report;
    const double triShare = double(r.AdaptivePhongTriangles) /
      double(std::max<std::size_t>(1, r.AdaptivePhongTriangles + r.AdaptiveGouraudTriangles));
    const double pixShare = double(r.AdaptivePhongPixels) /
      double(std::max<std::size_t>(1, r.AdaptivePhongPixels + r.AdaptiveGouraudPixels));
    std::printf("%-22s %9zu | %8.2f %8.2f %8.2f | %7.2f %7.2f | %9.1f%% %9.1f%% %9.1f%% "
                "%9.1f%% %7.2f | %9.2f %9.3f\n",
      c.Name.c_str(), r.Triangles, g.Ms, a.Ms, p.Ms, a.Ms / p.Ms, a.Ms / g.Ms, 100 * triShare,
      100 * pixShare, 100.0 * double(needPhong) / double(std::max<std::size_t>(1, covered)),
      100 * perFace, best / p.Ms, r.AdaptiveDecisionMs, 255 * maxDiff);
  }
  std::printf(
    "\nA/P, A/G: adaptive's time over Phong's and Gouraud's; per-pixel: share of the triangles "
    "(of drawn blocks) and of the shaded pixels ADAPTIVE draws per pixel; |G-P|>tol: share of "
    "the covered pixels where Gouraud's own colour is off by more than the tolerance, and "
    "in faces with it: the covered pixels of the faces holding such a pixel (a perfect "
    "per-face decision draws these per pixel, no fewer); best/P: Gouraud's time plus that "
    "share of Phong's extra (or Phong's own, if less), over Phong's; max|A-P| in 1/255 (the "
    "tolerance is 0.5).\n");
  return 0;
}
