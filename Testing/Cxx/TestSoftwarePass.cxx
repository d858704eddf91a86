// SPDX-License-Identifier: BSD-3-Clause
// vtkSoftwarePhongPass against VTK's own OpenGL lighting (strict metric), regression baselines
// (vtkTesting), HDR and depth outputs, overlays, determinism and unsupported props.
// Needs an X server: the test command runs CTest under xvfb-run.
#include "PhongLighting.h"
#include "vtkPhongImageDifference.h"
#include "vtkPhongOffscreenWindows.h"
#include "vtkPhongSoftwareImageFilter.h"
#include "vtkSoftwarePhongPass.h"
#include "vtkUnsignedCharArray.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkElevationFilter.h"
#include "vtkFloatArray.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkLight.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkSuperquadricSource.h"
#include "vtkTesting.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "PassTestUtil.h"

#ifndef PHONGSHADING_BASELINE_DIR
#error "PHONGSHADING_BASELINE_DIR must name Data/Baseline"
#endif

namespace
{
/// Sphere (left) and torus (right), both with point normals from their sources.
void AddSphereAndTorus(vtkRenderer* r, int interpolation)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->SetCenter(-0.6, 0, 0);
  sphere->SetRadius(0.5);
  vtkNew<vtkSuperquadricSource> torus;
  torus->ToroidalOn();
  torus->SetThetaResolution(64);
  torus->SetPhiResolution(32);
  torus->SetThickness(0.4);
  torus->SetSize(0.45);
  torus->SetCenter(0.6, 0, 0);
  const double colors[2][3] = { { 1.0, 0.6, 0.3 }, { 0.4, 0.7, 1.0 } };
  int i = 0;
  for (vtkPolyDataAlgorithm* src :
    { static_cast<vtkPolyDataAlgorithm*>(sphere), static_cast<vtkPolyDataAlgorithm*>(torus) })
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(src->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    p->SetAmbient(0.1);
    p->SetDiffuse(0.8);
    p->SetSpecular(0.4);
    p->SetSpecularPower(25);
    p->SetInterpolation(interpolation);
    if (i == 1)
    {
      actor->RotateX(50); // about its own origin: tilted towards the camera
    }
    r->AddActor(actor);
    ++i;
  }
}

} // namespace

TEST_F(RenderTest, SoftwarePassVsVTK_HeadlightOnly)
{
  ExpectMatchesVTK("headlight", [](vtkRenderer* r) { AddSphereAndTorus(r, VTK_PHONG); });
}

TEST_F(RenderTest, SoftwarePassVsVTK_LightKit)
{
  ExpectMatchesVTK("light kit",
    [](vtkRenderer* r)
    {
      AddSphereAndTorus(r, VTK_PHONG);
      vtkNew<vtkLightKit> kit;
      kit->AddLightsToRenderer(r);
    });
}

TEST_F(RenderTest, SoftwarePassVsVTK_PositionalAndSpotLights)
{
  ExpectMatchesVTK("positional + spot",
    [](vtkRenderer* r)
    {
      AddSphereAndTorus(r, VTK_GOURAUD); // VTK's "Gouraud" is per fragment too
      vtkNew<vtkLight> point, spot;
      point->SetLightTypeToSceneLight();
      point->PositionalOn();
      point->SetConeAngle(90);
      point->SetPosition(-1, 1, 2);
      point->SetFocalPoint(0, 0, 0);
      point->SetAttenuationValues(0.5, 0.2, 0.1);
      point->SetDiffuseColor(1, 0.9, 0.8);
      spot->SetLightTypeToSceneLight();
      spot->PositionalOn();
      spot->SetConeAngle(25);
      spot->SetExponent(4);
      spot->SetPosition(1.5, -0.5, 2);
      spot->SetFocalPoint(0.6, 0, 0);
      spot->SetDiffuseColor(0.6, 0.8, 1.0);
      r->AddLight(point);
      r->AddLight(spot);
    });
}

TEST_F(RenderTest, SoftwarePassVsVTK_DefaultPropertiesAndSpotLight)
{
  // Nothing set on the pass or the properties (Interpolation Gouraud): VTK's picture.
  ExpectMatchesVTK(
    "defaults + spot",
    [](vtkRenderer* r)
    {
      vtkNew<vtkProperty> defaults;
      AddSphereAndTorus(r, defaults->GetInterpolation());
      vtkNew<vtkLight> spot;
      spot->SetLightTypeToSceneLight();
      spot->PositionalOn();
      spot->SetConeAngle(25);
      spot->SetExponent(4);
      spot->SetPosition(1.5, -0.5, 2);
      spot->SetFocalPoint(0.6, 0, 0);
      r->AddLight(spot);
    },
    vtkSoftwarePhongPass::FROM_PROPERTY);
}

TEST_F(RenderTest, SoftwarePassVsVTK_ScalarColoursAndBackFaces)
{
  ExpectMatchesVTK("scalars + back faces",
    [](vtkRenderer* r)
    {
      vtkNew<vtkSphereSource> half; // an open hemisphere shows its inside
      half->SetThetaResolution(48);
      half->SetPhiResolution(24);
      half->SetEndPhi(100);
      vtkNew<vtkElevationFilter> elevation;
      elevation->SetInputConnection(half->GetOutputPort());
      elevation->SetLowPoint(0, 0, -0.5);
      elevation->SetHighPoint(0, 0, 0.5);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(elevation->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetSpecular(0.3);
      actor->GetProperty()->SetSpecularPower(20);
      actor->GetProperty()->SetInterpolationToPhong();
      actor->RotateX(-120);
      r->AddActor(actor);
    });
}

TEST_F(RenderTest, SoftwarePassVsVTK_ViewportUnlitAndBackfaceProperty)
{
  ExpectMatchesVTK("viewport, unlit, back-face property",
    [](vtkRenderer* r)
    {
      r->SetViewport(0.2, 0.0, 1.0, 0.9);
      vtkNew<vtkSphereSource> full;
      full->SetCenter(-0.7, 0, 0);
      full->SetRadius(0.45);
      vtkNew<vtkPolyDataMapper> unlitMapper;
      unlitMapper->SetInputConnection(full->GetOutputPort());
      vtkNew<vtkActor> unlit;
      unlit->SetMapper(unlitMapper);
      unlit->GetProperty()->LightingOff();
      unlit->GetProperty()->SetColor(0.9, 0.4, 0.2);
      vtkNew<vtkSphereSource> half;
      half->SetCenter(0.5, 0, 0);
      half->SetRadius(0.5);
      half->SetThetaResolution(48);
      half->SetPhiResolution(24);
      half->SetEndPhi(110);
      vtkNew<vtkPolyDataMapper> halfMapper;
      halfMapper->SetInputConnection(half->GetOutputPort());
      vtkNew<vtkActor> cup;
      cup->SetMapper(halfMapper);
      cup->GetProperty()->SetInterpolationToPhong();
      cup->GetProperty()->SetSpecular(0.3);
      vtkNew<vtkProperty> inside;
      inside->SetColor(0.2, 0.9, 0.3);
      inside->SetSpecular(0.0);
      cup->SetBackfaceProperty(inside);
      cup->SetOrigin(0.5, 0, 0);
      cup->RotateX(-110);
      r->AddActor(unlit);
      r->AddActor(cup);
    });
}

TEST_F(RenderTest, SoftwarePassVsVTK_ParallelProjection)
{
  ExpectMatchesVTK("parallel projection",
    [](vtkRenderer* r)
    {
      AddSphereAndTorus(r, VTK_PHONG);
      r->GetActiveCamera()->ParallelProjectionOn();
    });
}

namespace
{
/// vtkTesting against Data/Baseline/<name>.png (the pass is deterministic, so the threshold
/// is tight), plus a strict per-pixel check: at most 1/255 anywhere.
void ExpectBaseline(const std::string& name, const std::function<void(vtkRenderer*)>& scene,
  vtkSoftwarePhongPass* pass)
{
  vtkNew<vtkRenderWindow> window;
  vtkSmartPointer<vtkImageData> image = Render(scene, pass, window);
  const std::string baseline = std::string(PHONGSHADING_BASELINE_DIR) + "/" + name + ".png";
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-D");
  testing->AddArgument(PHONGSHADING_BASELINE_DIR);
  testing->AddArgument("-T");
  testing->AddArgument(PHONGSHADING_TEMP_DIR);
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->SetRenderWindow(window);
  EXPECT_EQ(testing->RegressionTest(0.05), vtkTesting::PASSED)
    << name << " (new image in " << PHONGSHADING_TEMP_DIR << ")";
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == image->GetNumberOfPoints())
  {
    vtkNew<vtkPhongImageDifference> d;
    d->SetInputData(0, image);
    d->SetInputData(1, reader->GetOutput());
    d->Update();
    EXPECT_LE(d->GetMaximumDifference(), 1) << name;
  }
}
} // namespace

TEST_F(RenderTest, SoftwarePassBaselines_FlatGouraudPhongTwoLights)
{
  const char* names[3] = { "SoftwarePass_Flat", "SoftwarePass_Gouraud", "SoftwarePass_Phong" };
  for (int mode = 0; mode < 3; ++mode)
  {
    vtkNew<vtkSoftwarePhongPass> pass;
    pass->SetVTKCompatible(false); // the textbook equation
    ExpectBaseline(
      names[mode],
      [&](vtkRenderer* r)
      {
        AddSphereAndTorus(r, mode);
        r->AutomaticLightCreationOff();
        vtkNew<vtkLight> key, fill;
        key->SetPosition(-1, 2, 3);
        key->SetDiffuseColor(1, 0.95, 0.85);
        fill->SetPosition(2, -1, 1);
        fill->SetIntensity(0.4);
        r->AddLight(key);
        r->AddLight(fill);
      },
      pass);
  }
}

TEST_F(RenderTest, SoftwarePassBaselines_ParallelProjection)
{
  vtkNew<vtkSoftwarePhongPass> pass;
  ExpectBaseline(
    "SoftwarePass_Parallel",
    [](vtkRenderer* r)
    {
      AddSphereAndTorus(r, VTK_PHONG);
      r->GetActiveCamera()->ParallelProjectionOn();
      r->GetActiveCamera()->Elevation(35);
    },
    pass);
}

TEST_F(RenderTest, SoftwarePass_HDRDepthOverlayAndDeterminism)
{
  auto scene = [](vtkRenderer* r)
  {
    AddSphereAndTorus(r, VTK_PHONG);
    r->AutomaticLightCreationOff();
    vtkNew<vtkLight> bright; // intensity 3: the HDR image goes above 1
    bright->SetLightTypeToHeadlight();
    bright->SetIntensity(3);
    r->AddLight(bright);
    vtkNew<vtkTextActor> text;
    text->SetInput("PhongShading");
    text->GetTextProperty()->SetColor(1, 0, 1);
    text->GetTextProperty()->SetFontSize(24);
    text->SetPosition(10, 10);
    r->AddActor2D(text);
  };
  vtkNew<vtkSoftwarePhongPass> pass;
  vtkNew<vtkRenderWindow> window;
  vtkSmartPointer<vtkImageData> image = Render(scene, pass, window);
  vtkImageData* hdr = pass->GetHDRImage();
  int dims[3];
  hdr->GetDimensions(dims);
  ASSERT_EQ(dims[0], W);
  ASSERT_EQ(dims[1], H);
  auto* rgb = vtkFloatArray::SafeDownCast(hdr->GetPointData()->GetScalars());
  ASSERT_NE(rgb, nullptr);
  float maxValue = 0;
  for (vtkIdType i = 0; i < rgb->GetNumberOfValues(); ++i)
  {
    maxValue = std::max(maxValue, rgb->GetValue(i));
  }
  EXPECT_GT(maxValue, 1.5f) << "unclamped HDR values";

  // The window's depth buffer holds our depth (gl_FragDepth), away from the text.
  vtkNew<vtkWindowToImageFilter> z;
  z->SetInput(window);
  z->SetInputBufferTypeToZBuffer();
  z->Update();
  auto* ours = vtkFloatArray::SafeDownCast(pass->GetDepthImage()->GetPointData()->GetScalars());
  vtkDataArray* gl = z->GetOutput()->GetPointData()->GetScalars();
  int objectPixels = 0;
  for (vtkIdType i = 60 * W; i < ours->GetNumberOfValues(); ++i) // rows above the text
  {
    ASSERT_NEAR(gl->GetComponent(i, 0), ours->GetValue(i), 1e-6) << "pixel " << i;
    objectPixels += ours->GetValue(i) < 1.0f;
  }
  EXPECT_GT(objectPixels, W * H / 10);

  // The overlay pass drew the magenta text over our image.
  int magenta = 0;
  vtkDataArray* px = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    magenta +=
      px->GetComponent(i, 0) > 200 && px->GetComponent(i, 1) < 60 && px->GetComponent(i, 2) > 200;
  }
  EXPECT_GT(magenta, 50);

  // One and two threads: the same bits.
  auto hdrWith = [&](int threads)
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    vtkNew<vtkSoftwarePhongPass> p;
    Render(scene, p);
    vtkNew<vtkFloatArray> copy;
    copy->DeepCopy(p->GetHDRImage()->GetPointData()->GetScalars());
    return vtkSmartPointer<vtkFloatArray>(copy);
  };
  auto a = hdrWith(1), b = hdrWith(2);
  ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
  EXPECT_TRUE(
    std::equal(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues(), b->GetPointer(0)));
}

TEST_F(RenderTest, SoftwarePass_UnsupportedPropsAreNamedOnce)
{
  vtkNew<vtkSoftwarePhongPass> pass;
  const std::vector<std::string>& warnings = RecordWarnings(pass);
  auto scene = [](vtkRenderer* r)
  {
    AddSphereAndTorus(r, VTK_PHONG);
    // The torus asks for its lines as tubes: drawn flat, and named.
    r->GetActors()->GetLastActor()->GetProperty()->RenderLinesAsTubesOn();
    vtkNew<vtkImageData> image; // an image slice: drawn by VTK for the pass, and named
    image->SetDimensions(4, 4, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    vtkNew<vtkImageActor> slice;
    slice->GetMapper()->SetInputData(image);
    r->AddActor(slice);
  };
  vtkNew<vtkRenderWindow> window;
  Render(scene, pass, window);
  window->Render(); // the same lists again: not repeated
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("Left out of the image"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("spheres/tubes"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("Drawn by VTK's own passes"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[1].find("vtkImageActor (an image slice)"), std::string::npos) << warnings[1];
  EXPECT_EQ(pass->GetLastNumberOfPropsDrawnByVTK(), 1);
  EXPECT_EQ(pass->GetNumberOfRenderedProps(), 3);
}

TEST(SoftwareImageFilter, RendersWithoutAWindow)
{
  // No X needed: the filter draws through the CPU renderer only.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPhongSoftwareImageFilter> image;
  image->SetInputConnection(sphere->GetOutputPort());
  image->SetWidth(201);
  image->SetHeight(151);
  image->SetVTKCompatible(true); // with no light: VTK's headlight shortcut
  image->Update();
  vtkImageData* out = image->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  ASSERT_EQ(dims[0], 201);
  ASSERT_EQ(dims[1], 151);
  auto* hdr = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("PhongIntensity"));
  auto* depth = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Depth"));
  auto* color = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetScalars());
  ASSERT_TRUE(hdr && depth && color);
  EXPECT_STREQ(color->GetName(), "PhongColor");
  const vtkIdType centre = 75 * 201 + 100, corner = 0;
  // Facing the camera at the centre: N = z, so I = ka + kd + ks = 1 (up to the normal's
  // interpolation on a 64x32 sphere).
  EXPECT_NEAR(hdr->GetComponent(centre, 0), 1.0, 2e-3);
  EXPECT_LT(depth->GetValue(centre), 1.0f);
  EXPECT_EQ(depth->GetValue(corner), 1.0f);
  EXPECT_EQ(hdr->GetComponent(corner, 0), 0.0); // black background
  for (vtkIdType i = 0; i < hdr->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(color->GetValue(3 * i), phong::toByte(hdr->GetValue(3 * i)));
  }
  // Bad material: an error, no crash.
  int errors = 0;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&errors);
  cb->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  image->AddObserver(vtkCommand::ErrorEvent, cb);
  image->SetSpecularPower(-2);
  image->Update();
  EXPECT_EQ(errors, 1);
}

TEST_F(RenderTest, SoftwarePass_SkippingHiddenBackFacesChangesNothingVisible)
{
  auto closedSphere = [](vtkRenderer* r)
  {
    vtkNew<vtkSphereSource> sphere; // closed and outward: its back faces are never visible
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetInterpolationToPhong();
    actor->GetProperty()->SetSpecular(0.4);
    r->AddActor(actor);
  };
  auto render = [&](bool skip, double dolly)
  {
    vtkNew<vtkSoftwarePhongPass> pass;
    pass->SetSkipHiddenBackFaces(skip);
    return Render(
      [&](vtkRenderer* r)
      {
        closedSphere(r);
        r->ResetCamera();
        r->GetActiveCamera()->Dolly(dolly);
        r->ResetCameraClippingRange();
      },
      pass);
  };
  // Outside: the same image (up to depth ties on a handful of silhouette pixels).
  vtkNew<vtkPhongImageDifference> d;
  d->SetInputData(0, render(true, 1.0));
  d->SetInputData(1, render(false, 1.0));
  d->SetBackground(26, 38, 51);
  d->Update();
  EXPECT_GT(d->GetNumberOfCoveredPixels(), W * H / 10);
  EXPECT_LE(d->GetNumberOfCoveredPixels() -
      static_cast<vtkIdType>(d->GetFractionWithinTolerance() * d->GetNumberOfCoveredPixels() + 0.5),
    5);
  EXPECT_EQ(d->GetNumberOfCoverageMismatches(), 0);
  // Inside the sphere only back faces are visible: they must still be drawn.
  vtkSmartPointer<vtkImageData> inside = render(true, 40.0);
  vtkDataArray* px = inside->GetPointData()->GetScalars();
  const double centre[3] = { px->GetComponent((H / 2) * W + W / 2, 0),
    px->GetComponent((H / 2) * W + W / 2, 1), px->GetComponent((H / 2) * W + W / 2, 2) };
  EXPECT_FALSE(centre[0] == 26 && centre[1] == 38 && centre[2] == 51)
    << "inside view shows the background";
}
