// SPDX-License-Identifier: BSD-3-Clause
// Shared by the pass's render tests: a scene rendered by VTK's OpenGL2 and by the pass in
// fresh windows, and the strict comparison (vtkPhongImageDifference). Needs an X server.
#ifndef PassTestUtil_h
#define PassTestUtil_h

#include "vtkPhongImageDifference.h"
#include "vtkPhongOffscreenWindows.h"
#include "vtkSoftwarePhongPass.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace
{
const int W = 320, H = 240;

/// Every test here opens an X window (VTK's X11 build): skip, saying why, when there is none.
class RenderTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    if (!std::getenv("DISPLAY"))
    {
      GTEST_SKIP() << "needs an X server: run under xvfb-run -a (run.sh test does)";
    }
  }
};

/// Renders a scene in a fresh window, with VTK's lighting or with the pass.
vtkSmartPointer<vtkImageData> Render(const std::function<void(vtkRenderer*)>& scene,
  vtkSoftwarePhongPass* pass, vtkRenderWindow* keep = nullptr, double zoom = 1.3)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.15, 0.2);
  scene(renderer);
  vtkSmartPointer<vtkRenderWindow> window = keep ? keep : vtkRenderWindow::New();
  if (!keep)
  {
    window->Delete(); // the smart pointer holds it
  }
  vtkPhongOffscreenWindows::UseSharedDisplay(window); // one X connection for the process
  window->SetMultiSamples(0);                         // like with like: no MSAA on VTK's side
  window->SetSize(W, H);
  window->AddRenderer(renderer);
  if (pass)
  {
    renderer->SetPass(pass);
  }
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(zoom);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->Update();
  vtkSmartPointer<vtkImageData> image = grab->GetOutput();
  return image;
}

/// The text of every warning `object` emits from now on (kept alive by the object's observer).
const std::vector<std::string>& RecordWarnings(vtkObject* object)
{
  struct Recorder : vtkCommand
  {
    std::vector<std::string> Texts;
    void Execute(vtkObject*, unsigned long, void* text) override
    {
      this->Texts.push_back(static_cast<const char*>(text));
    }
  };
  auto* recorder = new Recorder;
  object->AddObserver(vtkCommand::WarningEvent, recorder);
  recorder->Delete(); // the observer holds it
  return recorder->Texts;
}

struct Comparison
{
  double Within = 0;
  int Interior = 0, Max = 0;
  vtkIdType Mismatches = 0, Covered = 0;
};

Comparison Compare(vtkImageData* ours, vtkImageData* vtk)
{
  vtkNew<vtkPhongImageDifference> d;
  d->SetInputData(0, ours);
  d->SetInputData(1, vtk);
  d->SetBackground(26, 38, 51); // 0.1, 0.15, 0.2 as an 8-bit framebuffer holds it
  d->Update();
  return { d->GetFractionWithinTolerance(), d->GetMaximumInteriorDifference(),
    d->GetMaximumDifference(), d->GetNumberOfCoverageMismatches(), d->GetNumberOfCoveredPixels() };
}

/// Our VTK-compatible per-pixel Phong against VTK's OpenGL2 (which lights per fragment); with
/// FROM_PROPERTY, the pass's defaults as they are.
void ExpectMatchesVTK(const char* name, const std::function<void(vtkRenderer*)>& scene,
  int shading = vtkSoftwarePhongPass::PHONG, double minCovered = 0.1, double zoom = 1.3,
  vtkSoftwarePhongPass* usePass = nullptr)
{
  vtkSmartPointer<vtkImageData> vtk = Render(scene, nullptr, nullptr, zoom);
  vtkNew<vtkSoftwarePhongPass> pass;
  pass->SetShadingOverride(shading);
  vtkSmartPointer<vtkImageData> ours =
    Render(scene, usePass ? usePass : pass.GetPointer(), nullptr, zoom);
  const Comparison c = Compare(ours, vtk);
  if (const char* folder = std::getenv("PHONGSHADING_TEST_IMAGES")) // to look at a failure
  {
    for (int k = 0; k < 2; ++k)
    {
      vtkNew<vtkPNGWriter> png;
      png->SetInputData(k ? ours : vtk);
      png->SetFileName((std::string(folder) + "/" + name + (k ? "-pass.png" : "-vtk.png")).c_str());
      png->Write();
    }
  }
  std::printf("[%s] covered %lld, within 2/255: %.4f%%, max interior diff %d/255, max diff %d/255, "
              "coverage mismatches %lld\n",
    name, static_cast<long long>(c.Covered), 100 * c.Within, c.Interior, c.Max,
    static_cast<long long>(c.Mismatches));
  EXPECT_GT(c.Covered, minCovered * W * H);
  EXPECT_GE(c.Within, 0.99) << name;
  EXPECT_LE(c.Interior, 8) << name;
}
} // namespace

#endif
