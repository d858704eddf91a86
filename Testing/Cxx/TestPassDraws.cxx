// SPDX-License-Identifier: BSD-3-Clause
// The pass draws what VTK draws: assemblies, vtkDataSetMapper and composite data, scalar
// colouring through the mapper (field data by name, colour transfer functions, out-of-range
// colours, colours interpolated before mapping), culling flags, no lights, lines and points.
// Each scene is rendered by VTK's OpenGL2 and by the pass and compared with the strict metric.
// Needs an X server: the test command runs CTest under xvfb-run.
#include "PassTestUtil.h"

#include "vtkActor.h"
#include "vtkAssembly.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkConeSource.h"
#include "vtkDataSetMapper.h"
#include "vtkDelaunay3D.h"
#include "vtkElevationFilter.h"
#include "vtkLight.h"
#include "vtkLineSource.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkOutlineFilter.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkPointSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropAssembly.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"
#include "vtkVersionMacros.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkActor> SphereActor(double x, double y, double radius = 0.4, int theta = 32)
{
  vtkNew<vtkSphereSource> s;
  s->SetCenter(x, y, 0);
  s->SetRadius(radius);
  s->SetThetaResolution(theta);
  s->SetPhiResolution(theta / 2);
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputConnection(s->GetOutputPort());
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(m);
  a->GetProperty()->SetInterpolationToPhong();
  return a;
}

/// Elevation scalars along x, as a point array named "height" that is not the active scalars.
vtkSmartPointer<vtkPolyData> SphereWithField(double radius)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(radius);
  s->SetThetaResolution(40);
  s->SetPhiResolution(20);
  vtkNew<vtkElevationFilter> e;
  e->SetInputConnection(s->GetOutputPort());
  e->SetLowPoint(-radius, 0, 0);
  e->SetHighPoint(radius, 0, 0);
  e->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(e->GetOutput());
  pd->GetPointData()->GetScalars()->SetName("height");
  pd->GetPointData()->SetActiveScalars(nullptr);
  return pd;
}
} // namespace

TEST_F(RenderTest, PassDraws_AssemblyAndPropAssembly)
{
  vtkNew<vtkSoftwarePhongPass> pass;
  ExpectMatchesVTK(
    "assemblies",
    [](vtkRenderer* r)
    {
      vtkNew<vtkAssembly> assembly; // parts with their own and the assembly's matrices
      vtkSmartPointer<vtkActor> a = SphereActor(-0.6, 0);
      vtkSmartPointer<vtkActor> b = SphereActor(0.2, 0, 0.3);
      b->SetScale(1.0, 1.6, 1.0);
      assembly->AddPart(a);
      assembly->AddPart(b);
      assembly->RotateZ(20);
      assembly->SetPosition(-0.2, 0.1, 0);
      r->AddActor(assembly);
      vtkNew<vtkPropAssembly> group; // not drawn at all before
      group->AddPart(SphereActor(0.9, -0.3, 0.35));
      r->AddViewProp(group);
    },
    vtkSoftwarePhongPass::PHONG, 0.1, 1.3, pass);
  // The pass draws the parts itself (an assembly is a vtkProp3D, not one to hand to VTK).
  EXPECT_EQ(pass->GetLastNumberOfPropsDrawnByVTK(), 0);
  EXPECT_EQ(pass->GetNumberOfRenderedProps(), 3);
}

TEST_F(RenderTest, PassDraws_DataSetMapperOnAnUnstructuredGrid)
{
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
  // Measured (test-standalone): the same surface, 0 coverage mismatches, but VTK 9.1 shades a
  // surface without normals and with point scalars otherwise (91% within 2/255, up to 38/255).
  GTEST_SKIP() << "VTK 9.1 shades normal-less surfaces with point scalars differently from 9.2";
#endif
  ExpectMatchesVTK("unstructured grid",
    [](vtkRenderer* r)
    {
      vtkNew<vtkSphereSource> s;
      s->SetThetaResolution(24);
      s->SetPhiResolution(12);
      vtkNew<vtkDelaunay3D> tets; // tetrahedra: vtkDataSetMapper draws their outer surface
      tets->SetInputConnection(s->GetOutputPort());
      vtkNew<vtkElevationFilter> e;
      e->SetInputConnection(tets->GetOutputPort());
      e->SetLowPoint(0, -0.5, 0);
      e->SetHighPoint(0, 0.5, 0);
      vtkNew<vtkDataSetMapper> m;
      m->SetInputConnection(e->GetOutputPort());
      vtkNew<vtkActor> a;
      a->SetMapper(m);
      a->RotateX(30);
      r->AddActor(a);
    });
}

TEST_F(RenderTest, PassDraws_FlatShadingInterpolatesPointColours)
{
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
  // Measured: VTK 9.1 colours flat faces otherwise (90% of the pixels within 2/255, up to
  // 63/255 apart); the pass follows VTK 9.2, which interpolates point colours per fragment.
  GTEST_SKIP() << "VTK 9.1 draws flat shading with point colours differently from 9.2";
#endif
  ExpectMatchesVTK(
    "flat, point colours",
    [](vtkRenderer* r)
    {
      vtkNew<vtkSphereSource> s;
      s->SetThetaResolution(24);
      s->SetPhiResolution(12);
      vtkNew<vtkElevationFilter> e;
      e->SetInputConnection(s->GetOutputPort());
      e->SetLowPoint(0, -0.5, 0);
      e->SetHighPoint(0, 0.5, 0);
      vtkNew<vtkPolyDataMapper> m;
      m->SetInputConnection(e->GetOutputPort());
      vtkNew<vtkActor> a;
      a->SetMapper(m);
      a->GetProperty()->SetInterpolationToFlat();
      r->AddActor(a);
    },
    vtkSoftwarePhongPass::FROM_PROPERTY);
}

TEST_F(RenderTest, PassDraws_CompositeBlocksWithVisibilityAndColour)
{
  ExpectMatchesVTK("composite blocks",
    [](vtkRenderer* r)
    {
      vtkNew<vtkMultiBlockDataSet> blocks;
      vtkNew<vtkMultiBlockDataSet> inner;
      for (int i = 0; i < 3; ++i)
      {
        vtkNew<vtkSphereSource> s;
        s->SetCenter(-0.8 + 0.8 * i, 0, 0);
        s->SetRadius(0.35);
        s->Update();
        (i == 0 ? blocks.GetPointer() : inner.GetPointer())->SetBlock(i, s->GetOutput());
      }
      blocks->SetBlock(1, inner);
      vtkNew<vtkCompositePolyDataMapper2> m;
      m->SetInputDataObject(blocks);
      vtkNew<vtkCompositeDataDisplayAttributes> cda;
      m->SetCompositeDataDisplayAttributes(cda);
      const double red[3] = { 0.9, 0.3, 0.2 };
      cda->SetBlockColor(inner, red); // inherited by both inner spheres
      cda->SetBlockVisibility(inner->GetBlock(1), false);
      vtkNew<vtkActor> a;
      a->SetMapper(m);
      a->GetProperty()->SetInterpolationToPhong();
      r->AddActor(a);
    });
}

TEST_F(RenderTest, PassDraws_PointFieldDataByNameThroughALookupTable)
{
  for (int interpolateBeforeMapping : { 0, 1 })
  {
    ExpectMatchesVTK(
      interpolateBeforeMapping ? "field data, texture" : "field data, vertex colours",
      [interpolateBeforeMapping](vtkRenderer* r)
      {
        vtkNew<vtkPolyDataMapper> m;
        m->SetInputData(SphereWithField(0.8));
        m->SetScalarModeToUsePointFieldData();
        m->SelectColorArray("height");
        m->SetScalarRange(0.2, 0.8); // out of range at both ends
        m->SetInterpolateScalarsBeforeMapping(interpolateBeforeMapping);
        vtkNew<vtkLookupTable> lut;
        lut->SetNumberOfTableValues(8); // coarse: texture and vertex colours differ visibly
        lut->SetHueRange(0.66, 0.0);
        lut->SetBelowRangeColor(0, 0, 0, 1);
        lut->SetAboveRangeColor(1, 1, 1, 1);
        lut->UseBelowRangeColorOn();
        lut->UseAboveRangeColorOn();
        lut->Build();
        m->SetLookupTable(lut);
        vtkNew<vtkActor> a;
        a->SetMapper(m);
        a->GetProperty()->SetInterpolationToPhong();
        r->AddActor(a);
      });
  }
}

TEST_F(RenderTest, PassDraws_BackAndFrontFaceCulling)
{
  ExpectMatchesVTK("culling",
    [](vtkRenderer* r)
    {
      for (int i = 0; i < 2; ++i)
      {
        vtkNew<vtkSphereSource> s; // open hemispheres: both sides would show
        s->SetCenter(-0.5 + 1.0 * i, 0, 0);
        s->SetRadius(0.45);
        s->SetEndPhi(100);
        s->SetThetaResolution(32);
        vtkNew<vtkPolyDataMapper> m;
        m->SetInputConnection(s->GetOutputPort());
        vtkNew<vtkActor> a;
        a->SetMapper(m);
        a->RotateX(-60);
        a->GetProperty()->SetInterpolationToPhong();
        a->GetProperty()->SetBackfaceCulling(i == 0);
        a->GetProperty()->SetFrontfaceCulling(i == 1);
        r->AddActor(a);
      }
    });
}

TEST_F(RenderTest, PassDraws_NoLightsGivesUnlitColours)
{
  ExpectMatchesVTK("no lights",
    [](vtkRenderer* r)
    {
      r->AutomaticLightCreationOff();
      vtkSmartPointer<vtkActor> a = SphereActor(0, 0, 0.7);
      a->GetProperty()->SetColor(0.8, 0.5, 0.2);
      a->GetProperty()->SetAmbient(0.3);
      r->AddActor(a);
    });
}

TEST_F(RenderTest, PassDraws_LinesAndPoints)
{
  for (double width : { 1.0, 3.0 })
  {
    ExpectMatchesVTK(
      width == 1 ? "lines and points, width 1" : "lines and points, width 3",
      [width](vtkRenderer* r)
      {
        vtkNew<vtkSphereSource> s;
        s->SetRadius(0.6);
        vtkNew<vtkOutlineFilter> outline; // line cells
        outline->SetInputConnection(s->GetOutputPort());
        vtkNew<vtkPolyDataMapper> om;
        om->SetInputConnection(outline->GetOutputPort());
        vtkNew<vtkActor> box;
        box->SetMapper(om);
        box->GetProperty()->SetColor(1, 0.8, 0.2);
        box->GetProperty()->SetLineWidth(width);
        box->RotateY(25);
        box->RotateX(15);
        r->AddActor(box);
        vtkNew<vtkLineSource> line; // a polyline with point scalars
        line->SetPoint1(-0.9, -0.7, 0.1);
        line->SetPoint2(0.8, 0.75, -0.2);
        line->SetResolution(7);
        vtkNew<vtkElevationFilter> e;
        e->SetInputConnection(line->GetOutputPort());
        vtkNew<vtkPolyDataMapper> lm;
        lm->SetInputConnection(e->GetOutputPort());
        vtkNew<vtkActor> polyline;
        polyline->SetMapper(lm);
        polyline->GetProperty()->SetLineWidth(width);
        r->AddActor(polyline);
        vtkMath::RandomSeed(7);       // the same random points in both renders
        vtkNew<vtkPointSource> cloud; // vertex cells
        cloud->SetNumberOfPoints(60);
        cloud->SetRadius(0.5);
        vtkNew<vtkPolyDataMapper> pm;
        pm->SetInputConnection(cloud->GetOutputPort());
        vtkNew<vtkActor> points;
        points->SetMapper(pm);
        points->GetProperty()->SetPointSize(width + 1);
        points->GetProperty()->SetColor(0.3, 1, 0.4);
        r->AddActor(points);
      },
      vtkSoftwarePhongPass::PHONG, 0.01);
  }
}

TEST_F(RenderTest, PassDraws_WireframeAndPointsRepresentations)
{
  ExpectMatchesVTK(
    "wireframe and points",
    [](vtkRenderer* r)
    {
      vtkSmartPointer<vtkActor> wire = SphereActor(-0.5, 0, 0.45);
      wire->GetProperty()->SetRepresentationToWireframe();
      r->AddActor(wire);
      vtkSmartPointer<vtkActor> dots = SphereActor(0.5, 0, 0.45);
      dots->GetProperty()->SetRepresentationToPoints();
      dots->GetProperty()->SetPointSize(3);
      r->AddActor(dots);
    },
    vtkSoftwarePhongPass::PHONG, 0.01);
}

TEST_F(RenderTest, PassDraws_SurfaceWithEdges)
{
  // EdgeVisibility as VTK 9.2 draws it in one pass: a Phong sphere with red edges of width 1, a
  // flat grid of quads (their diagonals not drawn) with thick yellow edges.
  ExpectMatchesVTK(
    "surface with edges",
    [](vtkRenderer* r)
    {
      vtkSmartPointer<vtkActor> sphere = SphereActor(-0.5, 0, 0.45, 16);
      sphere->GetProperty()->EdgeVisibilityOn();
      sphere->GetProperty()->SetEdgeColor(1, 0.2, 0.1);
      r->AddActor(sphere);
      vtkNew<vtkPlaneSource> grid;
      grid->SetResolution(5, 4);
      grid->SetOrigin(0.1, -0.4, 0);
      grid->SetPoint1(0.9, -0.35, -0.2);
      grid->SetPoint2(0.05, 0.4, 0.1);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(grid->GetOutputPort());
      vtkNew<vtkActor> quads;
      quads->SetMapper(mapper);
      quads->GetProperty()->SetInterpolationToFlat();
      quads->GetProperty()->EdgeVisibilityOn();
      quads->GetProperty()->SetEdgeColor(1, 1, 0);
      quads->GetProperty()->SetLineWidth(3);
      quads->GetProperty()->SetSpecular(0.3);
      r->AddActor(quads);
    },
    vtkSoftwarePhongPass::FROM_PROPERTY, 0.05);
}

TEST_F(RenderTest, PassDraws_TranslucencyAsVTKsOrderIndependentPass)
{
  ExpectMatchesVTK("translucency",
    [](vtkRenderer* r)
    {
      r->AddActor(SphereActor(0.3, 0, 0.45)); // opaque, partly behind the translucent ones
      vtkSmartPointer<vtkActor> a = SphereActor(-0.2, 0.1, 0.5);
      a->GetProperty()->SetOpacity(0.4);
      a->GetProperty()->SetColor(0.2, 0.6, 1.0);
      r->AddActor(a);
      vtkSmartPointer<vtkActor> b = SphereActor(-0.5, -0.2, 0.35);
      b->GetProperty()->SetOpacity(0.7);
      b->GetProperty()->SetColor(1.0, 0.5, 0.2);
      r->AddActor(b);
    });
}

namespace
{
void DepthPeelingScene(vtkRenderer* r, int theta)
{
  r->UseDepthPeelingOn();
  r->AddActor(SphereActor(0.3, 0, 0.45, theta));
  vtkSmartPointer<vtkActor> a = SphereActor(-0.2, 0.1, 0.5, theta);
  a->GetProperty()->SetOpacity(0.4);
  a->GetProperty()->SetColor(0.2, 0.6, 1.0);
  r->AddActor(a);
  vtkSmartPointer<vtkActor> b = SphereActor(-0.45, -0.2, 0.35, theta);
  b->GetProperty()->SetOpacity(0.7);
  b->GetProperty()->SetColor(1.0, 0.5, 0.2);
  r->AddActor(b);
}
} // namespace

TEST_F(RenderTest, PassDraws_DepthPeelingBlendsSorted)
{
  // The renderer's depth peeling (VTK 9.2: vtkDualDepthPeelingPass): every translucent
  // fragment blended front to back, across actors, within the default 4 peels. ADAPTIVE too
  // (its opacities are written by the same alpha pass; its colours within 0.5/255 of PHONG's).
  ExpectMatchesVTK("depth peeling", [](vtkRenderer* r) { DepthPeelingScene(r, 32); });
  // Finer spheres: ADAPTIVE interpolates some faces (asserted), so its draws are ADAPTIVE's.
  vtkNew<vtkSoftwarePhongPass> adaptive;
  adaptive->SetShadingOverride(vtkSoftwarePhongPass::ADAPTIVE);
  adaptive->SetAdaptiveTolerance(8.0 / 255);
  adaptive->SetAdaptiveMinSavingOverCost(0); // (small spheres: the prediction would say no)
  ExpectMatchesVTK(
    "depth peeling, adaptive", [](vtkRenderer* r) { DepthPeelingScene(r, 64); },
    vtkSoftwarePhongPass::ADAPTIVE, 0.1, 1.3, adaptive);
  EXPECT_GT(adaptive->GetLastNumberOfAdaptiveGouraudTriangles(), 0)
    << adaptive->GetLastStatistics();
}

TEST_F(RenderTest, PassDraws_LookupTableAlphaPerFragment)
{
  // Colours with alpha below 1 make the actor translucent, each fragment with its colour's
  // opacity: point scalars through a lookup table whose alpha runs 0.15 → 1 (interpolated per
  // fragment, and looked up per pixel with InterpolateScalarsBeforeMapping), in front of an
  // opaque sphere.
  // The actor's opacity multiplies the colours' (VTK maps them with alpha 1). Flat shading with
  // cell scalars takes each face's opacity.
  const char* names[4] = { "lookup-table alpha", "lookup-table alpha, by texture",
    "lookup-table alpha, actor opacity 0.6", "lookup-table alpha, flat, cell scalars" };
  for (int variant = 0; variant < 4; ++variant)
  {
    const bool texture = variant == 1;
    ExpectMatchesVTK(names[variant],
      [texture, variant](vtkRenderer* r)
      {
        r->AddActor(SphereActor(0.3, 0, 0.45));
        vtkNew<vtkSphereSource> s;
        s->SetCenter(-0.2, 0.05, 0.3);
        s->SetRadius(0.5);
        s->SetThetaResolution(32);
        s->SetPhiResolution(16);
        vtkNew<vtkElevationFilter> e;
        e->SetInputConnection(s->GetOutputPort());
        e->SetLowPoint(-0.7, 0, 0);
        e->SetHighPoint(0.3, 0, 0);
        vtkNew<vtkLookupTable> lut;
        lut->SetHueRange(0.6, 0.0);
        lut->SetAlphaRange(0.15, 1.0);
        lut->Build();
        vtkNew<vtkPointDataToCellData> cells; // the scalars only: no cell normals
        cells->SetInputConnection(e->GetOutputPort());
        cells->ProcessAllArraysOff();
        cells->AddPointDataArray("Elevation");
        vtkNew<vtkPolyDataMapper> m;
        m->SetInputConnection(variant == 3 ? cells->GetOutputPort() : e->GetOutputPort());
        m->SetLookupTable(lut);
        m->SetInterpolateScalarsBeforeMapping(texture);
        vtkNew<vtkActor> a;
        a->SetMapper(m);
        a->GetProperty()->SetOpacity(variant == 2 ? 0.6 : 1.0);
        if (variant == 3)
        {
          a->GetProperty()->SetInterpolationToFlat();
        }
        r->AddActor(a);
      });
  }
}

TEST_F(RenderTest, PassDraws_StatisticsSayWhatWasLeftOut)
{
  vtkNew<vtkSoftwarePhongPass> pass;
  auto scene = [](vtkRenderer* r)
  {
    // Closed and outward, fine enough for 64-triangle blocks to face away: back blocks skipped.
    r->AddActor(SphereActor(-0.5, 0, 0.45, 128));
    vtkNew<vtkLineSource> line;
    line->SetResolution(3);
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputConnection(line->GetOutputPort());
    vtkNew<vtkActor> a;
    a->SetMapper(m);
    r->AddActor(a);
    vtkSmartPointer<vtkActor> glass = SphereActor(0.5, 0, 0.3);
    glass->GetProperty()->SetOpacity(0.5);
    r->AddActor(glass);
  };
  vtkSmartPointer<vtkImageData> image = Render(scene, pass);
  const vtkIdType triangles = pass->GetLastNumberOfTriangles();
  EXPECT_GT(pass->GetLastNumberOfTrianglesInSkippedBlocks(), 0);
  // In full view of the whole sphere: the blocks skipped face away, none is outside the view;
  // each holds at most 64 triangles.
  EXPECT_GT(pass->GetLastNumberOfBlocksFacingAway(), 0);
  EXPECT_EQ(pass->GetLastNumberOfBlocksOutsideTheView(), 0);
  EXPECT_LE(
    pass->GetLastNumberOfTrianglesInSkippedBlocks(), 64 * pass->GetLastNumberOfBlocksFacingAway());
  EXPECT_LE(
    pass->GetLastNumberOfTrianglesInSkippedBlocks() + pass->GetLastNumberOfRasterizedTriangles(),
    triangles);
  EXPECT_GT(pass->GetLastNumberOfFragments(), 0);
  EXPECT_EQ(pass->GetLastNumberOfSegments(), 3);
  EXPECT_EQ(pass->GetLastNumberOfPoints(), 0);
  EXPECT_EQ(pass->GetLastNumberOfTranslucentLayers(), 2); // front and back of the glass sphere
  const std::string text = pass->GetLastStatistics();
  EXPECT_NE(text.find(std::to_string(triangles) + " triangles"), std::string::npos) << text;
  EXPECT_NE(text.find("2 translucent layers"), std::string::npos) << text;
}

TEST_F(RenderTest, PassDraws_BlocksOutsideTheViewAreNotRead)
{
  vtkNew<vtkSoftwarePhongPass> pass; // zoomed into a fine sphere: most blocks lie outside
  pass->SetShadingOverride(vtkSoftwarePhongPass::PHONG);
  ExpectMatchesVTK(
    "zoomed in", [](vtkRenderer* r) { r->AddActor(SphereActor(0, 0, 0.5, 256)); },
    vtkSoftwarePhongPass::PHONG, 0.1, 6.0, pass);
  std::printf("[zoomed in] %s\n", pass->GetLastStatistics().c_str());
  EXPECT_GT(pass->GetLastNumberOfTrianglesInSkippedBlocks(), pass->GetLastNumberOfTriangles() / 2);
  EXPECT_GT(pass->GetLastNumberOfBlocksOutsideTheView(), pass->GetLastNumberOfBlocksFacingAway());
  EXPECT_LE(pass->GetLastNumberOfTrianglesInSkippedBlocks(),
    64 * (pass->GetLastNumberOfBlocksFacingAway() + pass->GetLastNumberOfBlocksOutsideTheView()));
}

TEST_F(RenderTest, PassDraws_OverflowingLightingIsWarnedNotSilentNaN)
{
  // kd = ks = 0 under a light whose attenuation × intensity overflows float: ∞·0 per pixel.
  vtkNew<vtkSoftwarePhongPass> pass;
  const std::vector<std::string>& warnings = RecordWarnings(pass);
  auto scene = [](vtkRenderer* r)
  {
    vtkSmartPointer<vtkActor> a = SphereActor(0, 0, 0.5);
    a->GetProperty()->SetDiffuse(0);
    a->GetProperty()->SetSpecular(0);
    r->AddActor(a);
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180);
    light->SetPosition(0, 0, 3);
    light->SetIntensity(1e10);
    light->SetAttenuationValues(1e-30, 0, 0);
    r->AddLight(light);
  };
  vtkSmartPointer<vtkImageData> image = Render(scene, pass);
  vtkDataArray* hdr = pass->GetHDRImage()->GetPointData()->GetScalars();
  vtkIdType nan = 0;
  for (vtkIdType i = 0; i < hdr->GetNumberOfTuples(); ++i)
  {
    nan += std::isnan(hdr->GetComponent(i, 0)) ? 1 : 0;
  }
  ASSERT_GT(nan, 0); // float cannot hold att·Ip here
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(std::to_string(nan) + " pixel(s) came out NaN"), std::string::npos)
    << warnings[0];
}
