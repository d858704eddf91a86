// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: whole Render() of a 1920x1080 window with VTK's built-in Phong (MultiSamples 0,
// and the default MSAA) and with vtkSoftwarePhongPass (1 and 2 threads), plus the pass's own
// CPU time, on spheres of ~20K, ~180K and ~1M triangles. Median of N frames after warm-up.
#include "TerrainScene.h"
#include "vtkPhongOffscreenWindows.h"
#include "vtkSoftwarePhongPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

namespace
{
struct Timing
{
  double Render = 0, CPU = 0, Upload = 0;
  double CPUMin = 0; ///< the least-disturbed frame: this machine is shared
};

/// Median whole-Render() time (and the pass's own times) over `frames` after 2 warm-up frames.
Timing Measure(vtkPolyDataMapper* mapper, int width, int height, int msaa,
  vtkSoftwarePhongPass* pass, int frames, double zoom = 1.0, double distance = 0.0,
  const std::function<void(vtkRenderer*)>& scene = {})
{
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToPhong();
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(30);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  if (scene)
  {
    scene(renderer);
  }
  if (pass)
  {
    renderer->SetPass(pass);
  }
  vtkNew<vtkRenderWindow> window;
  vtkPhongOffscreenWindows::UseSharedDisplay(window);
  window->SetMultiSamples(msaa);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  if (distance > 0) // looking straight at the origin from `distance`, 30° view angle
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, 0, distance);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
    renderer->ResetCameraClippingRange();
  }
  else
  {
    renderer->GetActiveCamera()->Zoom(zoom);
  }
  std::vector<double> render, cpu, upload;
  for (int f = 0; f < frames + 2; ++f)
  {
    const auto t0 = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion(); // llvmpipe draws asynchronously: time the finished frame
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (f >= 2)
    {
      render.push_back(ms);
      cpu.push_back(pass ? pass->GetLastCPUTime() : 0);
      upload.push_back(pass ? pass->GetLastUploadTime() : 0);
    }
  }
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  return { median(render), median(cpu), median(upload), *std::min_element(cpu.begin(), cpu.end()) };
}

/// The frustum and no-normals rows: zoomed into a tenth of a plane's area (the plane filling the
/// square window in both views: the same pixels shaded; the blocks outside the view are not
/// read), and a 1M-triangle sphere with and without point normals (without, each fragment is lit
/// with its triangle's normal, as VTK does).
void CullingRows(bool quick, int height, int frames)
{
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(quick ? 100 : 708, quick ? 100 : 708);
    plane->SetOrigin(-0.5, -0.5, 0);
    plane->SetPoint1(0.5, -0.5, 0);
    plane->SetPoint2(-0.5, 0.5, 0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkSoftwarePhongPass> full, zoomed;
    const int side = height;
    const double fit = 0.5 / std::tan(vtkMath::RadiansFromDegrees(15.0)); // 30° view angle
    const Timing f = Measure(mapper, side, side, 0, full, frames, 0.0, fit);
    const Timing z = Measure(mapper, side, side, 0, zoomed, frames, 0.0, fit * std::sqrt(0.1));
    // The floor: the same pixels shaded from two triangles (no geometry cost at all).
    vtkNew<vtkPlaneSource> square;
    square->SetOrigin(-0.5, -0.5, 0);
    square->SetPoint1(0.5, -0.5, 0);
    square->SetPoint2(-0.5, 0.5, 0);
    vtkNew<vtkPolyDataMapper> squareMapper;
    squareMapper->SetInputConnection(square->GetOutputPort());
    vtkNew<vtkSoftwarePhongPass> two;
    const Timing s2 = Measure(squareMapper, side, side, 0, two, frames, 0.0, fit);
    std::printf("\n%lld-triangle plane filling a %dx%d window: pass CPU %.1f ms for a tenth of "
                "it vs %.1f ms for all of it (ratio %.2f; fastest frames %.2f)\n  zoomed: %s\n",
      static_cast<long long>(2 * (quick ? 100 : 708) * (quick ? 100 : 708)), side, side, z.CPU,
      f.CPU, z.CPU / f.CPU, z.CPUMin / f.CPUMin, zoomed->GetLastStatistics().c_str());
    std::printf("  the same pixels from a 2-triangle square: %.1f ms (%.2f of the full view): "
                "the zoomed frame's floor; beyond it (the geometry's share) the zoomed frame "
                "costs %.2f of the full view's\n",
      s2.CPU, s2.CPU / f.CPU, (z.CPU - s2.CPU) / (f.CPU - s2.CPU));
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(quick ? 100 : 708);
  sphere->SetPhiResolution(quick ? 101 : 707);
  sphere->Update();
  vtkNew<vtkPolyData> bare;
  bare->ShallowCopy(sphere->GetOutput());
  bare->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkPolyDataMapper> with, without;
  with->SetInputConnection(sphere->GetOutputPort());
  without->SetInputData(bare);
  vtkNew<vtkSoftwarePhongPass> a, b;
  const int width = quick ? 640 : 1920;
  const Timing n = Measure(with, width, height, 0, a, frames);
  const Timing o = Measure(without, width, height, 0, b, frames);
  std::printf("%lld-triangle sphere at %dx%d: pass CPU %.1f ms without point normals vs %.1f ms "
              "with them (ratio %.2f; fastest frames %.2f)\n",
    static_cast<long long>(bare->GetNumberOfPolys()), width, height, o.CPU, n.CPU, o.CPU / n.CPU,
    o.CPUMin / n.CPUMin);
}

/// Eight AVX2 lanes against four SSE2 lanes (projection, set-up, coverage), on a 20K-triangle
/// sphere (triangles of tens of pixels) and the 1M-triangle one (mostly below a pixel),
/// alternating runs so both see the same machine load.
void SimdRows(bool quick, int width, int height, int frames)
{
  if (!vtkSoftwarePhongPass::GetUsesAVX2())
  {
    std::printf("\nSIMD: this processor has no AVX2 (or PHONG_NO_AVX2 is set): SSE2 lanes only\n");
    return;
  }
  std::printf("\n");
  for (int theta : quick ? std::vector<int>{ 100 } : std::vector<int>{ 100, 708 })
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(theta);
    sphere->SetPhiResolution(theta + 1 - (theta > 500 ? 2 : 0));
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    Timing t[2][2];
    for (int round = 0; round < 2; ++round)
    {
      for (int avx2 = 0; avx2 < 2; ++avx2)
      {
        vtkSoftwarePhongPass::SetAllowAVX2(avx2 != 0);
        vtkNew<vtkSoftwarePhongPass> p;
        t[round][avx2] = Measure(mapper, width, height, 0, p, frames);
      }
    }
    vtkSoftwarePhongPass::SetAllowAVX2(true);
    const double sse = std::min(t[0][0].CPU, t[1][0].CPU), avx = std::min(t[0][1].CPU, t[1][1].CPU);
    std::printf("%lld-triangle sphere at %dx%d: pass CPU %.1f ms with AVX2 lanes vs %.1f ms with "
                "SSE2 lanes only (ratio %.2f; fastest frames %.1f vs %.1f ms); the same image\n",
      static_cast<long long>(sphere->GetOutput()->GetNumberOfPolys()), width, height, avx, sse,
      avx / sse, std::min(t[0][1].CPUMin, t[1][1].CPUMin),
      std::min(t[0][0].CPUMin, t[1][0].CPUMin));
  }
}

/// Lights left out per block: a 1M-triangle terrain (an elevation-warped plane, whose
/// 64-triangle blocks are patches) lit by four lights, two of them from below, with CullLights
/// on and off (the same image).
void LightRows(bool quick, int width, int height, int frames)
{
  vtkSmartPointer<vtkPolyData> mesh = terrain::Terrain(quick ? 100 : 708, true);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkSoftwarePhongPass> on, off;
  off->CullLightsOff();
  const Timing a = Measure(mapper, width, height, 0, on, frames, 1.0, 0.0, terrain::AddLights);
  const Timing b = Measure(mapper, width, height, 0, off, frames, 1.0, 0.0, terrain::AddLights);
  std::printf("%lld-triangle terrain, 4 lights, %dx%d: pass CPU %.1f ms with lights left out "
              "per block vs %.1f ms without (ratio %.2f; fastest frames %.2f); %lld of %lld "
              "light evaluations left out\n",
    static_cast<long long>(mesh->GetNumberOfPolys()), width, height, a.CPU, b.CPU, a.CPU / b.CPU,
    a.CPUMin / b.CPUMin, static_cast<long long>(on->GetLastNumberOfCulledLightEvaluations()),
    4 * static_cast<long long>(on->GetLastNumberOfFragments()));
}
} // namespace

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
  const int width = quick ? 640 : 1920, height = quick ? 360 : 1080, frames = quick ? 1 : 11;
  if (argc > 1 && !std::strcmp(argv[1], "--culling")) // these rows alone
  {
    CullingRows(false, height, frames);
    LightRows(false, width, height, frames);
    return 0;
  }
  if (argc > 1 && !std::strcmp(argv[1], "--simd"))
  {
    SimdRows(false, width, height, frames);
    return 0;
  }
  const std::vector<int> thetas =
    quick ? std::vector<int>{ 100 } : std::vector<int>{ 100, 300, 708 };
  std::printf("Render benchmark, %dx%d, median of %d frames (ms); VTK on Mesa llvmpipe\n\n", width,
    height, frames);
  std::printf("%10s | %10s %10s | %10s %10s | %9s %9s %9s | %9s %9s\n", "triangles", "VTK MSAA0",
    "VTK MSAA8", "pass 2T", "pass 1T", "CPU 2T", "(min)", "upload", "VTK0/pass", "VTK8/pass");
  for (int theta : thetas)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(theta);
    sphere->SetPhiResolution(theta + 1 - (theta > 500 ? 2 : 0));
    sphere->Update();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    const long long triangles = sphere->GetOutput()->GetNumberOfPolys();
    const Timing vtk0 = Measure(mapper, width, height, 0, nullptr, frames);
    const Timing vtk8 = Measure(mapper, width, height, 8, nullptr, frames);
    Timing pass[2];
    for (int threads : { 1, 2 })
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      vtkNew<vtkSoftwarePhongPass> p;
      pass[threads - 1] = Measure(mapper, width, height, 0, p, frames);
    }
    std::printf("%10lld | %10.1f %10.1f | %10.1f %10.1f | %9.1f %9.1f %9.1f | %9.2f %9.2f\n",
      triangles, vtk0.Render, vtk8.Render, pass[1].Render, pass[0].Render, pass[1].CPU,
      pass[1].CPUMin, pass[1].Upload, vtk0.Render / pass[1].Render, vtk8.Render / pass[1].Render);
  }
  SimdRows(quick, width, height, frames);
  CullingRows(quick, height, frames);
  LightRows(quick, width, height, frames);
  std::printf(
    "\npass = whole Render() with vtkSoftwarePhongPass (per-pixel Phong, VTK-compatible);\n"
    "CPU = its vertex stage + rasterise + shade (median, and the fastest frame);\n"
    "upload = bytes + textures + quad.\n");
  return 0;
}
