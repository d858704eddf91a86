// SPDX-License-Identifier: BSD-3-Clause
#include "ReportMethods.h"

#include "vtkPhongIntensityFilter.h"
#include "vtkPhongOffscreenWindows.h"
#include "vtkSoftwarePhongPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <sstream>

namespace phong
{
namespace report
{
namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Median, min and max of a few timings.
void Summarise(std::vector<double> t, double& median, double& lo, double& hi)
{
  std::sort(t.begin(), t.end());
  median = t.empty() ? 0.0 : t[t.size() / 2];
  lo = t.empty() ? 0.0 : t.front();
  hi = t.empty() ? 0.0 : t.back();
}

/// One window (one multisample setting) with its renderer, actor and mapper.
struct Window
{
  vtkNew<vtkRenderWindow> RenderWindow;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkPolyDataMapper> Mapper;
  bool PointLights = false; ///< lit by ReportScene::Lights(true)
};
}

const std::vector<MethodSpec>& AllMethods()
{
  static const std::vector<MethodSpec> methods = {
    { "filter_flat", MethodSpec::Filter, 0, 0 },
    { "filter_gouraud", MethodSpec::Filter, 1, 0 },
    { "pass_flat", MethodSpec::Pass, 0, 0 },
    { "pass_gouraud", MethodSpec::Pass, 1, 0 },
    { "pass_phong", MethodSpec::Pass, 2, 0 },
    // Gouraud where a bound keeps it within the tolerance of Phong, else per pixel.
    { "pass_adaptive", MethodSpec::Pass, 3, 0, 0.5 / 255 },
    { "pass_adaptive_4", MethodSpec::Pass, 3, 0, 4.0 / 255 },
    { "vtk_flat", MethodSpec::VTK, 0, 0 },
    { "vtk_phong", MethodSpec::VTK, 2, 0 },
    { "vtk_phong_msaa8", MethodSpec::VTK, 2, 8 },
  };
  return methods;
}

const std::vector<MethodSpec>& AreaMethods()
{
  static const std::vector<MethodSpec> methods = []
  {
    std::vector<MethodSpec> out;
    for (const MethodSpec& m : AllMethods())
    {
      MethodSpec point = m;
      point.Name += "_point";
      point.Point = true;
      out.push_back(m);
      out.push_back(point);
    }
    return out;
  }();
  return methods;
}

const std::vector<MethodSpec>& MethodsOf(SceneKind kind)
{
  return kind == SceneKind::Area ? AreaMethods() : AllMethods();
}

std::string ExactName(const std::string& method)
{
  const std::string suffix = "_point";
  const bool point = method.size() > suffix.size() &&
    method.compare(method.size() - suffix.size(), suffix.size(), suffix) == 0;
  return point ? method.substr(0, method.size() - suffix.size()) : method;
}

const MethodSpec* FindMethod(const std::string& name)
{
  for (const MethodSpec& m : AreaMethods())
  {
    if (m.Name == name)
    {
      return &m;
    }
  }
  return nullptr;
}

struct MethodRunner::Internals
{
  const ReportScene& Scene;
  int Width, Height;
  bool VTKEquation;
  int Repetitions;
  vtkNew<vtkCamera> Camera;
  std::map<int, std::unique_ptr<Window>> Windows; ///< by multisample count

  Internals(const ReportScene& scene, int w, int h, bool vtkEquation, int reps)
    : Scene(scene)
    , Width(w)
    , Height(h)
    , VTKEquation(vtkEquation)
    , Repetitions(reps)
  {
    scene.SetupCamera(this->Camera);
  }

  Window& WindowFor(int samples)
  {
    std::unique_ptr<Window>& w = this->Windows[samples];
    if (!w)
    {
      w.reset(new Window);
      vtkPhongOffscreenWindows::UseSharedDisplay(w->RenderWindow);
      w->RenderWindow->SetMultiSamples(samples);
      w->RenderWindow->SetSize(this->Width, this->Height);
      w->RenderWindow->AddRenderer(w->Renderer);
      w->Renderer->SetBackground(0, 0, 0);
      w->Renderer->SetActiveCamera(this->Camera);
      w->Renderer->AutomaticLightCreationOff();
      for (const auto& light : this->Scene.Lights())
      {
        w->Renderer->AddLight(light);
      }
      w->Actor->SetMapper(w->Mapper);
      w->Renderer->AddActor(w->Actor);
    }
    return *w;
  }

  /// The window lit by the scene's lights or (`point`) their point approximation.
  Window& WindowFor(int samples, bool point)
  {
    Window& w = this->WindowFor(samples);
    if (w.PointLights != point)
    {
      w.Renderer->RemoveAllLights();
      for (const auto& light : this->Scene.Lights(point))
      {
        w.Renderer->AddLight(light);
      }
      w.PointLights = point;
    }
    return w;
  }

  /// The actor lit with the report's material (VTK and pass rows).
  void Lit(Window& w, vtkPolyData* mesh, int interpolation, bool specularOnly = false)
  {
    w.Mapper->SetInputData(mesh);
    w.Mapper->ScalarVisibilityOff();
    MaterialSpec m = this->Scene.Material();
    if (specularOnly)
    {
      m.Ambient = m.Diffuse = 0;
    }
    vtkProperty* p = w.Actor->GetProperty();
    p->LightingOn();
    p->SetColor(1, 1, 1);
    p->SetAmbient(m.Ambient);
    p->SetDiffuse(m.Diffuse);
    p->SetSpecular(m.Specular);
    p->SetSpecularPower(m.SpecularPower);
    p->SetSpecularColor(1, 1, 1);
    p->SetInterpolation(interpolation);
  }

  /// The actor showing a PhongColor array as is (filter rows).
  void Unlit(Window& w, vtkPolyData* shaded, bool cellData)
  {
    w.Mapper->SetInputData(shaded);
    w.Mapper->ScalarVisibilityOn();
    w.Mapper->SetScalarMode(
      cellData ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
    w.Mapper->SelectColorArray("PhongColor");
    w.Mapper->SetColorModeToDirectScalars();
    // Unlit, VTK draws (ka + kd) × the colour: the defaults 0 and 1 show it as computed.
    vtkProperty* p = w.Actor->GetProperty();
    p->LightingOff();
    p->SetAmbient(0);
    p->SetDiffuse(1);
    p->SetSpecular(0);
  }

  /// One warm-up frame, then the timed ones: each the whole Render() until the GL work is done.
  void TimeFrames(Window& w, MethodRun& run)
  {
    w.RenderWindow->Render();
    w.RenderWindow->WaitForCompletion();
    std::vector<double> t;
    for (int k = 0; k < this->Repetitions; ++k)
    {
      const auto t0 = Clock::now();
      w.RenderWindow->Render();
      w.RenderWindow->WaitForCompletion();
      t.push_back(Since(t0));
    }
    Summarise(t, run.RenderMs, run.RenderMinMs, run.RenderMaxMs);
  }

  /// The window's pixels as displayed; covered = not the (black) background.
  void Grab(Window& w, MethodRun& run)
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(w.RenderWindow);
    grab->ShouldRerenderOff();
    grab->ReadFrontBufferOff();
    grab->SetInputBufferTypeToRGB();
    grab->Update();
    vtkUnsignedCharArray* px =
      vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
    const std::size_t n = static_cast<std::size_t>(this->Width) * this->Height;
    run.Rgb8.assign(px->GetPointer(0), px->GetPointer(0) + 3 * n);
    if (run.FromHDR)
    {
      return; // the picture came from the pass's float image
    }
    Image& im = run.Picture;
    im.Width = this->Width;
    im.Height = this->Height;
    im.Rgb.resize(3 * n);
    im.Covered.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        im.Rgb[3 * i + c] = run.Rgb8[3 * i + c] / 255.0f;
        im.Covered[i] |= run.Rgb8[3 * i + c] != 0;
      }
    }
  }

  /// The pass's unclamped image, clamped to display units; covered where depth < 1.
  void FromPass(vtkSoftwarePhongPass* pass, Image& im, std::vector<float>* depthOut)
  {
    const std::size_t n = static_cast<std::size_t>(this->Width) * this->Height;
    vtkDataArray* hdr = pass->GetHDRImage()->GetPointData()->GetScalars();
    vtkDataArray* depth = pass->GetDepthImage()->GetPointData()->GetScalars();
    im.Width = this->Width;
    im.Height = this->Height;
    im.Rgb.resize(3 * n);
    im.Covered.assign(n, 0);
    if (depthOut)
    {
      depthOut->resize(n);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(i);
      for (int c = 0; c < 3; ++c)
      {
        im.Rgb[3 * i + c] =
          static_cast<float>(std::min(1.0, std::max(0.0, hdr->GetComponent(id, c))));
      }
      const double z = depth->GetComponent(id, 0);
      im.Covered[i] = z < 1.0;
      if (depthOut)
      {
        (*depthOut)[i] = static_cast<float>(z);
      }
    }
  }

  void RunFilter(const MethodSpec& method, vtkPolyData* mesh, MethodRun& run);
  void RunPass(const MethodSpec& method, vtkPolyData* mesh, MethodRun& run);
};

void MethodRunner::Internals::RunFilter(const MethodSpec& method, vtkPolyData* mesh, MethodRun& run)
{
  vtkNew<vtkPhongIntensityFilter> filter;
  filter->SetInputData(mesh);
  const MaterialSpec m = this->Scene.Material();
  filter->SetAmbient(m.Ambient);
  filter->SetDiffuse(m.Diffuse);
  filter->SetSpecular(m.Specular);
  filter->SetSpecularPower(m.SpecularPower);
  filter->SetShadingMode(method.Shading);
  filter->SetVTKCompatible(this->VTKEquation);
  filter->SetVertexNormalWeightingToAngle();
  filter->SetCamera(this->Camera);
  for (const auto& light : this->Scene.Lights(method.Point))
  {
    filter->AddLight(light);
  }
  std::vector<double> t;
  for (int k = 0; k < this->Repetitions; ++k)
  {
    mesh->Modified(); // a cold execution: normals and intensities
    const auto t0 = Clock::now();
    filter->Update();
    t.push_back(Since(t0));
  }
  Summarise(t, run.PreprocessMs, run.PreprocessMinMs, run.PreprocessMaxMs);
  run.Statistics = filter->GetLastStatistics();
  vtkNew<vtkPolyData> shaded;
  shaded->ShallowCopy(filter->GetOutput());
  Window& w = this->WindowFor(0, method.Point);
  w.Renderer->SetPass(nullptr);
  this->Unlit(w, shaded, method.Shading == 0);
  this->TimeFrames(w, run);
  this->Grab(w, run);
}

void MethodRunner::Internals::RunPass(const MethodSpec& method, vtkPolyData* mesh, MethodRun& run)
{
  Window& w = this->WindowFor(0, method.Point);
  vtkNew<vtkSoftwarePhongPass> pass;
  pass->SetVTKCompatible(this->VTKEquation);
  pass->SetShadingOverride(method.Shading);
  if (method.Shading == vtkSoftwarePhongPass::ADAPTIVE)
  {
    pass->SetAdaptiveTolerance(method.Tolerance);
  }
  this->Lit(w, mesh, VTK_PHONG);
  w.Renderer->SetPass(pass);
  std::vector<double> t;
  for (int k = 0; k < this->Repetitions; ++k)
  {
    mesh->Modified(); // the pass rebuilds its mesh caches
    w.RenderWindow->Render();
    t.push_back(pass->GetLastPreparationTime());
  }
  Summarise(t, run.PreprocessMs, run.PreprocessMinMs, run.PreprocessMaxMs);
  this->TimeFrames(w, run);

  this->FromPass(pass, run.Picture, nullptr);
  run.FromHDR = true;
  run.Statistics = pass->GetLastStatistics();
  if (method.Shading == vtkSoftwarePhongPass::ADAPTIVE)
  {
    run.AdaptiveGouraudPixels = static_cast<long>(pass->GetLastNumberOfAdaptiveGouraudPixels());
    run.AdaptivePhongPixels = static_cast<long>(pass->GetLastNumberOfAdaptivePhongPixels());
  }
  this->Grab(w, run);
  w.Renderer->SetPass(nullptr);
}

MethodRunner::MethodRunner(
  const ReportScene& scene, int width, int height, bool vtkEquation, int repetitions)
  : I(new Internals(scene, width, height, vtkEquation, repetitions))
{
}

MethodRunner::~MethodRunner() = default;

MethodRun MethodRunner::Run(const MethodSpec& method, vtkPolyData* mesh, int segments)
{
  MethodRun run;
  run.Method = method.Name;
  run.Segments = segments;
  run.Triangles = static_cast<long>(mesh->GetNumberOfPolys());
  switch (method.Type)
  {
    case MethodSpec::Filter:
      this->I->RunFilter(method, mesh, run);
      break;
    case MethodSpec::Pass:
      this->I->RunPass(method, mesh, run);
      break;
    case MethodSpec::VTK:
    {
      Window& w = this->I->WindowFor(method.MultiSamples, method.Point);
      w.Renderer->SetPass(nullptr);
      this->I->Lit(w, mesh, method.Shading == 0 ? VTK_FLAT : VTK_PHONG);
      this->I->TimeFrames(w, run); // VTK's own upload happens in the warm-up frame
      this->I->Grab(w, run);
      break;
    }
  }
  return run;
}

MethodRunner::PassImage MethodRunner::RenderPhong(vtkPolyData* mesh, bool specularOnly)
{
  Window& w = this->I->WindowFor(0, false);
  vtkNew<vtkSoftwarePhongPass> pass;
  pass->SetVTKCompatible(this->I->VTKEquation);
  pass->SetShadingOverride(vtkSoftwarePhongPass::PHONG);
  this->I->Lit(w, mesh, VTK_PHONG, specularOnly);
  w.Renderer->SetPass(pass);
  w.RenderWindow->Render();
  PassImage out;
  this->I->FromPass(pass, out.Picture, &out.Depth);
  w.Renderer->SetPass(nullptr);
  return out;
}

std::string MethodRunner::RendererString()
{
  Window& w = this->I->WindowFor(0);
  w.RenderWindow->Render();
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(w.RenderWindow);
  const std::string caps = gl ? gl->ReportCapabilities() : std::string();
  std::istringstream lines(caps);
  for (std::string line; std::getline(lines, line);)
  {
    if (line.find("renderer string") != std::string::npos)
    {
      return line.substr(line.find(':') + 1);
    }
  }
  return "unknown";
}

void MethodRunner::Project(const double world[3], double window[3]) const
{
  const double aspect = static_cast<double>(this->I->Width) / this->I->Height;
  vtkMatrix4x4* m = this->I->Camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  const double p[4] = { world[0], world[1], world[2], 1.0 };
  double c[4];
  m->MultiplyPoint(p, c);
  window[0] = 0.5 * (c[0] / c[3] + 1.0) * this->I->Width;
  window[1] = 0.5 * (c[1] / c[3] + 1.0) * this->I->Height;
  window[2] = 0.5 * (c[2] / c[3] + 1.0);
}

} // namespace report
} // namespace phong
