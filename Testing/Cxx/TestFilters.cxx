// SPDX-License-Identifier: BSD-3-Clause
// vtkOpenMeshNormals and vtkPhongIntensityFilter against analytic values, VTK's own geometry
// routines and the core evaluated independently.
#include "FilterTestUtil.h"

using namespace filtertest;

TEST(OpenMeshNormals, SphereVertexNormalsApproachTheAnalyticNormal)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(96, 48);
  for (int w = 0; w < 3; ++w)
  {
    vtkNew<vtkOpenMeshNormals> normals;
    normals->SetInputData(sphere);
    normals->SetSplitting(false);
    normals->SetVertexNormalWeighting(w);
    normals->Update();
    vtkPolyData* out = normals->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
    vtkDataArray* n = out->GetPointData()->GetNormals();
    ASSERT_NE(n, nullptr);
    double worst = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const V p = Tuple(out->GetPoints()->GetData(), i);
      worst = std::max(worst, AngleBetween(Tuple(n, i), glm::normalize(p)));
    }
    // Stated tolerances on a 96x48 UV sphere (measured 0.385, 0.641, 0.040 degrees): the
    // split quads make unweighted and area weights lopsided (worst next to the poles for
    // unweighted, everywhere for area); corner angles are symmetric, so angle weighting is
    // ten times closer to the truth.
    const double tolerance[3] = { 0.4, 0.65, 0.045 };
    EXPECT_LT(vtkMath::DegreesFromRadians(worst), tolerance[w]) << "weighting " << w;
  }
}

TEST(OpenMeshNormals, CellNormalsAreNewellAndCreasesSplit)
{
  vtkSmartPointer<vtkPolyData> cube = Cube();
  // Merge the cube's 24 points into 8 so there is something to split.
  vtkNew<vtkPolyData> merged;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  for (int k = 0; k < 8; ++k)
  {
    pts->InsertNextPoint(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  }
  const vtkIdType quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (auto& q : quads)
  {
    polys->InsertNextCell(4, q);
  }
  merged->SetPoints(pts);
  merged->SetPolys(polys);
  vtkNew<vtkOpenMeshNormals> normals;
  normals->SetInputData(merged);
  normals->Update();
  vtkPolyData* out = normals->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 24);
  vtkDataArray* cn = out->GetCellData()->GetNormals();
  vtkDataArray* pn = out->GetPointData()->GetNormals();
  for (vtkIdType c = 0; c < 6; ++c)
  {
    double ref[3];
    vtkPolygon::ComputeNormal(merged->GetPoints(), 4, quads[c], ref); // VTK's own Newell
    EXPECT_LT(AngleBetween(Tuple(cn, c), V(ref[0], ref[1], ref[2])), 1e-15);
    vtkIdType npts;
    const vtkIdType* ids;
    out->GetPolys()->GetCellAtId(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      EXPECT_LT(AngleBetween(Tuple(pn, ids[k]), Tuple(cn, c)), 1e-15); // split: face normal
    }
  }
  normals->SetFeatureAngle(120);
  normals->Update();
  EXPECT_EQ(normals->GetOutput()->GetNumberOfPoints(), 8);
}

TEST(OpenMeshNormals, NonManifoldFacesAreKeptAndCounted)
{
  vtkNew<vtkPolyData> fin;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  pts->InsertNextPoint(0.5, 1, 0);
  pts->InsertNextPoint(0.5, -1, 0);
  pts->InsertNextPoint(0.5, 0, 1);
  vtkNew<vtkCellArray> tris;
  const vtkIdType t[3][3] = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  for (auto& tri : t)
  {
    tris->InsertNextCell(3, tri);
  }
  fin->SetPoints(pts);
  fin->SetPolys(tris);
  vtkNew<vtkOpenMeshNormals> normals;
  Messages messages(normals);
  normals->SetInputData(fin);
  normals->SetSplitting(false);
  normals->Update();
  EXPECT_EQ(messages.errors, 0);
  EXPECT_EQ(messages.warnings, 1);
  EXPECT_NE(messages.last.find("non-manifold"), std::string::npos) << messages.last;
  EXPECT_EQ(normals->GetNumberOfNonManifoldFaces(), 1);
  vtkPolyData* out = normals->GetOutput();
  EXPECT_EQ(out->GetNumberOfPolys(), 3);
  EXPECT_LT(
    AngleBetween(Tuple(out->GetPointData()->GetNormals(), 0), glm::normalize(V(0, -1, 2))), 1e-14);
}

TEST(PhongIntensity, CubeFlatIsExact)
{
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputData(Cube());
  f->SetAmbient(0.1);
  f->SetDiffuse(0.8);
  f->SetSpecular(0.0);
  f->AddLight(Directional(V(1, 2, 3)));
  f->Update();
  vtkDataArray* I = f->GetOutput()->GetCellData()->GetArray("PhongIntensity");
  vtkDataArray* C = f->GetOutput()->GetCellData()->GetArray("PhongColor");
  vtkDataArray* N = f->GetOutput()->GetCellData()->GetNormals();
  ASSERT_TRUE(I && C && N);
  const double s14 = std::sqrt(14.0);
  for (vtkIdType c = 0; c < 6; ++c)
  {
    const V n = Tuple(N, c);
    const double NoL = std::max(0.0, (n.x + 2 * n.y + 3 * n.z) / s14);
    const double expected = 0.1 + 0.8 * NoL;
    EXPECT_NEAR(I->GetComponent(c, 0), expected, 1e-15) << "face " << c;
    EXPECT_EQ(C->GetComponent(c, 1), std::nearbyint(float(expected) * 255.0f));
  }
}

TEST(PhongIntensity, FlatMatchesCoreAtCentroidWithNewellNormal)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 12);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.5, -3, 2);
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputData(sphere);
  f->SetCamera(camera);
  f->SetSpecular(0.6);
  f->SetSpecularPower(20);
  f->SetDiffuseColor(1, 0.5, 0.2);
  vtkSmartPointer<vtkLight> spot = Directional(V(0, -2, 2));
  spot->PositionalOn();
  spot->SetConeAngle(40);
  spot->SetAttenuationValues(1, 0.2, 0.1);
  f->AddLight(spot);
  f->AddLight(Directional(V(1, 0, 0), 0.5));
  f->Update();
  vtkDataArray* I = f->GetOutput()->GetCellData()->GetArray("PhongIntensity");

  // Independent evaluation: VTK computes centroid and normal, the core shades.
  std::vector<phong::Light<double>> lights(2);
  lights[0].Positional = true;
  lights[0].Position = V(0, -2, 2);
  lights[0].Direction = glm::normalize(V(0, 2, -2));
  lights[0].ConeAngle = 40;
  lights[0].Attenuation = V(1, 0.2, 0.1);
  lights[1].Direction = V(-1, 0, 0);
  lights[1].Color = V(0.5);
  phong::Scene<double> scene;
  scene.Lights = lights.data();
  scene.NumberOfLights = 2;
  scene.Eye.Position = V(0.5, -3, 2);
  phong::Material<double> m;
  m.Ambient = 0.1;
  m.Diffuse = 0.7;
  m.Specular = 0.6;
  m.SpecularPower = 20;
  m.DiffuseColor = V(1, 0.5, 0.2);
  double worst = 0;
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    sphere->GetPolys()->GetCellAtId(c, npts, ids);
    double n[3];
    vtkPolygon::ComputeNormal(sphere->GetPoints(), static_cast<int>(npts), ids, n);
    V centroid(0);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      centroid += Tuple(sphere->GetPoints()->GetData(), ids[k]) / double(npts);
    }
    const V ref = phong::shade(m, scene, centroid, V(n[0], n[1], n[2]));
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::fabs(I->GetComponent(c, k) - ref[k]));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(PhongIntensity, GouraudSphereAgainstAnalyticNormals)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(96, 48);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 5);
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputData(sphere);
  f->SetCamera(camera);
  f->SetShadingModeToGouraud();
  f->SetVertexNormalWeightingToAngle(); // within 0.045 degree of the analytic normal
  f->SetSpecular(0.5);
  f->SetSpecularPower(10);
  f->AddLight(Directional(V(1, 1, 2)));
  f->Update();
  vtkPolyData* out = f->GetOutput();
  vtkDataArray* I = out->GetPointData()->GetArray("PhongIntensity");
  ASSERT_NE(I, nullptr);
  EXPECT_EQ(out->GetCellData()->GetArray("PhongIntensity"), nullptr);

  phong::Light<double> light;
  light.Direction = -glm::normalize(V(1, 1, 2));
  phong::Scene<double> scene;
  scene.Lights = &light;
  scene.NumberOfLights = 1;
  scene.Eye.Position = V(0, 0, 5);
  phong::Material<double> m;
  m.Ambient = 0.1;
  m.Diffuse = 0.7;
  m.Specular = 0.5;
  m.SpecularPower = 10;
  double worst = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const V p = Tuple(out->GetPoints()->GetData(), i);
    worst = std::max(
      worst, std::fabs(I->GetComponent(i, 0) - phong::shade(m, scene, p, glm::normalize(p)).x));
  }
  // Normal error <= 0.045 deg = 7.9e-4 rad (above); dI/dangle <= kd + 2*ks*n = 10.7 per radian
  // bounds the intensity error by 8.4e-3; measured well below.
  EXPECT_LT(worst, 8.4e-3);
}

TEST(PhongIntensity, StripsPolygonsVertsAndLines)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 3);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(tri->GetOutputPort());
  stripper->Update();
  vtkNew<vtkPolyData> mixed;
  mixed->DeepCopy(stripper->GetOutput());
  ASSERT_GT(mixed->GetNumberOfStrips(), 0);
  ASSERT_EQ(mixed->GetNumberOfPolys(), 0);
  // Add one vertex cell, one line and one hexagon in the plane z = 0.
  vtkNew<vtkCellArray> verts, lines, polys;
  const vtkIdType v0 = 0, line[2] = { 0, 1 };
  verts->InsertNextCell(1, &v0);
  lines->InsertNextCell(2, line);
  vtkPoints* pts = mixed->GetPoints();
  vtkIdType hex[6];
  for (int k = 0; k < 6; ++k)
  {
    hex[k] =
      pts->InsertNextPoint(3 + std::cos(k * vtkMath::Pi() / 3), std::sin(k * vtkMath::Pi() / 3), 0);
  }
  polys->InsertNextCell(6, hex);
  mixed->SetVerts(verts);
  mixed->SetLines(lines);
  mixed->SetPolys(polys);
  const vtkIdType nStrips = mixed->GetNumberOfStrips();
  vtkNew<vtkIntArray> tag;
  tag->SetName("tag");
  for (vtkIdType c = 0; c < mixed->GetNumberOfCells(); ++c)
  {
    tag->InsertNextValue(static_cast<int>(100 + c));
  }
  mixed->GetCellData()->AddArray(tag);

  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputData(mixed);
  f->SetSpecular(0);
  f->AddLight(Directional(V(0, 0, 1)));
  f->Update();
  vtkPolyData* out = f->GetOutput();
  EXPECT_EQ(out->GetNumberOfStrips(), 0);
  EXPECT_EQ(out->GetNumberOfVerts(), 1);
  EXPECT_EQ(out->GetNumberOfLines(), 1);
  EXPECT_EQ(out->GetNumberOfPolys(), 1 + 2 * 4 * 3); // hexagon + the strips' 24 triangles
  vtkDataArray* I = out->GetCellData()->GetArray("PhongIntensity");
  vtkDataArray* outTag = out->GetCellData()->GetArray("tag");
  ASSERT_TRUE(I && outTag);
  EXPECT_NEAR(I->GetComponent(0, 0), 0.1, 1e-15); // vertex: ambient only
  EXPECT_NEAR(I->GetComponent(1, 0), 0.1, 1e-15); // line: ambient only
  for (vtkIdType c = 2; c < out->GetNumberOfCells(); ++c)
  {
    EXPECT_NEAR(I->GetComponent(c, 0), 0.8, 1e-15) << "cell " << c; // facing the light
  }
  EXPECT_EQ(outTag->GetComponent(0, 0), 100);
  EXPECT_EQ(outTag->GetComponent(1, 0), 101);
  EXPECT_EQ(outTag->GetComponent(2, 0), 102); // hexagon (input polys precede strips)
  // Strip triangles carry their strip's tag, in strip order.
  for (vtkIdType c = 3; c < out->GetNumberOfCells(); ++c)
  {
    const double t = outTag->GetComponent(c, 0);
    EXPECT_GE(t, 103);
    EXPECT_LT(t, 103 + nStrips);
    EXPECT_GE(t, outTag->GetComponent(c - 1, 0));
  }
}
