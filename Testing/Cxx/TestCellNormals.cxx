// SPDX-License-Identifier: BSD-3-Clause
// Cell normals as VTK 9.2's vtkOpenGLPolyDataMapper uses them: a surface without point normals
// (or with flat interpolation) is lit per fragment with normalize(normalMatrix · its cell's
// normal), flipped on back faces; faces drawn as lines take their face's. The cell normals here
// are tilted away from the faces' planes, so an image lit by the planes would not match.
#include "PassTestUtil.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkShrinkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkSuperquadricSource.h"

#include <cmath>
#include <cstdio>

namespace
{
/// `source`'s surface with tilted cell normals, and its point normals only when asked.
vtkSmartPointer<vtkPolyData> WithCellNormals(vtkPolyDataAlgorithm* source, bool pointNormals)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(source->GetOutputPort());
  normals->ComputeCellNormalsOn();
  normals->SetComputePointNormals(pointNormals);
  normals->SplittingOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> pd = normals->GetOutput();
  vtkDataArray* n = pd->GetCellData()->GetNormals();
  for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i) // ~17° off the plane, and longer
  {
    double v[3];
    n->GetTuple(i, v);
    const double t[3] = { v[0] + 0.3 * std::sin(0.7 * i), v[1] + 0.3 * std::cos(0.7 * i), v[2] };
    n->SetTuple3(i, 1.5 * t[0], 1.5 * t[1], 1.5 * t[2]);
  }
  if (!pointNormals)
  {
    pd->GetPointData()->SetNormals(nullptr);
  }
  return pd;
}

void AddActor(vtkRenderer* r, vtkPolyData* pd, int interpolation, int representation,
  const double colour[3], double x)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetPosition(x, 0, 0);
  actor->RotateX(30);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(colour[0], colour[1], colour[2]);
  p->SetAmbient(0.1);
  p->SetDiffuse(0.8);
  p->SetSpecular(0.3);
  p->SetSpecularPower(20);
  p->SetInterpolation(interpolation);
  p->SetRepresentation(representation);
  r->AddActor(actor);
}

/// A sphere with cell normals only (Phong) and a torus with point and cell normals (flat: the
/// cell normals win; left out when every actor is drawn per pixel).
void Surfaces(vtkRenderer* r, bool flatTorus)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->SetRadius(0.45);
  vtkNew<vtkSuperquadricSource> torus;
  torus->ToroidalOn();
  torus->SetThetaResolution(32);
  torus->SetPhiResolution(16);
  torus->SetThickness(0.4);
  torus->SetSize(0.4);
  const double orange[3] = { 1.0, 0.6, 0.3 }, blue[3] = { 0.4, 0.7, 1.0 };
  AddActor(r, WithCellNormals(sphere, false), VTK_PHONG, VTK_SURFACE, orange, -0.5);
  if (flatTorus)
  {
    AddActor(r, WithCellNormals(torus, true), VTK_FLAT, VTK_SURFACE, blue, 0.5);
  }
}

/// With cell normals only, a wireframe of a sphere's faces shrunk apart (an edge two faces
/// share is drawn twice, each face's normal on it, and which one wins a pixel is a tie of
/// depths rounded differently along the two directions: OpenGL's rounding, not compared).
void Wireframe(vtkRenderer* r, bool cellNormals)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  vtkNew<vtkShrinkPolyData> apart;
  apart->SetInputConnection(sphere->GetOutputPort());
  apart->SetShrinkFactor(0.85);
  vtkSmartPointer<vtkPolyData> pd = WithCellNormals(apart, false);
  if (!cellNormals)
  {
    pd->GetCellData()->SetNormals(nullptr);
  }
  const double green[3] = { 0.5, 1.0, 0.5 };
  AddActor(r, pd, VTK_PHONG, VTK_WIREFRAME, green, 0.0);
}

/// RenderTest under its own name (a test suite's fixture is one class per executable).
class CellNormals : public RenderTest
{
};
} // namespace

TEST_F(CellNormals, SoftwarePassVsVTK_Surfaces)
{
  ExpectMatchesVTK(
    "cell normals", [](vtkRenderer* r) { Surfaces(r, true); }, vtkSoftwarePhongPass::FROM_PROPERTY,
    0.05);
}

TEST_F(CellNormals, SoftwarePassVsVTK_SurfacesPerPixel)
{
  ExpectMatchesVTK(
    "cell normals, per pixel", [](vtkRenderer* r) { Surfaces(r, false); },
    vtkSoftwarePhongPass::PHONG, 0.05);
}

TEST_F(CellNormals, WireframeEdgesTakeTheirFacesNormals)
{
  // Against VTK: every line pixel both draw within 2/255 but for the segments' ends, where the
  // wide-line rules differ on a few pixels (short edges: many ends); without its cell normals
  // the same wireframe is lit otherwise (VTK's view-facing line normal), by both.
  vtkSmartPointer<vtkImageData> vtk = Render([](vtkRenderer* r) { Wireframe(r, true); }, nullptr);
  vtkNew<vtkSoftwarePhongPass> pass;
  vtkSmartPointer<vtkImageData> ours = Render([](vtkRenderer* r) { Wireframe(r, true); }, pass);
  const Comparison c = Compare(ours, vtk);
  std::printf("[wireframe, cell normals] covered %lld, within 2/255: %.4f%%, coverage "
              "mismatches %lld\n",
    static_cast<long long>(c.Covered), 100 * c.Within, static_cast<long long>(c.Mismatches));
  EXPECT_GT(c.Covered, 2000);
  EXPECT_GE(c.Within, 0.97);
  vtkNew<vtkSoftwarePhongPass> plain;
  const Comparison without =
    Compare(Render([](vtkRenderer* r) { Wireframe(r, false); }, plain), vtk);
  std::printf("[wireframe, the pass without the cell normals] within 2/255 of VTK with them: "
              "%.4f%%\n",
    100 * without.Within);
  EXPECT_LT(without.Within, 0.9) << "the cell normals change the image";
}
