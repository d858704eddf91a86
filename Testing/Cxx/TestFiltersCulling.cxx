// SPDX-License-Identifier: BSD-3-Clause
// What a material cannot show costs nothing: ambient-only materials compute no normals, black
// lights and spot lights whose cone misses the input (or a slice of it) are left out, and the
// intensities are the same bits as with LightCulling off (every light, normals always).
#include "FilterTestUtil.h"
#include "LightReach.h"

#include <cstring>
#include <random>

using namespace filtertest;

namespace
{
/// A spot light at `at` shining towards `to` with half-angle `cone` degrees.
vtkSmartPointer<vtkLight> Spot(const V& at, const V& to, double cone)
{
  vtkNew<vtkLight> l;
  l->SetLightTypeToSceneLight();
  l->PositionalOn();
  l->SetPosition(at.x, at.y, at.z);
  l->SetFocalPoint(to.x, to.y, to.z);
  l->SetConeAngle(cone);
  l->SetAttenuationValues(1, 0, 0);
  return l;
}

/// The filter's intensities with LightCulling off (the reference), in the same settings.
vtkSmartPointer<vtkDataArray> Reference(vtkPhongIntensityFilter* f)
{
  f->LightCullingOff();
  f->Update();
  vtkSmartPointer<vtkDataArray> a = f->GetShadingMode() == vtkPhongIntensityFilter::FLAT
    ? f->GetOutput()->GetCellData()->GetArray("PhongIntensity")
    : f->GetOutput()->GetPointData()->GetArray("PhongIntensity");
  vtkSmartPointer<vtkDataArray> copy = vtkSmartPointer<vtkDataArray>::Take(a->NewInstance());
  copy->DeepCopy(a);
  f->LightCullingOn();
  f->Update();
  return copy;
}

vtkDataArray* Intensity(vtkPhongIntensityFilter* f)
{
  vtkDataSetAttributes* d = f->GetShadingMode() == vtkPhongIntensityFilter::FLAT
    ? static_cast<vtkDataSetAttributes*>(f->GetOutput()->GetCellData())
    : static_cast<vtkDataSetAttributes*>(f->GetOutput()->GetPointData());
  return d->GetArray("PhongIntensity");
}

/// Bit-for-bit equality of two double arrays; the number of differing values.
vtkIdType Differences(vtkDataArray* a, vtkDataArray* b)
{
  EXPECT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
  const auto* x = static_cast<const double*>(a->GetVoidPointer(0));
  const auto* y = static_cast<const double*>(b->GetVoidPointer(0));
  vtkIdType bad = 0;
  for (vtkIdType i = 0; i < std::min(a->GetNumberOfValues(), b->GetNumberOfValues()); ++i)
  {
    bad += std::memcmp(x + i, y + i, sizeof(double)) != 0;
  }
  return bad;
}

vtkSmartPointer<vtkPolyData> BareSphere()
{
  vtkSmartPointer<vtkPolyData> s = Sphere(48, 24);
  s->GetPointData()->Initialize(); // no source normals: "Normals" would come from the filter
  vtkNew<vtkDoubleArray> t;
  t->SetName("Temperature");
  t->SetNumberOfTuples(s->GetNumberOfPoints());
  for (vtkIdType i = 0; i < s->GetNumberOfPoints(); ++i)
  {
    t->SetValue(i, 0.5 * double(i));
  }
  s->GetPointData()->AddArray(t);
  return s;
}
}

TEST(PhongCulling, AmbientOnlyComputesNoNormalsAndAKdChangeDoes)
{
  vtkSmartPointer<vtkPolyData> sphere = BareSphere();
  for (int mode : { vtkPhongIntensityFilter::GOURAUD, vtkPhongIntensityFilter::FLAT })
  {
    vtkNew<vtkPhongIntensityFilter> f;
    f->SetInputData(sphere);
    f->SetShadingMode(mode);
    f->SplittingOn(); // nothing to split on without normals
    f->AddLight(Directional(V(1, 2, 3)));
    f->SetDiffuse(0.0);
    f->SetSpecular(0.0);
    f->SetAmbient(0.3);
    f->SetAmbientColor(0.2, 0.5, 0.9);
    f->Update();
    SCOPED_TRACE(mode == vtkPhongIntensityFilter::FLAT ? "flat" : "gouraud");
    EXPECT_EQ(f->GetNumberOfNormalComputations(), 0);
    EXPECT_FALSE(f->GetLastNormalsNeeded());
    vtkPolyData* out = f->GetOutput();
    EXPECT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
    EXPECT_EQ(out->GetNumberOfCells(), sphere->GetNumberOfCells());
    EXPECT_EQ(out->GetPointData()->GetArray("Normals"), nullptr);
    EXPECT_EQ(out->GetCellData()->GetArray("Normals"), nullptr);
    EXPECT_EQ(out->GetPointData()->GetArray("Temperature"),
      sphere->GetPointData()->GetArray("Temperature"));
    const vtkIdType n = Intensity(f)->GetNumberOfTuples();
    EXPECT_EQ(n,
      mode == vtkPhongIntensityFilter::FLAT ? sphere->GetNumberOfCells()
                                            : sphere->GetNumberOfPoints());
    EXPECT_EQ(f->GetLastNumberOfLightEvaluations(), 0);
    EXPECT_EQ(f->GetLastNumberOfCulledLightEvaluations(), n);
    EXPECT_NE(f->GetLastStatistics().find("not needed"), std::string::npos)
      << f->GetLastStatistics();
    const V expected = 0.3 * V(0.2, 0.5, 0.9);
    EXPECT_EQ(Tuple(Intensity(f), n / 2), expected);
    // The reference computes normals (splitting included): compare where points coincide.
    f->SplittingOff();
    vtkSmartPointer<vtkDataArray> full = Reference(f);
    EXPECT_EQ(f->GetNumberOfNormalComputations(), 1); // the reference's
    EXPECT_EQ(Differences(Intensity(f), full), 0);
    // kd from 0 to 0.5: now the normals are needed, computed, and the light shows.
    f->SetDiffuse(0.5);
    f->Update();
    EXPECT_EQ(f->GetNumberOfNormalComputations(), 2);
    EXPECT_TRUE(f->GetLastNormalsNeeded());
    EXPECT_EQ(f->GetLastNumberOfLightEvaluations(), n);
    vtkDataSetAttributes* shaded = mode == vtkPhongIntensityFilter::FLAT
      ? static_cast<vtkDataSetAttributes*>(out->GetCellData())
      : static_cast<vtkDataSetAttributes*>(out->GetPointData());
    EXPECT_NE(shaded->GetArray("Normals"), nullptr);
    EXPECT_EQ(Differences(Intensity(f), Reference(f)), 0);
    EXPECT_GT(Tuple(Intensity(f), 0).x + Tuple(Intensity(f), n / 2).x, 2 * expected.x);
  }
}

TEST(PhongCulling, BlackAndMissingSpotLightsAreLeftOutWithTheSameBits)
{
  vtkSmartPointer<vtkPolyData> sphere = BareSphere();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.3, -0.2, 4);
  for (int vtkMode : { 0, 1 })
  {
    for (int mode : { vtkPhongIntensityFilter::GOURAUD, vtkPhongIntensityFilter::FLAT })
    {
      SCOPED_TRACE(std::to_string(vtkMode) + " " + std::to_string(mode));
      vtkNew<vtkPhongIntensityFilter> f;
      f->SetInputData(sphere);
      f->SetCamera(camera);
      f->SetShadingMode(mode);
      f->SetVTKCompatible(vtkMode);
      f->AddLight(Directional(V(1, 2, 3)));
      f->AddLight(Directional(V(-1, 0, 1), 0.0));      // black
      f->AddLight(Spot(V(3, 0, 0), V(6, 0.5, 0), 30)); // shines away: misses
      f->AddLight(Spot(V(0, 0, 3), V(0, 0, 0), 10));   // hits the top
      vtkSmartPointer<vtkLight> off = Spot(V(0, 3, 0), V(0, 0, 0), 40);
      off->SwitchOff();
      f->AddLight(off);
      f->Update();
      const vtkIdType n = f->GetLastNumberOfShadedElements();
      EXPECT_EQ(f->GetLastNumberOfSkippedLights(), 2);
      EXPECT_EQ(
        f->GetLastNumberOfLightEvaluations() + f->GetLastNumberOfCulledLightEvaluations(), 4 * n);
      EXPECT_LE(f->GetLastNumberOfLightEvaluations(), 2 * n);
      EXPECT_EQ(f->GetNumberOfNormalComputations(), 1);
      vtkSmartPointer<vtkDataArray> culled =
        vtkSmartPointer<vtkDataArray>::Take(Intensity(f)->NewInstance());
      culled->DeepCopy(Intensity(f));
      vtkSmartPointer<vtkDataArray> full = Reference(f);
      EXPECT_EQ(Differences(culled, full), 0);
      // Only the black light and the missing spot: ambient-only would differ (the test can fail).
      f->RemoveAllLights();
      f->AddLight(Directional(V(-1, 0, 1), 0.0));
      f->AddLight(Spot(V(3, 0, 0), V(6, 0.5, 0), 30));
      f->Update();
      EXPECT_FALSE(f->GetLastNormalsNeeded()); // no light can reach the sphere
      EXPECT_EQ(f->GetLastNumberOfSkippedLights(), 2);
      EXPECT_EQ(Differences(Intensity(f), Reference(f)), 0);
    }
  }
}

TEST(PhongCulling, SpotConeIsCulledPerSliceWithTheSameBits)
{
  // A strip 0.1 wide from y = -0.5 to 0.5, rows of increasing y: slices are 0.1 x 0.1 squares.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.05, -0.5, 0);
  plane->SetPoint1(0.05, -0.5, 0);
  plane->SetPoint2(-0.05, 0.5, 0);
  plane->SetResolution(40, 4000);
  plane->Update();
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetInputConnection(plane->GetOutputPort());
  f->SetShadingModeToGouraud();
  f->AddLight(Directional(V(0, 0, 1), 0.5));
  f->AddLight(Spot(V(0, -0.45, 1), V(0, -0.45, 0), 5)); // a disc of radius ~0.09 near y = -0.45
  f->Update();
  const vtkIdType n = f->GetLastNumberOfShadedElements();
  ASSERT_GT(n, 100000);                            // ten slices
  EXPECT_EQ(f->GetLastNumberOfSkippedLights(), 0); // the cone reaches the input
  // Slices are bands of y 0.1 high: the cone reaches the first two only.
  EXPECT_GT(f->GetLastNumberOfCulledInSlices(), 7 * n / 10 - 1000);
  EXPECT_LE(f->GetLastNumberOfCulledInSlices(), 8 * n / 10 + 1000);
  EXPECT_EQ(f->GetLastNumberOfCulledLightEvaluations(), f->GetLastNumberOfCulledInSlices());
  EXPECT_EQ(f->GetLastNumberOfLightEvaluations() + f->GetLastNumberOfCulledInSlices(), 2 * n);
  vtkSmartPointer<vtkDataArray> culled =
    vtkSmartPointer<vtkDataArray>::Take(Intensity(f)->NewInstance());
  culled->DeepCopy(Intensity(f));
  EXPECT_EQ(Differences(culled, Reference(f)), 0);
  // The spot does light the plane under it: not a vacuous comparison.
  vtkIdType lit = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    lit += culled->GetComponent(i, 0) > 0.1 + 0.5 * 0.7 + 0.5 * 0.2 + 1e-9;
  }
  EXPECT_GT(lit, 100);
  EXPECT_NE(f->GetLastStatistics().find("per slice"), std::string::npos);
}

TEST(PhongCulling, SpotMissesSphereIsConservative)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int misses = 0;
  for (int k = 0; k < 4000; ++k)
  {
    phong::Light<double> l;
    l.Positional = true;
    l.Position = 3.0 * V(u(rng), u(rng), u(rng));
    l.Direction = glm::normalize(V(u(rng), u(rng), u(rng)));
    l.ConeAngle = 45 + 44 * u(rng);
    const V centre(u(rng), u(rng), u(rng));
    const double radius = 0.5 + 0.5 * u(rng);
    if (!phong::spotMissesSphere(l, centre, radius))
    {
      continue;
    }
    ++misses;
    for (int j = 0; j < 50; ++j)
    {
      V p = centre + radius * glm::normalize(V(u(rng), u(rng), u(rng))) * (j % 2 ? 1.0 : 0.999);
      V toLight;
      ASSERT_EQ(phong::incidentLight(l, p, toLight), 0.0) << k << " " << j;
    }
  }
  EXPECT_GT(misses, 500);
  // Not a spot, or the light inside the sphere: never culled.
  phong::Light<double> wide;
  wide.Positional = true;
  wide.Position = V(10, 0, 0);
  wide.Direction = V(1, 0, 0);
  wide.ConeAngle = 90;
  EXPECT_FALSE(phong::spotMissesSphere(wide, V(0.0), 1.0));
  wide.ConeAngle = 10;
  EXPECT_TRUE(phong::spotMissesSphere(wide, V(0.0), 1.0));
  EXPECT_FALSE(phong::spotMissesSphere(wide, V(10.5, 0, 0), 1.0));
  // Just grazing: a sphere tangent to the cone is not culled.
  wide.Position = V(0.0);
  wide.Direction = V(1, 0, 0);
  wide.ConeAngle = 30;
  const double d = 10, r = d * std::sin(vtkMath::RadiansFromDegrees(10.0));
  const V c = d *
    V(std::cos(vtkMath::RadiansFromDegrees(40.0)), std::sin(vtkMath::RadiansFromDegrees(40.0)), 0);
  EXPECT_FALSE(phong::spotMissesSphere(wide, c, r));
  EXPECT_TRUE(phong::spotMissesSphere(wide, c, 0.99 * r));
}
