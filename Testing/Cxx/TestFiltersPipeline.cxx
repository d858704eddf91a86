// SPDX-License-Identifier: BSD-3-Clause
// vtkPhongIntensityFilter as a pipeline member: arrays passed through, bad input, the relight
// cache, light types, progress and abort, indexed lights, ghost cells.
#include "FilterTestUtil.h"

using namespace filtertest;

TEST(PhongIntensity, EveryInputArrayPassesThrough)
{
  vtkSmartPointer<vtkPolyData> in = Sphere(16, 8);
  vtkNew<vtkDoubleArray> pid;
  pid->SetName("pid");
  for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
  {
    pid->InsertNextValue(static_cast<double>(i));
  }
  in->GetPointData()->AddArray(pid);
  vtkNew<vtkIntArray> cid;
  cid->SetName("cid");
  for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
  {
    cid->InsertNextValue(static_cast<int>(c));
  }
  in->GetCellData()->AddArray(cid);
  for (int mode = 0; mode < 3; ++mode)
  {
    vtkNew<vtkPhongIntensityFilter> f;
    f->SetInputData(in);
    f->SetShadingMode(mode == 0 ? vtkPhongIntensityFilter::FLAT : vtkPhongIntensityFilter::GOURAUD);
    f->SetSplitting(mode == 2);
    f->SetFeatureAngle(10); // the 16x8 sphere has creases sharper than 10 degrees
    f->Update();
    vtkPolyData* out = f->GetOutput();
    vtkDataArray* opid = out->GetPointData()->GetArray("pid");
    vtkDataArray* ocid = out->GetCellData()->GetArray("cid");
    ASSERT_TRUE(opid && ocid) << "mode " << mode;
    if (mode == 2)
    {
      EXPECT_GT(out->GetNumberOfPoints(), in->GetNumberOfPoints());
    }
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      // Each output point is (a copy of) the input point its "pid" names.
      const vtkIdType origin = static_cast<vtkIdType>(opid->GetComponent(i, 0));
      EXPECT_EQ(Tuple(out->GetPoints()->GetData(), i), Tuple(in->GetPoints()->GetData(), origin));
    }
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      EXPECT_EQ(ocid->GetComponent(c, 0), c);
    }
  }
}

TEST(PhongIntensity, BadInputIsAnErrorNotACrash)
{
  // Our messages go to the observers; the executive's "returned failure" lines printed on the
  // console are expected (GlobalWarningDisplayOff would silence the events themselves).
  auto run = [](vtkPolyData* input, auto configure)
  {
    vtkNew<vtkPhongIntensityFilter> f;
    Messages m(f);
    configure(f.Get());
    f->SetInputData(input);
    f->Update();
    return m;
  };
  auto none = [](vtkPhongIntensityFilter*) {};

  vtkSmartPointer<vtkPolyData> nan = Sphere(8, 4);
  nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  Messages m1 = run(nan, none);
  EXPECT_EQ(m1.errors, 1);
  EXPECT_NE(m1.last.find("non-finite"), std::string::npos) << m1.last;

  Messages m2 = run(Sphere(8, 4), [](vtkPhongIntensityFilter* f) { f->SetSpecularPower(-1); });
  EXPECT_EQ(m2.errors, 1);
  EXPECT_NE(m2.last.find("SpecularPower"), std::string::npos) << m2.last;

  vtkNew<vtkPolyData> linesOnly;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType l[2] = { 0, 1 };
  lines->InsertNextCell(2, l);
  linesOnly->SetPoints(pts);
  linesOnly->SetLines(lines);
  Messages m3 = run(linesOnly, none);
  EXPECT_EQ(m3.errors, 1);
  EXPECT_NE(m3.last.find("no polygons"), std::string::npos) << m3.last;

  vtkNew<vtkPolyData> empty;
  Messages m4 = run(empty, none);
  EXPECT_EQ(m4.errors, 0);

  Messages m5 = run(Sphere(8, 4),
    [](vtkPhongIntensityFilter* f)
    {
      vtkNew<vtkLight> bad;
      bad->PositionalOn();
      bad->SetAttenuationValues(0, 0, 0);
      f->AddLight(bad);
    });
  EXPECT_EQ(m5.errors, 1);
  EXPECT_NE(m5.last.find("attenuation"), std::string::npos) << m5.last;

  vtkNew<vtkPolyData> badIds;
  badIds->SetPoints(pts);
  vtkNew<vtkCellArray> tri;
  const vtkIdType t[3] = { 0, 1, 7 };
  tri->InsertNextCell(3, t);
  badIds->SetPolys(tri);
  Messages m6 = run(badIds, [](vtkPhongIntensityFilter* f) { f->SetShadingModeToGouraud(); });
  EXPECT_GE(m6.errors, 1);
  EXPECT_NE(m6.last.find("point 7"), std::string::npos) << m6.last;
}

TEST(PhongIntensity, RelightReusesNormalsAndTopology)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(32, 16);
  vtkSmartPointer<vtkLight> light = Directional(V(0, 0, 1));
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 5);
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputData(sphere);
  f->SetCamera(camera);
  f->SetShadingModeToGouraud();
  f->AddLight(light);
  f->Update();
  EXPECT_EQ(f->GetNumberOfNormalComputations(), 1);
  const double before =
    f->GetOutput()->GetPointData()->GetArray("PhongIntensity")->GetComponent(0, 0);
  f->SetAmbient(0.4);
  f->Update();
  light->SetIntensity(0.5); // modifying an added light re-executes through GetMTime
  f->Update();
  EXPECT_EQ(f->GetNumberOfNormalComputations(), 1);
  const double after =
    f->GetOutput()->GetPointData()->GetArray("PhongIntensity")->GetComponent(0, 0);
  // Point 0 is the north pole: N = L = V, so I = ka + Ip*(kd + ks).
  EXPECT_NEAR(before, 0.1 + 0.7 + 0.2, 1e-12);
  EXPECT_NEAR(after, 0.4 + 0.5 * (0.7 + 0.2), 1e-12);
  f->SetVertexNormalWeightingToAngle();
  f->Update();
  EXPECT_EQ(f->GetNumberOfNormalComputations(), 2);
  sphere->Modified();
  f->Update();
  EXPECT_EQ(f->GetNumberOfNormalComputations(), 3);
}

TEST(PhongIntensity, StatisticsSayWhatWasLeftOut)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(32, 16);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 5);
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputData(sphere);
  f->SetCamera(camera);
  f->SetShadingModeToGouraud();
  f->AddLight(Directional(V(0, 0, 1)));
  vtkNew<vtkLight> local;
  local->SetPositional(true);
  local->SetPosition(1, 2, 3);
  f->AddLight(local);
  f->Update();
  const vtkIdType n = sphere->GetNumberOfPoints();
  EXPECT_EQ(f->GetLastNumberOfShadedElements(), n);
  EXPECT_EQ(f->GetLastNumberOfLightEvaluations(), 2 * n);
  EXPECT_EQ(f->GetLastNumberOfSkippedSpecularTerms(), 0);
  EXPECT_EQ(f->GetLastNumberOfSkippedAttenuations(), n); // the directional light's
  EXPECT_FALSE(f->GetLastNormalsReused());
  f->SetSpecular(0.0);
  f->SetShadingModeToFlat();
  f->Update();
  const vtkIdType faces = sphere->GetNumberOfPolys();
  EXPECT_EQ(f->GetLastNumberOfShadedElements(), faces);
  EXPECT_EQ(f->GetLastNumberOfSkippedSpecularTerms(), 2 * faces);
  f->SetAmbient(0.3); // lighting only: the flat geometry is reused
  f->Update();
  EXPECT_TRUE(f->GetLastNormalsReused());
  const std::string text = f->GetLastStatistics();
  EXPECT_NE(text.find(std::to_string(2 * faces) + " specular terms (ks = 0)"), std::string::npos)
    << text;
  EXPECT_NE(text.find("reused"), std::string::npos) << text;
}

TEST(PhongIntensity, CameraLightAndHeadlightResolveLikeTheRenderer)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(16, 8);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(2, -3, 4);
  camera->SetFocalPoint(0.1, 0.2, 0);
  camera->SetViewUp(0, 0, 1);
  auto run = [&](vtkLight* light)
  {
    vtkNew<vtkPhongIntensityFilter> f;
    f->SetInputData(sphere);
    f->SetCamera(camera);
    f->AddLight(light);
    f->Update();
    vtkNew<vtkDoubleArray> copy;
    copy->DeepCopy(f->GetOutput()->GetCellData()->GetArray("PhongIntensity"));
    return vtkSmartPointer<vtkDoubleArray>(copy);
  };
  vtkNew<vtkLight> head, cameraLight, scene;
  head->SetLightTypeToHeadlight();
  cameraLight->SetLightTypeToCameraLight(); // (0,0,1) -> (0,0,0) in camera space is a headlight
  cameraLight->SetPosition(0, 0, 1);
  cameraLight->SetFocalPoint(0, 0, 0);
  scene->SetLightTypeToSceneLight();
  scene->SetPosition(camera->GetPosition());
  scene->SetFocalPoint(camera->GetFocalPoint());
  auto a = run(head), b = run(cameraLight), c = run(scene);
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    EXPECT_NEAR(a->GetValue(i), b->GetValue(i), 1e-12);
    EXPECT_NEAR(a->GetValue(i), c->GetValue(i), 1e-12);
  }
}

TEST(PhongIntensity, VTKCompatibleHeadlightAndBackFaces)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 5);
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputData(Cube());
  f->SetCamera(camera);
  f->SetVTKCompatible(true);
  f->SetAmbientLightColor(0.5, 0.5, 0.5); // ignored by VTK's equation
  f->SetSpecularPower(2);
  f->Update(); // no light: one default headlight, VTK's "complexity 1" path
  vtkDataArray* I = f->GetOutput()->GetCellData()->GetArray("PhongIntensity");
  vtkDataArray* N = f->GetOutput()->GetCellData()->GetNormals();
  for (vtkIdType c = 0; c < 6; ++c)
  {
    const V n = Tuple(N, c);
    // Front (+z) and back (-z, lit flipped) face the view axis; the sides get VTK's 1e-6 floor.
    const double df = std::fabs(n.z) > 0.5 ? 1.0 : 1e-6;
    EXPECT_NEAR(I->GetComponent(c, 0), 0.1 + 0.7 * df + 0.2 * df * df, 1e-15) << "face " << c;
  }
}

TEST(PhongIntensity, ReportsProgressAndPrintsEveryParameter)
{
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputData(Sphere(400, 400)); // > 100000 shaded points: the sliced kernel path
  f->SetShadingModeToGouraud();
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&progress);
  cb->SetCallback(
    [](vtkObject* o, unsigned long, void* p, void*) {
      static_cast<std::vector<double>*>(p)->push_back(static_cast<vtkAlgorithm*>(o)->GetProgress());
    });
  f->AddObserver(vtkCommand::ProgressEvent, cb);
  f->Update();
  ASSERT_GE(progress.size(), 10u);
  EXPECT_EQ(progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  std::ostringstream os;
  f->SetSpecularPower(17);
  f->Print(os);
  for (const char* expected : { "ShadingMode: Gouraud", "SpecularPower: 17",
         "AmbientLightColor: (1, 1, 1)", "SpecularModel: Phong", "VTKCompatible: Off",
         "VertexNormalWeighting: Unweighted", "NumberOfNormalComputations: 1" })
  {
    EXPECT_NE(os.str().find(expected), std::string::npos) << expected;
  }
}

// Abort raised by an observer of this filter's progress reaches the inner normals filter
// (CheckAbort through the container algorithm, or the flag passed down on VTK 9.1) and leaves an
// empty output without an error; an update without abort then runs whole.
TEST(PhongIntensity, AbortReachesTheInnerNormalsAndLeavesNoOutput)
{
  struct Abort
  {
    double Above = 0.0;       ///< abort on the first progress past this
    std::vector<double> Seen; ///< (VTK >= 9.3's executive reports 1.0 even after an abort)
    bool Between(double lo, double hi) const
    {
      return std::any_of(Seen.begin(), Seen.end(), [&](double p) { return p > lo && p < hi; });
    }
  } abort;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&abort);
  cb->SetCallback(
    [](vtkObject* o, unsigned long, void* p, void*)
    {
      auto* a = static_cast<Abort*>(p);
      auto* f = static_cast<vtkAlgorithm*>(o);
      a->Seen.push_back(f->GetProgress());
      if (f->GetProgress() > a->Above)
      {
        f->SetAbortExecute(1);
      }
    });
  vtkNew<vtkPhongIntensityFilter> f;
  Messages messages(f);
  f->SetInputData(Sphere(400, 400)); // > 100000 shaded points: the sliced kernel path
  f->SetShadingModeToGouraud();
  const unsigned long tag = f->AddObserver(vtkCommand::ProgressEvent, cb);
  f->Update(); // aborts at the inner filter's first progress (0.1 of its 70%)
  EXPECT_EQ(messages.errors, 0) << messages.last;
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(f->GetNumberOfNormalComputations(), 0);
  // The inner filter stops at its 0.3 (our 0.21) and never reports its mesh built (0.7 * 0.7).
  EXPECT_FALSE(abort.Between(0.7 * 0.3 + 1e-9, 0.7 - 1e-9)) << "the inner filter went on";

  abort = Abort{ 0.75, {} }; // now in the intensity kernel, after the normals
  f->SetAbortExecute(0);     // VTK >= 9.3 keeps the flag between executions; 9.1 resets it
  f->Modified();
  f->Update();
  EXPECT_EQ(messages.errors, 0) << messages.last;
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(f->GetNumberOfNormalComputations(), 1);
  EXPECT_FALSE(abort.Between(0.76 + 1e-9, 1.0)) << "slices after the abort ran"; // 0.7 + 0.3 * 2/10

  f->RemoveObserver(tag);
  f->SetAbortExecute(0);
  f->Modified();
  f->Update(); // relights from the cache kept by the aborted run
  EXPECT_EQ(messages.errors, 0) << messages.last;
  EXPECT_EQ(f->GetNumberOfNormalComputations(), 1);
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 400 * 398 + 2);
  EXPECT_NE(f->GetOutput()->GetPointData()->GetArray("PhongColor"), nullptr);
}

TEST(PhongIntensity, IndexedLightsAndViewerMatchObjectAPI)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 12);
  vtkNew<vtkPhongIntensityFilter> byIndex;
  byIndex->SetInputData(sphere);
  byIndex->SetViewerPosition(1, 2, 5);
  byIndex->SetLightType(0, 1); // headlight
  byIndex->SetLightIntensity(0, 0.6);
  byIndex->SetLightPositional(1, 1);
  byIndex->SetLightPosition(1, 2, 0, 2);
  byIndex->SetLightColor(1, 1, 0.5, 0.25);
  byIndex->SetLightAttenuation(1, 1, 0.1, 0.05);
  byIndex->SetLightConeAngle(1, 50);
  byIndex->SetLightExponent(1, 2);
  byIndex->SetLightSwitch(2, 0); // exists, switched off
  EXPECT_EQ(byIndex->GetLights()->GetNumberOfItems(), 3);
  EXPECT_EQ(byIndex->GetLight(16), nullptr);
  byIndex->Update();

  vtkNew<vtkCamera> camera;
  camera->SetPosition(1, 2, 5);
  vtkNew<vtkLight> head, spot;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.6);
  spot->SetLightTypeToSceneLight();
  spot->PositionalOn();
  spot->SetPosition(2, 0, 2);
  spot->SetDiffuseColor(1, 0.5, 0.25);
  spot->SetAttenuationValues(1, 0.1, 0.05);
  spot->SetConeAngle(50);
  spot->SetExponent(2);
  vtkNew<vtkPhongIntensityFilter> byObject;
  byObject->SetInputData(sphere);
  byObject->SetCamera(camera);
  byObject->AddLight(head);
  byObject->AddLight(spot);
  byObject->Update();
  vtkDataArray* a = byIndex->GetOutput()->GetCellData()->GetArray("PhongIntensity");
  vtkDataArray* b = byObject->GetOutput()->GetCellData()->GetArray("PhongIntensity");
  double worst = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::fabs(a->GetComponent(i, c) - b->GetComponent(i, c)));
    }
  }
  EXPECT_EQ(worst, 0.0);
  // A light property change re-executes without recomputing anything else.
  const double before = a->GetComponent(0, 0);
  byIndex->SetLightIntensity(0, 0.1);
  byIndex->Update();
  EXPECT_NE(
    byIndex->GetOutput()->GetCellData()->GetArray("PhongIntensity")->GetComponent(0, 0), before);
}

TEST(PhongIntensity, GhostCellsGiveBoundaryPointsTheirSerialValues)
{
  // One "piece" (cells with x < 0) plus a ring of ghost cells, as an MPI pipeline delivers it.
  vtkSmartPointer<vtkPolyData> full = Sphere(32, 16);
  auto shade = [](vtkPolyData* in)
  {
    vtkNew<vtkPhongIntensityFilter> f;
    f->SetInputData(in);
    f->SetShadingModeToGouraud();
    f->SetSpecular(0.5);
    f->Update();
    vtkNew<vtkPolyData> out;
    out->DeepCopy(f->GetOutput());
    return vtkSmartPointer<vtkPolyData>(out);
  };
  vtkSmartPointer<vtkPolyData> reference = shade(full);
  auto piece = [&](bool withGhosts)
  {
    std::vector<char> owned(full->GetNumberOfCells()), ghost(full->GetNumberOfCells(), 0);
    std::vector<char> ownedPoint(full->GetNumberOfPoints(), 0);
    for (vtkIdType c = 0; c < full->GetNumberOfCells(); ++c)
    {
      double b[6];
      full->GetCellBounds(c, b);
      owned[c] = b[0] + b[1] < 0;
      if (owned[c])
      {
        vtkIdType n;
        const vtkIdType* ids;
        full->GetPolys()->GetCellAtId(c, n, ids);
        for (vtkIdType k = 0; k < n; ++k)
        {
          ownedPoint[ids[k]] = 1;
        }
      }
    }
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    for (vtkIdType c = 0; c < full->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      full->GetPolys()->GetCellAtId(c, n, ids);
      bool touches = false;
      for (vtkIdType k = 0; k < n; ++k)
      {
        touches = touches || ownedPoint[ids[k]];
      }
      if (owned[c] || (withGhosts && touches))
      {
        polys->InsertNextCell(n, ids);
        ghosts->InsertNextValue(owned[c] ? 0 : vtkDataSetAttributes::DUPLICATECELL);
      }
    }
    vtkNew<vtkPolyData> p;
    p->SetPoints(full->GetPoints());
    p->SetPolys(polys);
    p->GetCellData()->AddArray(ghosts);
    return shade(p);
  };
  auto worstAtOwnedPoints = [&](vtkPolyData* out)
  {
    std::vector<char> used(out->GetNumberOfPoints(), 0);
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      out->GetPolys()->GetCellAtId(c, n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        used[ids[k]] = 1;
      }
    }
    // Match points by position: removing ghost cells may renumber the points.
    std::map<std::array<double, 3>, double> truth;
    vtkDataArray* R = reference->GetPointData()->GetArray("PhongIntensity");
    for (vtkIdType i = 0; i < reference->GetNumberOfPoints(); ++i)
    {
      double p[3];
      reference->GetPoint(i, p);
      truth[{ p[0], p[1], p[2] }] = R->GetComponent(i, 0);
    }
    double worst = 0;
    vtkDataArray* I = out->GetPointData()->GetArray("PhongIntensity");
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      if (used[i])
      {
        double p[3];
        out->GetPoint(i, p);
        worst = std::max(worst, std::fabs(I->GetComponent(i, 0) - truth.at({ p[0], p[1], p[2] })));
      }
    }
    return worst;
  };
  vtkSmartPointer<vtkPolyData> withGhosts = piece(true), without = piece(false);
  EXPECT_EQ(withGhosts->GetCellGhostArray(), nullptr) << "ghost cells are removed from the output";
  EXPECT_EQ(withGhosts->GetNumberOfCells(), without->GetNumberOfCells());
  EXPECT_LT(worstAtOwnedPoints(withGhosts), 1e-12);
  EXPECT_GT(worstAtOwnedPoints(without), 1e-3) << "without ghosts the boundary points differ";
}
