// SPDX-License-Identifier: BSD-3-Clause
// What the rasteriser does not draw itself (volumes, image slices, point-Gaussian splats,
// glyph mappers, 3D props that are not actors) is drawn by VTK's own passes into the pass's
// frame, depth-tested against its surfaces: each scene against VTK's own image of it.
// Needs an X server: the test command runs CTest under xvfb-run.
#include "vtkSoftwarePhongPass.h"

#include "vtkActor.h"
#include "vtkAxesActor.h"
#include "vtkColorTransferFunction.h"
#include "vtkGlyph3DMapper.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkImageProperty.h"
#include "vtkImageSlice.h"
#include "vtkImageSliceMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointGaussianMapper.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include "PassTestUtil.h"

namespace
{
/// A lit sphere the other props cut into, so their depth against the pass's image matters.
void AddSphere(vtkRenderer* r, double radius = 6.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  sphere->SetRadius(radius);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.7, 0.4);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(20);
  r->AddActor(actor);
}

/// VTK's wavelet, 21³ points over [-10, 10]³.
vtkSmartPointer<vtkImageData> Wavelet()
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  wavelet->Update();
  return wavelet->GetOutput();
}

/// Its z = 0 slice through the sphere, coloured by the wavelet's values.
void AddImageSlice(vtkRenderer* r)
{
  vtkNew<vtkImageSliceMapper> mapper;
  mapper->SetInputData(Wavelet());
  mapper->SetOrientationToZ();
  mapper->SetSliceNumber(0);
  vtkNew<vtkImageSlice> slice;
  slice->SetMapper(mapper);
  slice->GetProperty()->SetColorWindow(200);
  slice->GetProperty()->SetColorLevel(150);
  r->AddViewProp(slice);
}

/// The wavelet as a volume, ray cast on the GPU: its rays must stop at the pass's sphere.
void AddVolume(vtkRenderer* r)
{
  vtkNew<vtkSmartVolumeMapper> mapper;
  mapper->SetInputData(Wavelet());
  mapper->SetRequestedRenderModeToGPU();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(40, 0.1, 0.2, 0.9);
  color->AddRGBPoint(160, 0.9, 0.9, 0.2);
  color->AddRGBPoint(280, 0.9, 0.1, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(40, 0.0);
  opacity->AddPoint(280, 0.15);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->GetProperty()->SetColor(color);
  volume->GetProperty()->SetScalarOpacity(opacity);
  volume->GetProperty()->SetInterpolationTypeToLinear();
  r->AddViewProp(volume);
}

/// A warning of `pass` that names `what` as drawn by VTK.
bool WarnsDrawnByVTK(const std::vector<std::string>& warnings, const char* what)
{
  for (const std::string& w : warnings)
  {
    if (w.find("Drawn by VTK's own passes") != std::string::npos &&
      w.find(what) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
} // namespace

TEST_F(RenderTest, VTKProps_ImageSliceThroughASurface)
{
  vtkNew<vtkSoftwarePhongPass> pass;
  const std::vector<std::string>& warnings = RecordWarnings(pass);
  ExpectMatchesVTK(
    "image slice", [](vtkRenderer* r) { AddSphere(r), AddImageSlice(r); },
    vtkSoftwarePhongPass::PHONG, 0.3, 1.3, pass);
  EXPECT_EQ(pass->GetLastNumberOfPropsDrawnByVTK(), 1);
  EXPECT_EQ(pass->GetNumberOfRenderedProps(), 2);
  EXPECT_TRUE(WarnsDrawnByVTK(warnings, "vtkOpenGLImageSliceMapper") ||
    WarnsDrawnByVTK(warnings, "vtkImageSlice (an image slice)"))
    << (warnings.empty() ? "no warning" : warnings[0]);
}

TEST_F(RenderTest, VTKProps_VolumeAroundASurface)
{
  vtkNew<vtkSoftwarePhongPass> pass;
  const std::vector<std::string>& warnings = RecordWarnings(pass);
  pass->SetShadingOverride(vtkSoftwarePhongPass::PHONG);
  auto scene = [](vtkRenderer* r) { AddSphere(r), AddVolume(r); };
  ExpectMatchesVTK("volume", scene, vtkSoftwarePhongPass::PHONG, 0.5, 1.3, pass);
  EXPECT_EQ(pass->GetLastNumberOfPropsDrawnByVTK(), 1);
  EXPECT_TRUE(WarnsDrawnByVTK(warnings, "(volume rendering)"));
  // Without the sphere's depth the volume would be drawn over it: the sphere must show.
  EXPECT_GT(pass->GetLastNumberOfFragments(), 0);
}

TEST_F(RenderTest, VTKProps_SplatsGlyphsAndAxes)
{
  vtkNew<vtkSoftwarePhongPass> pass;
  const std::vector<std::string>& warnings = RecordWarnings(pass);
  auto scene = [](vtkRenderer* r)
  {
    AddSphere(r, 0.5);
    vtkNew<vtkSphereSource> points; // its points, the same in both renders
    points->SetRadius(1.2);
    points->SetThetaResolution(16);
    points->SetPhiResolution(9);
    vtkNew<vtkPointGaussianMapper> splats;
    splats->SetInputConnection(points->GetOutputPort());
    splats->SetScaleFactor(0.05);
    splats->EmissiveOff();
    vtkNew<vtkActor> splatActor;
    splatActor->SetMapper(splats);
    r->AddActor(splatActor);
    vtkNew<vtkSphereSource> glyph;
    glyph->SetRadius(0.03);
    vtkNew<vtkGlyph3DMapper> glyphs;
    glyphs->SetInputConnection(points->GetOutputPort());
    glyphs->SetSourceConnection(glyph->GetOutputPort());
    vtkNew<vtkActor> glyphActor;
    glyphActor->SetMapper(glyphs);
    glyphActor->SetPosition(0.3, 0, 0);
    r->AddActor(glyphActor);
    vtkNew<vtkAxesActor> axes; // a vtkProp3D that is not an actor
    axes->SetTotalLength(0.8, 0.8, 0.8);
    axes->AxisLabelsOff();
    r->AddViewProp(axes);
  };
  ExpectMatchesVTK("splats, glyphs, axes", scene, vtkSoftwarePhongPass::PHONG, 0.1, 1.3, pass);
  EXPECT_EQ(pass->GetLastNumberOfPropsDrawnByVTK(), 3);
  EXPECT_TRUE(WarnsDrawnByVTK(warnings, "vtkPointGaussianMapper (splats)"));
  EXPECT_TRUE(WarnsDrawnByVTK(warnings, "Glyph3DMapper"));
  EXPECT_TRUE(WarnsDrawnByVTK(warnings, "vtkAxesActor (not a vtkActor)"));
}
