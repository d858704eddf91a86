// SPDX-License-Identifier: BSD-3-Clause
// The software renderer far from the origin and at extreme scales (camera-relative rendering),
// VTK's per-fragment "Gouraud" under VTKCompatible, and meshes with non-finite points. Runs
// vtkPhongSoftwareRenderer on a window-less vtkRenderer (no X needed), as
// vtkPhongSoftwareImageFilter does; the pass's warning needs a window (skipped without X).
#include "TerrainScene.h"
#include "vtkPhongOffscreenWindows.h"
#include "vtkPhongSoftwareRenderer.h"
#include "vtkSoftwarePhongPass.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace
{
const int W = 240, H = 180;

/// Two spheres (double points), a positional light and a spot light, the camera looking at them:
/// all placed at `offset` + `scale` × the unit scene. With `actorOffset` the points stay at the
/// origin and the actors carry the offset (the model-matrix path).
void AddScene(vtkRenderer* r, const double offset[3], double scale, bool actorOffset)
{
  auto at = [&](double x, double y, double z, double* out)
  {
    const double p[3] = { x, y, z };
    for (int k = 0; k < 3; ++k)
    {
      out[k] = (actorOffset ? 0.0 : offset[k]) + scale * p[k];
    }
  };
  const double spheres[2][4] = { { -0.45, 0, 0, 0.5 }, { 0.55, 0.1, 0.3, 0.35 } };
  for (const double* s : spheres)
  {
    vtkNew<vtkSphereSource> source;
    source->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    source->SetThetaResolution(40);
    source->SetPhiResolution(20);
    double c[3];
    at(s[0], s[1], s[2], c);
    source->SetCenter(c);
    source->SetRadius(scale * s[3]);
    vtkNew<vtkOpenGLPolyDataMapper> mapper; // concrete: no object factory needed
    mapper->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetInterpolationToPhong();
    actor->GetProperty()->SetSpecular(0.5);
    actor->GetProperty()->SetSpecularPower(40);
    if (actorOffset)
    {
      actor->SetPosition(offset[0], offset[1], offset[2]);
    }
    r->AddActor(actor);
  }
  vtkNew<vtkLight> point, spot;
  for (vtkLight* l : { point.Get(), spot.Get() })
  {
    l->SetLightTypeToSceneLight();
    l->PositionalOn();
  }
  auto world = [&](double x, double y, double z, double* out) { // lights: always offset
    const double p[3] = { x, y, z };
    for (int k = 0; k < 3; ++k)
    {
      out[k] = offset[k] + scale * p[k];
    }
  };
  double p[3], f[3];
  world(-1, 1.2, 2, p);
  world(0, 0, 0, f);
  point->SetPosition(p);
  point->SetFocalPoint(f);
  point->SetConeAngle(90);
  world(1.2, -0.4, 2, p);
  world(0.5, 0, 0, f);
  spot->SetPosition(p);
  spot->SetFocalPoint(f);
  spot->SetConeAngle(20);
  spot->SetExponent(3);
  spot->SetDiffuseColor(0.6, 0.8, 1.0);
  r->AddLight(point);
  r->AddLight(spot);
  vtkCamera* camera = r->GetActiveCamera();
  camera->SetPosition(offset[0], offset[1], offset[2] + 4 * scale);
  camera->SetFocalPoint(offset);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  camera->SetClippingRange(2 * scale, 6 * scale);
}

struct Image
{
  std::vector<float> Color, Depth;
};

Image Render(const double offset[3], double scale, bool actorOffset, bool vtkCompatible)
{
  vtkNew<vtkRenderer> renderer;
  AddScene(renderer, offset, scale, actorOffset);
  vtkPhongSoftwareRenderer software;
  vtkPhongSoftwareRenderer::Settings settings;
  settings.VTKCompatible = vtkCompatible;
  const vtkPhongSoftwareRenderer::Report report = software.Render(renderer, W, H, settings);
  EXPECT_EQ(report.RenderedActors, 2);
  const phong::raster::Framebuffer& fb = software.GetFramebuffer();
  return { fb.Color, fb.Depth };
}

struct Difference
{
  double MaxColor = 0; ///< over pixels both images cover
  int Mismatches = 0;  ///< pixels covered in one image only
  int Covered = 0;
};

Difference Compare(const Image& a, const Image& b)
{
  Difference d;
  for (std::size_t i = 0; i < a.Depth.size(); ++i)
  {
    const bool ca = a.Depth[i] < 1.f, cb = b.Depth[i] < 1.f;
    d.Covered += ca && cb;
    d.Mismatches += ca != cb;
    for (int k = 0; k < 3 && ca && cb; ++k)
    {
      const double e = std::fabs(double(a.Color[3 * i + k]) - double(b.Color[3 * i + k]));
      d.MaxColor =
        std::isfinite(e) ? std::max(d.MaxColor, e) : std::numeric_limits<double>::infinity();
    }
  }
  return d;
}
} // namespace

TEST(PassPrecision, FarFromTheOriginAndScaledImagesEqualTheOriginImage)
{
  const double origin[3] = { 0, 0, 0 };
  struct Case
  {
    const char* Name;
    double Offset[3], Scale;
    bool ActorOffset;
  };
  const Case cases[] = {
    { "translated 1e4", { 1e4, -1e4, 1e4 }, 1, false },
    { "translated 1e6", { 1e6, -1e6, 1e6 }, 1, false },
    { "translated 1e8", { 1e8, -1e8, 1e8 }, 1, false },
    { "actor at 1e8", { 1e8, 1e8, -1e8 }, 1, true },
    { "scaled 1e-6", { 0, 0, 0 }, 1e-6, false },
    { "scaled 1e6", { 0, 0, 0 }, 1e6, false },
    { "1e-6 object near 1e4", { 1e4, -1e4, 1e4 }, 1e-6, false },
  };
  for (bool vtkCompatible : { true, false })
  {
    const Image reference = Render(origin, 1, false, vtkCompatible);
    for (const Case& c : cases)
    {
      const Image image = Render(c.Offset, c.Scale, c.ActorOffset, vtkCompatible);
      const Difference d = Compare(image, reference);
      std::printf(
        "[%s, %s] covered %d, coverage mismatches %d, max colour difference %.3g (x255 = %.3f)\n",
        c.Name, vtkCompatible ? "VTK" : "textbook", d.Covered, d.Mismatches, d.MaxColor,
        255 * d.MaxColor);
      EXPECT_GT(d.Covered, W * H / 6) << c.Name;
      EXPECT_LE(d.MaxColor, 1.0 / 255) << c.Name;
      EXPECT_LE(d.Mismatches, 0) << c.Name;
    }
  }
}

namespace
{
/// A lit sphere alone (Gouraud property, point normals, a positional light), as the renderer draws
/// it; with `direct`, cell scalars are colours as they are.
std::vector<float> RenderSphere(vtkPolyData* pd, const vtkPhongSoftwareRenderer::Settings& settings,
  vtkPhongSoftwareRenderer::Report* report = nullptr, bool direct = false)
{
  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  if (direct)
  {
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToGouraud();
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(30);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOn();
  light->SetPosition(1, 1, 2);
  renderer->AddLight(light);
  renderer->GetActiveCamera()->SetPosition(0.3, 0.2, 3);
  renderer->ResetCameraClippingRange();
  vtkPhongSoftwareRenderer software;
  const vtkPhongSoftwareRenderer::Report r = software.Render(renderer, W, H, settings);
  if (report)
  {
    *report = r;
  }
  return software.GetFramebuffer().Color;
}

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(32);
  source->SetPhiResolution(16);
  source->Update();
  return source->GetOutput();
}
} // namespace

TEST(PassPrecision, GouraudPropertiesAreLitPerPixelWhenVTKCompatible)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  vtkPhongSoftwareRenderer::Settings settings; // VTKCompatible, FROM_PROPERTY: the defaults
  const std::vector<float> fromProperty = RenderSphere(sphere, settings);
  settings.ShadingOverride = vtkPhongSoftwareRenderer::PHONG;
  EXPECT_EQ(fromProperty, RenderSphere(sphere, settings)) << "VTK's Gouraud is per fragment";
  settings.ShadingOverride = vtkPhongSoftwareRenderer::GOURAUD;
  const std::vector<float> gouraud = RenderSphere(sphere, settings);
  EXPECT_NE(fromProperty, gouraud) << "the override still gives true Gouraud";
  // The textbook equation keeps the property's true Gouraud.
  settings.VTKCompatible = false;
  const std::vector<float> textbookGouraud = RenderSphere(sphere, settings);
  settings.ShadingOverride = vtkPhongSoftwareRenderer::FROM_PROPERTY;
  EXPECT_EQ(RenderSphere(sphere, settings), textbookGouraud);
}

TEST(PassPrecision, FacesTouchingANonFinitePointAreSkippedTheRestDrawn)
{
  // A point away from the bounds' extremes (so both meshes have the same centre).
  const vtkIdType bad = 2 + 32 * 5 + 3;
  vtkSmartPointer<vtkPolyData> holed = Sphere();
  vtkNew<vtkIdList> cells;
  holed->BuildLinks();
  holed->GetPointCells(bad, cells);
  ASSERT_GT(cells->GetNumberOfIds(), 0);
  for (vtkIdType i = 0; i < cells->GetNumberOfIds(); ++i)
  {
    holed->DeleteCell(cells->GetId(i));
  }
  holed->RemoveDeletedCells();
  vtkPhongSoftwareRenderer::Settings settings;
  const std::vector<float> expected = RenderSphere(holed, settings);
  for (double value :
    { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    vtkSmartPointer<vtkPolyData> sphere = Sphere();
    vtkNew<vtkPoints> points;
    points->DeepCopy(sphere->GetPoints());
    points->SetPoint(bad, value, 0.2, 0.1);
    sphere->SetPoints(points);
    vtkPhongSoftwareRenderer::Report report;
    const std::vector<float> image = RenderSphere(sphere, settings, &report);
    EXPECT_EQ(report.RenderedActors, 1);
    EXPECT_EQ(report.SkippedProps, 0);
    EXPECT_EQ(report.SkippedFaces, static_cast<std::size_t>(cells->GetNumberOfIds()));
    EXPECT_EQ(image, expected) << "the other faces, as drawn without the bad ones";
    EXPECT_TRUE(std::all_of(image.begin(), image.end(), [](float c) { return std::isfinite(c); }));
  }
}

TEST(PassPrecision, ThePassWarnsOnceWithTheNumberOfSkippedFaces)
{
  if (!std::getenv("DISPLAY"))
  {
    GTEST_SKIP() << "needs an X server: run under xvfb-run -a (run.sh test does)";
  }
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  sphere->GetPoints()->SetPoint(40, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  vtkNew<vtkIdList> cells;
  sphere->BuildLinks();
  sphere->GetPointCells(40, cells);
  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  mapper->SetInputData(sphere);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkSoftwarePhongPass> pass;
  renderer->SetPass(pass);
  struct Seen
  {
    int Warnings = 0;
    std::string Text;
  } seen;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&seen);
  cb->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* text)
    {
      auto* s = static_cast<Seen*>(client);
      ++s->Warnings;
      s->Text = static_cast<const char*>(text);
    });
  pass->AddObserver(vtkCommand::WarningEvent, cb);
  vtkNew<vtkRenderWindow> window;
  vtkPhongOffscreenWindows::UseSharedDisplay(window);
  window->SetSize(W, H);
  window->AddRenderer(renderer);
  renderer->GetActiveCamera()->SetPosition(0, 0, 3);
  renderer->ResetCameraClippingRange();
  window->Render();
  window->Render();
  EXPECT_EQ(seen.Warnings, 1);
  EXPECT_NE(seen.Text.find("Skipped " + std::to_string(cells->GetNumberOfIds()) + " face"),
    std::string::npos)
    << seen.Text;
  EXPECT_EQ(pass->GetNumberOfRenderedProps(), 1);
  EXPECT_GT(pass->GetLastNumberOfTriangles(), 0);
}

TEST(PassPrecision, WithoutPointNormalsSharedVerticesGiveTheCornerPathsImage)
{
  // Without point normals each fragment takes its triangle's plane. Drawn with shared vertices
  // and one normal per triangle (no per-frame corner copies); white cell colours force the
  // per-corner path for the same lighting: the two images differ only by the ulps of
  // interpolating a white colour (weights summing to 1 within rounding).
  vtkSmartPointer<vtkPolyData> bare = Sphere();
  bare->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkPolyData> white;
  white->ShallowCopy(bare);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(white->GetNumberOfCells());
  colours->Fill(255);
  white->GetCellData()->SetScalars(colours);
  vtkPhongSoftwareRenderer::Settings settings;
  settings.ShadingOverride = vtkPhongSoftwareRenderer::PHONG;
  vtkPhongSoftwareRenderer::Report shared, corners;
  const std::vector<float> a = RenderSphere(bare, settings, &shared, true);
  const std::vector<float> b = RenderSphere(white, settings, &corners, true);
  ASSERT_EQ(a.size(), b.size());
  double maxDiff = 0;
  int lit = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    maxDiff = std::max(maxDiff, double(std::fabs(a[i] - b[i])));
    lit += a[i] > 0.2f;
  }
  EXPECT_GT(lit, 3 * 1000) << "the sphere is drawn and lit";
  EXPECT_LE(maxDiff, 1e-5) << "the same per-triangle lighting";
  // Facets: neighbouring pixels inside one triangle have one normal, so the diffuse image is
  // piecewise smooth with steps at edges, unlike the point-normal image.
  const std::vector<float> smooth = RenderSphere(Sphere(), settings, nullptr, true);
  double step = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    step = std::max(step, double(std::fabs(a[i] - smooth[i])));
  }
  std::printf("shared vertices vs corners: max %.3g; facets vs smooth: max %.3g\n", maxDiff, step);
  EXPECT_GT(step, 0.02) << "the facets differ from the smooth sphere";
}

TEST(PassPrecision, LeavingOutLightsPerBlockChangesNoBit)
{
  // Each scene twice, CullLights on and off: the same colours and depths, bit for bit, and
  // light evaluations left out only with it on. Four lights: directional from above-side and
  // from below (reaching only back faces), a positional one below, a narrow spot aside.
  struct Case
  {
    const char* Name;
    bool Normals, CellColours, VTKCompatible, TwoSided;
    double Scale[3];
  };
  const Case cases[] = { { "point normals", true, false, true, true, { 1, 1, 1 } },
    { "no normals, cell colours, scaled", false, true, true, true, { 1.5, 1, 0.7 } },
    { "no normals, textbook, one-sided", false, false, false, false, { 1, 1, 1 } },
    { "point normals, textbook, scaled", true, false, false, true, { 0.8, 1.3, 1 } } };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> pd = terrain::Terrain(64, c.Normals);
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(pd->GetNumberOfCells());
    for (vtkIdType i = 0; i < pd->GetNumberOfCells(); ++i)
    {
      colours->SetTuple3(i, 255, 128 + i % 128, 40 + i % 200);
    }
    if (c.CellColours)
    {
      pd->GetCellData()->SetScalars(colours);
    }
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkOpenGLPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetScale(c.Scale[0], c.Scale[1], c.Scale[2]);
    actor->RotateX(-20);
    actor->GetProperty()->SetInterpolationToPhong();
    actor->GetProperty()->SetSpecular(0.5);
    actor->GetProperty()->SetSpecularPower(20);
    renderer->AddActor(actor);
    renderer->SetTwoSidedLighting(c.TwoSided);
    terrain::AddLights(renderer);
    renderer->GetActiveCamera()->SetPosition(0.3, -2, 2.5);
    renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    renderer->ResetCameraClippingRange();
    vtkPhongSoftwareRenderer software;
    vtkPhongSoftwareRenderer::Settings settings;
    settings.VTKCompatible = c.VTKCompatible;
    const vtkPhongSoftwareRenderer::Report on = software.Render(renderer, W, H, settings);
    const Image culled{ software.GetFramebuffer().Color, software.GetFramebuffer().Depth };
    settings.CullLights = false;
    const vtkPhongSoftwareRenderer::Report off = software.Render(renderer, W, H, settings);
    EXPECT_EQ(culled.Color, software.GetFramebuffer().Color) << c.Name;
    EXPECT_EQ(culled.Depth, software.GetFramebuffer().Depth) << c.Name;
    std::printf("%s: %zu of %zu light evaluations left out\n", c.Name, on.LightEvaluationsCulled,
      4 * on.Fragments);
    EXPECT_GT(on.LightEvaluationsCulled, on.Fragments) << c.Name << ": over a quarter";
    EXPECT_EQ(off.LightEvaluationsCulled, 0u) << c.Name;
  }
}

TEST(PassPrecision, AVX2LanesChangeNoBit)
{
  if (!vtkSoftwarePhongPass::GetUsesAVX2())
  {
    GTEST_SKIP() << "this processor has no AVX2 (or PHONG_NO_AVX2 is set)";
  }
  // Dense spheres (sub-pixel to few-pixel triangles: the lanes' work) in every shading mode,
  // with eight-lane AVX2 and four-lane SSE2 projection, set-up and coverage.
  for (int resolution : { 32, 400 })
  {
    vtkNew<vtkSphereSource> source;
    source->SetThetaResolution(resolution);
    source->SetPhiResolution(resolution / 2);
    source->Update();
    for (int mode : { vtkPhongSoftwareRenderer::FLAT, vtkPhongSoftwareRenderer::GOURAUD,
           vtkPhongSoftwareRenderer::PHONG, vtkPhongSoftwareRenderer::ADAPTIVE })
    {
      vtkPhongSoftwareRenderer::Settings settings;
      settings.ShadingOverride = mode;
      vtkPhongSoftwareRenderer::Report wide, narrow;
      const std::vector<float> avx2 = RenderSphere(source->GetOutput(), settings, &wide);
      vtkSoftwarePhongPass::SetAllowAVX2(false);
      const std::vector<float> sse2 = RenderSphere(source->GetOutput(), settings, &narrow);
      vtkSoftwarePhongPass::SetAllowAVX2(true);
      EXPECT_EQ(avx2, sse2) << resolution << " segments, mode " << mode;
      EXPECT_EQ(wide.Fragments, narrow.Fragments);
      EXPECT_GT(wide.Fragments, 1000u);
    }
  }
}

TEST(PassPrecision, SpecularTermsLeftOutAreCounted)
{
  // A sphere lit by two positional lights: with ks = 0 every light evaluation skips its
  // specular term, per pixel (PHONG: fragments × lights, less those CullLights left out;
  // ADAPTIVE: its per-pixel fragments only), per vertex (true Gouraud) or per face (flat);
  // with ks > 0 none does.
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(48);
  source->SetPhiResolution(24);
  source->Update();
  for (double ks : { 0.0, 0.3 })
  {
    vtkNew<vtkOpenGLPolyDataMapper> mapper;
    mapper->SetInputData(source->GetOutput());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(ks);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    for (double x : { -2.0, 2.0 })
    {
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->PositionalOn();
      light->SetPosition(x, 1, 2);
      renderer->AddLight(light);
    }
    renderer->GetActiveCamera()->SetPosition(0.3, 0.2, 3);
    renderer->ResetCameraClippingRange();
    vtkPhongSoftwareRenderer software;
    vtkPhongSoftwareRenderer::Settings settings;
    settings.VTKCompatible = false; // the textbook equation: true Gouraud per vertex
    for (int mode : { vtkPhongSoftwareRenderer::PHONG, vtkPhongSoftwareRenderer::ADAPTIVE,
           vtkPhongSoftwareRenderer::GOURAUD, vtkPhongSoftwareRenderer::FLAT })
    {
      settings.ShadingOverride = mode;
      const vtkPhongSoftwareRenderer::Report r = software.Render(renderer, W, H, settings);
      ASSERT_GT(r.Fragments, 1000u);
      if (ks > 0)
      {
        EXPECT_EQ(r.SpecularTermsSkipped, 0u) << mode;
        continue;
      }
      const std::size_t perPixel = mode == vtkPhongSoftwareRenderer::PHONG ? r.Fragments
        : mode == vtkPhongSoftwareRenderer::ADAPTIVE                       ? r.AdaptivePhongPixels
                                                                           : 0;
      if (mode == vtkPhongSoftwareRenderer::PHONG || mode == vtkPhongSoftwareRenderer::ADAPTIVE)
      {
        // ADAPTIVE also lights the points of its Gouraud triangles (two sides each at most).
        const std::size_t vertexStage = mode == vtkPhongSoftwareRenderer::ADAPTIVE
          ? 2 * 2 * std::size_t(source->GetOutput()->GetNumberOfPoints())
          : 0;
        EXPECT_GE(r.SpecularTermsSkipped, 2 * perPixel - r.LightEvaluationsCulled) << mode;
        EXPECT_LE(r.SpecularTermsSkipped, 2 * perPixel - r.LightEvaluationsCulled + vertexStage)
          << mode;
        if (mode == vtkPhongSoftwareRenderer::PHONG)
        {
          EXPECT_EQ(r.SpecularTermsSkipped, 2 * r.Fragments - r.LightEvaluationsCulled);
        }
      }
      else // per vertex or per face: at most both sides of every element, for both lights
      {
        const std::size_t elements = mode == vtkPhongSoftwareRenderer::FLAT
          ? std::size_t(source->GetOutput()->GetNumberOfCells())
          : std::size_t(source->GetOutput()->GetNumberOfPoints());
        EXPECT_GT(r.SpecularTermsSkipped, elements) << mode << ": the visible half at least";
        EXPECT_LE(r.SpecularTermsSkipped, 2 * 2 * elements) << mode;
      }
    }
  }
}
