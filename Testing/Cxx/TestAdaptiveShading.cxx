// SPDX-License-Identifier: BSD-3-Clause
// ADAPTIVE shading (vtkSoftwarePhongPass::SetShadingOverride(ADAPTIVE)): over many random scenes
// the HDR image is within the tolerance of PHONG's at every pixel; tolerance 0 gives PHONG's
// image bit for bit; a finely tessellated scene without specular is drawn entirely with
// Gouraud's colours. Runs vtkPhongSoftwareRenderer on a window-less vtkRenderer (no X), and the
// pass's getters in a window when there is one.
#include "vtkPhongOffscreenWindows.h"
#include "vtkPhongSoftwareImageFilter.h"
#include "vtkPhongSoftwareRenderer.h"
#include "vtkSoftwarePhongPass.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace
{
const int W = 200, H = 160;
using Renderer = vtkPhongSoftwareRenderer;

struct Result
{
  std::vector<float> Color, Depth;
  Renderer::Report Report;
};

Result Draw(vtkRenderer* renderer, int shading, double tolerance, bool vtkCompatible, bool blinn,
  bool decideEverywhere = true, double partPixels = 32,
  double savingOverCost = Renderer::Settings().AdaptiveMinSavingOverCost)
{
  Renderer software;
  Renderer::Settings s;
  s.AdaptiveMinPartPixels = partPixels;
  s.AdaptiveMinSavingOverCost = savingOverCost;
  s.ShadingOverride = shading;
  s.AdaptiveTolerance = tolerance;
  s.VTKCompatible = vtkCompatible;
  s.BlinnPhong = blinn;
  if (decideEverywhere) // the bound on every mesh, however fine (else many triangles per pixel:
                        // PHONG)
  {
    s.AdaptiveMaxTrianglesPerPixel = 1e30;
    s.AdaptiveMinInterpolatedShare = 0;
  }
  s.Bytes = false;
  Result r;
  r.Report = software.Render(renderer, W, H, s);
  r.Color = software.GetFramebuffer().Color;
  r.Depth = software.GetFramebuffer().Depth;
  return r;
}

double MaxDifference(const Result& a, const Result& b)
{
  double d = 0;
  for (std::size_t i = 0; i < a.Color.size(); ++i)
  {
    d = std::max(d, double(std::abs(a.Color[i] - b.Color[i])));
  }
  return d;
}

vtkSmartPointer<vtkActor> SphereActor(int theta, int phi, const double centre[3], double radius)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(theta);
  source->SetPhiResolution(phi);
  source->SetCenter(centre[0], centre[1], centre[2]);
  source->SetRadius(radius);
  source->Update();
  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  mapper->SetInputData(source->GetOutput());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

/// A random scene: one or two spheres of 8…512 segments (one with a non-uniform actor scale),
/// shininess 1…1e4, lights of every kind.
struct RandomScene
{
  vtkNew<vtkRenderer> Renderer;
  bool VTKCompatible = true, Blinn = false;
  std::string Describe;

  explicit RandomScene(std::mt19937& rng)
  {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto segments = [&]() { return int(std::round(std::pow(2.0, 3 + 6 * u(rng)))); }; // 8 … 512
    this->VTKCompatible = u(rng) < 0.6;
    this->Blinn = !this->VTKCompatible && u(rng) < 0.5;
    const int s1 = segments(), s2 = segments();
    const double c1[3] = { -0.5, 0, 0 }, c2[3] = { 0.6, 0.2, 0.2 };
    auto a = SphereActor(2 * s1, std::max(3, s1), c1, 0.6);
    auto b = SphereActor(std::max(3, s2), std::max(3, s2 / 2), c2, 0.4);
    b->SetScale(1.0, 1.0 + u(rng), 0.7);
    const double shininess = std::pow(10.0, 4 * u(rng));
    for (vtkActor* actor : { a.Get(), b.Get() })
    {
      vtkProperty* p = actor->GetProperty();
      p->SetInterpolationToPhong();
      p->SetAmbient(0.1);
      p->SetDiffuse(0.3 + 0.5 * u(rng));
      p->SetSpecular(u(rng) < 0.2 ? 0.0 : 0.6 * u(rng));
      p->SetSpecularPower(shininess);
      p->SetDiffuseColor(0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng));
      this->Renderer->AddActor(actor);
    }
    const int kind =
      int(5 * u(rng)); // 0 headlight only, 1 directional, 2 positional, 3 spot, 4 all
    auto addLight = [&](int k)
    {
      vtkNew<vtkLight> l;
      l->SetIntensity(0.5 + 0.5 * u(rng));
      if (k == 0)
      {
        l->SetLightTypeToHeadlight();
      }
      else
      {
        l->SetLightTypeToSceneLight();
        l->SetPosition(4 * u(rng) - 2, 4 * u(rng) - 2, 1 + 2 * u(rng));
        l->SetFocalPoint(u(rng) - 0.5, u(rng) - 0.5, 0);
        if (k >= 2)
        {
          l->PositionalOn();
          l->SetAttenuationValues(1.0, 0.5 * u(rng), 0.3 * u(rng));
          l->SetConeAngle(k == 3 ? 10 + 40 * u(rng) : 90);
          l->SetExponent(1 + 5 * u(rng));
        }
      }
      this->Renderer->AddLight(l);
    };
    if (kind == 4)
    {
      for (int k = 1; k < 4; ++k)
      {
        addLight(k);
      }
    }
    else
    {
      addLight(kind);
    }
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.3 * u(rng), -0.3 * u(rng), 3 + u(rng));
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(40);
    camera->SetClippingRange(1, 8);
    char text[200];
    std::snprintf(text, sizeof text, "segments %d/%d, n %.1f, lights kind %d, %s", s1, s2,
      shininess, kind, this->VTKCompatible ? "VTK" : (this->Blinn ? "Blinn" : "textbook"));
    this->Describe = text;
  }
};
} // namespace

TEST(AdaptiveShading, WithinToleranceOfPhongOverRandomScenes)
{
  std::mt19937 rng(20261215);
  std::size_t gouraud = 0, phong = 0, gouraudPixels = 0, phongPixels = 0, refined = 0, parts = 0;
  double worst = 0; // largest |ADAPTIVE − PHONG| / tolerance seen
  double decisionMs = 0;
  for (int i = 0; i < 60; ++i)
  {
    const double tolerance = (i % 3 == 2 ? 4.0 : 0.5) / 255.0; // the default, and a looser one
    RandomScene scene(rng);
    const Result p =
      Draw(scene.Renderer, Renderer::PHONG, tolerance, scene.VTKCompatible, scene.Blinn);
    // Parts down to a pixel or two on every other scene (at 200x160 few triangles are large
    // enough for the default's 32 pixels a part): the guarantee holds however deep they go.
    const Result a = Draw(scene.Renderer, Renderer::ADAPTIVE, tolerance, scene.VTKCompatible,
      scene.Blinn, true, i % 2 ? 1.0 : 32.0);
    ASSERT_EQ(p.Depth, a.Depth) << scene.Describe;
    const double difference = MaxDifference(a, p);
    EXPECT_LE(difference, tolerance) << scene.Describe;
    worst = std::max(worst, difference / tolerance);
    gouraud += a.Report.AdaptiveGouraudTriangles;
    phong += a.Report.AdaptivePhongTriangles;
    gouraudPixels += a.Report.AdaptiveGouraudPixels;
    refined += a.Report.AdaptiveRefinedTriangles;
    parts += a.Report.AdaptiveInterpolatedParts;
    decisionMs += a.Report.AdaptiveDecisionMs;
    phongPixels += a.Report.AdaptivePhongPixels;
    // Shaded fragments (the visible ones) are at most the rasterised ones (depth-test passes).
    EXPECT_LE(a.Report.AdaptiveGouraudPixels + a.Report.AdaptivePhongPixels, a.Report.Fragments)
      << scene.Describe;
  }
  std::printf("random scenes: %zu triangles interpolated, %zu per pixel, %zu split into parts "
              "(%zu parts interpolated); %zu pixels interpolated, %zu per pixel; decision %.1f ms; "
              "largest |ADAPTIVE - PHONG| = %.3f x tolerance\n",
    gouraud, phong, refined, parts, gouraudPixels, phongPixels, decisionMs, worst);
  EXPECT_GT(gouraud, 0u); // not vacuous
  EXPECT_GT(phong, 0u);
  EXPECT_GT(refined, 0u);
  EXPECT_GT(parts, refined);
  EXPECT_GT(gouraudPixels, 0u);
}

TEST(AdaptiveShading, ToleranceZeroIsPhongBitForBit)
{
  std::mt19937 rng(7);
  for (int i = 0; i < 6; ++i)
  {
    RandomScene scene(rng);
    const Result p = Draw(scene.Renderer, Renderer::PHONG, 0.0, scene.VTKCompatible, scene.Blinn);
    const Result a =
      Draw(scene.Renderer, Renderer::ADAPTIVE, 0.0, scene.VTKCompatible, scene.Blinn);
    ASSERT_EQ(p.Color.size(), a.Color.size());
    EXPECT_EQ(0, std::memcmp(p.Color.data(), a.Color.data(), p.Color.size() * sizeof(float)))
      << scene.Describe;
    EXPECT_EQ(a.Report.AdaptiveGouraudTriangles, 0u);
  }
}

/// Many triangles per pixel: drawn per pixel without a decision (PHONG's image bit for bit).
TEST(AdaptiveShading, DenseMeshSkipsTheDecision)
{
  vtkNew<vtkRenderer> renderer;
  const double c[3] = { 0, 0, 0 };
  renderer->AddActor(SphereActor(400, 200, c, 1.0)); // 159,200 triangles on 32,000 pixels
  renderer->GetActiveCamera()->SetPosition(0, 0, 4);
  renderer->GetActiveCamera()->SetClippingRange(1, 8);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(1, 1, 3);
  renderer->AddLight(light);
  const Result p = Draw(renderer, Renderer::PHONG, 0.5 / 255, true, false, false);
  const Result a = Draw(renderer, Renderer::ADAPTIVE, 0.5 / 255, true, false, false);
  EXPECT_EQ(a.Report.AdaptiveGouraudTriangles, 0u);
  EXPECT_GT(a.Report.AdaptivePhongTriangles, 0u);
  EXPECT_EQ(a.Report.AdaptiveDecisionMs, 0.0);
  EXPECT_EQ(0, std::memcmp(p.Color.data(), a.Color.data(), p.Color.size() * sizeof(float)));
}

/// With the default settings a sample decides whether the decision can pay: a coarse, shiny
/// sphere (little of it within the tolerance) is drawn per pixel without deciding, PHONG's image
/// bit for bit; a finer diffuse one is decided, and partly interpolated.
TEST(AdaptiveShading, ASampleDecidesWhetherToDecide)
{
  // A shiny coarse sphere at a tolerance nothing but per-pixel shading meets (the sample's share
  // is too small: PHONG bit for bit); the same at 2/255, whose triangles the bound rejects whole
  // but whose parts it accepts, decided when the predicted saving need not exceed the cost; a
  // dull finer one at 8/255, mostly whole triangles. Whatever is chosen is within the tolerance.
  struct Case
  {
    bool Shiny;
    double Tolerance;
    double SavingOverCost;
    bool Decides;
  };
  const double byDefault = Renderer::Settings().AdaptiveMinSavingOverCost;
  for (const Case& c : { Case{ true, 0.01 / 255, 0.0, false }, Case{ true, 2.0 / 255, 0.0, true },
         Case{ true, 2.0 / 255, byDefault, false }, Case{ false, 8.0 / 255, 0.0, true } })
  {
    vtkNew<vtkRenderer> renderer;
    const double centre[3] = { 0, 0, 0 };
    vtkSmartPointer<vtkActor> actor =
      SphereActor(c.Shiny ? 24 : 56, c.Shiny ? 12 : 28, centre, 1.0);
    actor->GetProperty()->SetSpecular(c.Shiny ? 0.6 : 0.0);
    actor->GetProperty()->SetSpecularPower(40);
    renderer->AddActor(actor);
    renderer->GetActiveCamera()->SetPosition(0, 0, 4);
    renderer->GetActiveCamera()->SetClippingRange(1, 8);
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(1, 1, 3);
    renderer->AddLight(light);
    const Result p = Draw(renderer, Renderer::PHONG, c.Tolerance, true, false, false);
    const Result a =
      Draw(renderer, Renderer::ADAPTIVE, c.Tolerance, true, false, false, 32, c.SavingOverCost);
    const std::string what = (c.Shiny ? "shiny, tolerance " : "dull, tolerance ") +
      std::to_string(255 * c.Tolerance) + "/255, saving over cost " +
      std::to_string(c.SavingOverCost);
    EXPECT_GT(a.Report.AdaptiveDecisionMs, 0.0) << "the sample ran: " << what;
    EXPECT_LE(MaxDifference(a, p), c.Tolerance) << what;
    if (!c.Decides) // (at 200x160 the shiny sphere's parts cover too few pixels to pay)
    {
      EXPECT_EQ(a.Report.AdaptiveGouraudTriangles + a.Report.AdaptiveRefinedTriangles, 0u) << what;
      EXPECT_EQ(0, std::memcmp(p.Color.data(), a.Color.data(), p.Color.size() * sizeof(float)))
        << what;
      continue;
    }
    // (at 200x160 the shiny sphere's triangles are small: parts of 32 pixels or more only)
    EXPECT_GT(4 * a.Report.AdaptiveGouraudPixels, a.Report.AdaptivePhongPixels) << what;
    if (c.Shiny)
    {
      EXPECT_GT(a.Report.AdaptiveRefinedTriangles, 0u) << what;
      EXPECT_GT(a.Report.AdaptiveInterpolatedParts, a.Report.AdaptiveRefinedTriangles) << what;
    }
    else
    {
      EXPECT_GT(a.Report.AdaptiveGouraudTriangles, 0u) << what;
    }
  }
}

/// A finely tessellated cap lit from outside by a directional and a positional light, no
/// specular: every triangle is within the tolerance, so all of it is drawn with Gouraud's colours.
TEST(AdaptiveShading, NoSpecularFineTessellationIsAllGouraud)
{
  for (bool vtkCompatible : { true, false })
  {
    vtkNew<vtkSphereSource> cap;
    cap->SetThetaResolution(256);
    cap->SetPhiResolution(128);
    cap->SetEndPhi(60);
    cap->Update();
    vtkNew<vtkOpenGLPolyDataMapper> mapper;
    mapper->SetInputData(cap->GetOutput());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetInterpolationToPhong();
    actor->GetProperty()->SetSpecular(0.0);
    actor->GetProperty()->SetDiffuse(0.8);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    vtkNew<vtkLight> key, fill;
    key->SetLightTypeToSceneLight();
    key->SetPosition(0.2, 0.1, 3);
    key->SetFocalPoint(0, 0, 0);
    fill->SetLightTypeToSceneLight();
    fill->PositionalOn();
    fill->SetPosition(-0.5, 0.3, 4);
    fill->SetFocalPoint(0, 0, 0);
    fill->SetConeAngle(90);
    fill->SetAttenuationValues(1, 0.1, 0.05);
    fill->SetIntensity(0.5);
    renderer->AddLight(key);
    renderer->AddLight(fill);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 2.5);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetClippingRange(0.5, 5);
    const Result a = Draw(renderer, Renderer::ADAPTIVE, 0.5 / 255.0, vtkCompatible, false);
    const Result p = Draw(renderer, Renderer::PHONG, 0.5 / 255.0, vtkCompatible, false);
    EXPECT_GT(a.Report.AdaptiveGouraudTriangles, 60000u);
    EXPECT_EQ(a.Report.AdaptivePhongTriangles, 0u);
    EXPECT_EQ(a.Report.AdaptivePhongPixels, 0u);
    EXPECT_GT(a.Report.AdaptiveGouraudPixels, 10000u);
    EXPECT_LE(MaxDifference(a, p), 0.5 / 255.0);
  }
}

/// The pass in a window: the override's new value, the tolerance and the counters.
TEST(AdaptiveShading, PassGettersInAWindow)
{
  if (!std::getenv("DISPLAY"))
  {
    GTEST_SKIP() << "no X display";
  }
  vtkNew<vtkRenderWindow> window;
  vtkPhongOffscreenWindows::UseSharedDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetSize(W, H);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  const double c[3] = { 0, 0, 0 };
  auto actor = SphereActor(64, 32, c, 1.0);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(30);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  vtkNew<vtkSoftwarePhongPass> pass;
  pass->SetShadingOverride(vtkSoftwarePhongPass::ADAPTIVE);
  EXPECT_EQ(pass->GetShadingOverride(), 3);
  EXPECT_DOUBLE_EQ(pass->GetAdaptiveTolerance(), 0.5 / 255.0);
  renderer->SetPass(pass);
  window->Render();
  EXPECT_GT(
    pass->GetLastNumberOfAdaptiveGouraudTriangles() + pass->GetLastNumberOfAdaptivePhongTriangles(),
    0);
  EXPECT_GT(
    pass->GetLastNumberOfAdaptiveGouraudPixels() + pass->GetLastNumberOfAdaptivePhongPixels(), 0);
  // A coarse shiny sphere filling the window at a loose tolerance: triangles split into parts,
  // and none with parts off.
  EXPECT_DOUBLE_EQ(pass->GetAdaptiveMinPartPixels(), 32.0);
  renderer->RemoveAllViewProps();
  auto coarse = SphereActor(24, 12, c, 1.0);
  coarse->GetProperty()->SetSpecular(0.5);
  coarse->GetProperty()->SetSpecularPower(20);
  renderer->AddActor(coarse);
  renderer->ResetCamera();
  window->SetSize(800, 600);
  pass->SetAdaptiveTolerance(4.0 / 255);
  window->Render();
  EXPECT_GT(pass->GetLastNumberOfAdaptiveRefinedTriangles(), 0);
  EXPECT_GT(pass->GetLastNumberOfAdaptiveInterpolatedParts(),
    pass->GetLastNumberOfAdaptiveRefinedTriangles());
  pass->SetAdaptiveMinPartPixels(0);
  window->Render();
  EXPECT_EQ(pass->GetLastNumberOfAdaptiveRefinedTriangles(), 0);
  EXPECT_EQ(pass->GetLastNumberOfAdaptiveInterpolatedParts(), 0);
  renderer->SetPass(nullptr);
}

/// The image filter's ShadingMode 3 is ADAPTIVE: within its tolerance of ShadingMode 2, some
/// faces interpolated (a diffuse-only fine sphere), Phong's image at tolerance 0; a non-finite
/// tolerance is an error.
TEST(AdaptiveShading, SoftwareImageFilterShadingMode3)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(96); // ~9K triangles: large enough for a decision to pay
  sphere->SetPhiResolution(48);
  auto image = [&](int mode, double tolerance)
  {
    vtkNew<vtkPhongSoftwareImageFilter> f;
    f->SetInputConnection(sphere->GetOutputPort());
    f->SetWidth(640);
    f->SetHeight(480);
    f->SetCameraPosition(0, -3, 1);
    f->SetCameraViewUp(0, 0, 1);
    f->SetSpecular(0);
    f->SetShadingMode(mode);
    f->SetAdaptiveTolerance(tolerance);
    f->Update();
    vtkSmartPointer<vtkDataArray> hdr = f->GetOutput()->GetPointData()->GetArray("PhongIntensity");
    return hdr;
  };
  vtkSmartPointer<vtkDataArray> phong = image(2, 0.5 / 255), adaptive = image(3, 0.5 / 255),
                                exact = image(3, 0);
  ASSERT_TRUE(phong && adaptive && exact);
  double maxDiff = 0, maxExact = 0;
  vtkIdType differ = 0;
  for (vtkIdType i = 0; i < phong->GetNumberOfValues(); ++i)
  {
    const double d =
      std::fabs(adaptive->GetVariantValue(i).ToDouble() - phong->GetVariantValue(i).ToDouble());
    maxDiff = std::max(maxDiff, d);
    differ += d > 0;
    maxExact = std::max(maxExact,
      std::fabs(exact->GetVariantValue(i).ToDouble() - phong->GetVariantValue(i).ToDouble()));
  }
  EXPECT_LE(maxDiff, 0.5 / 255);
  std::printf("adaptive vs Phong: %lld values differ, max %.3g (x255)\n",
    static_cast<long long>(differ), 255 * maxDiff);
  EXPECT_GT(differ, 1000) << "faces drawn with Gouraud's colours";
  EXPECT_EQ(maxExact, 0.0);
  vtkNew<vtkPhongSoftwareImageFilter> bad;
  bad->SetInputConnection(sphere->GetOutputPort());
  bad->SetShadingMode(3);
  bad->SetAdaptiveTolerance(std::numeric_limits<double>::quiet_NaN());
  vtkNew<vtkCallbackCommand> quiet; // the error is expected
  quiet->SetCallback(
    [](vtkObject*, unsigned long, void* errors, void*) { ++*static_cast<int*>(errors); });
  int errors = 0;
  quiet->SetClientData(&errors);
  bad->AddObserver(vtkCommand::ErrorEvent, quiet);
  bad->Update();
  EXPECT_EQ(errors, 1);
}
