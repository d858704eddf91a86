// SPDX-License-Identifier: BSD-3-Clause
// vtkPhongIntensityFilter with sphere and rectangle lights: every vertex (Gouraud) and centroid
// (flat) against phong::shapeTerms() from the test's own light, a subsample against the
// long-double reference (LightShapesReference*.h), the point path within LightShapeTolerance of
// the exact shape, errors, the geometry cache, pass-through arrays and camera-frame axes.
#include "FilterTestUtil.h"
#include "LightShapes.h"
#include "LightShapesReferenceSphere.h"
#include "vtkMatrix4x4.h"
#include "vtkPhongLightShape.h"

#include <cstdio>
#include <numeric>

namespace
{
using namespace filtertest;

struct Mat
{
  double ka = 0.1, kd = 0.7, ks = 0.3, n = 32;
  V Ca{ 1, 0.9, 0.8 }, Cd{ 0.9, 0.5, 0.2 }, Cs{ 1, 1, 0.7 }, Ia{ 1, 1, 1 };
  int model = vtkPhongIntensityFilter::PHONG;
};

/// The square [-2, 2]² of the plane z = 0 as res × res quads (normal +z).
vtkSmartPointer<vtkPolyData> Plane(int res)
{
  vtkNew<vtkPlaneSource> p;
  p->SetOrigin(-2, -2, 0);
  p->SetPoint1(2, -2, 0);
  p->SetPoint2(-2, 2, 0);
  p->SetResolution(res, res);
  p->Update();
  vtkSmartPointer<vtkPolyData> out = p->GetOutput();
  out->GetPointData()->Initialize();
  return out;
}

vtkSmartPointer<vtkPhongIntensityFilter> MakeFilter(
  vtkPolyData* input, const Mat& m, const V& eye, int mode = vtkPhongIntensityFilter::GOURAUD)
{
  auto f = vtkSmartPointer<vtkPhongIntensityFilter>::New();
  f->SetInputData(input);
  f->SetShadingMode(mode);
  f->SetAmbient(m.ka);
  f->SetDiffuse(m.kd);
  f->SetSpecular(m.ks);
  f->SetSpecularPower(m.n);
  f->SetAmbientColor(m.Ca.x, m.Ca.y, m.Ca.z);
  f->SetDiffuseColor(m.Cd.x, m.Cd.y, m.Cd.z);
  f->SetSpecularColor(m.Cs.x, m.Cs.y, m.Cs.z);
  f->SetAmbientLightColor(m.Ia.x, m.Ia.y, m.Ia.z);
  f->SetSpecularModel(m.model);
  f->SetViewerPosition(eye.x, eye.y, eye.z);
  return f;
}

/// The test's own core light: a positional scene light of colour × intensity with a shape.
phong::Light<double> CoreLight(const V& at, const V& rgb, const phong::LightShape<double>& shape)
{
  phong::Light<double> l;
  l.Positional = true;
  l.Position = at;
  l.Color = rgb;
  l.Shape = shape;
  return l;
}

phong::LightShape<double> SphereShape(double r)
{
  return { phong::LightShapeKind::Sphere, r };
}
phong::LightShape<double> RectangleShape(const V& u, const V& v)
{
  return { phong::LightShapeKind::Rectangle, 0, u, v };
}

/// The same light, by number on light i of the filter (colour (1, 0.8, 0.5) × intensity 2).
void SetLight(vtkPhongIntensityFilter* f, int i, const phong::Light<double>& l)
{
  f->SetLightType(i, 3);
  f->SetLightPositional(i, 1);
  f->SetLightPosition(i, l.Position.x, l.Position.y, l.Position.z);
  f->SetLightColor(i, l.Color.x / 2, l.Color.y / 2, l.Color.z / 2);
  f->SetLightIntensity(i, 2);
  f->SetLightShape(i, static_cast<int>(l.Shape.Kind));
  f->SetLightRadius(i, l.Shape.Radius);
  const V& u = l.Shape.AxisU;
  const V& v = l.Shape.AxisV;
  f->SetLightAxes(i, u.x, u.y, u.z, v.x, v.y, v.z);
}

const V kColor{ 2.0, 1.6, 1.0 }; ///< what SetLight() gives: (1, 0.8, 0.5) × 2

/// What the filter should give at p with unit normal n: the ambient term plus, per light,
/// kd·Cd·Diffuse + ks·Cs·Specular of phong::shapeTerms(); VTK's equation (no Ia, the normal
/// turned to the eye, Phong's lobe against the eye vector) when vtk.
V Expected(const Mat& m, const std::vector<phong::Light<double>>& lights, const V& eye, const V& p,
  V n, bool vtk = false)
{
  const V ambient = vtk ? m.ka * m.Ca : m.ka * m.Ia * m.Ca;
  if (n == V(0))
  {
    return ambient;
  }
  const V v = glm::normalize(eye - p);
  n = vtk && glm::dot(n, v) < 0 ? -n : n;
  const auto model = vtk || m.model == vtkPhongIntensityFilter::PHONG
    ? phong::SpecularModel::Phong
    : phong::SpecularModel::BlinnPhong;
  V sum = ambient;
  for (const phong::Light<double>& l : lights)
  {
    const phong::ShapeTerms<double> t = phong::shapeTerms(l, l.Shape, p, n, v, model, m.n);
    EXPECT_EQ(t.Status, phong::ShapeStatus::Ok);
    sum += m.kd * m.Cd * t.Diffuse + m.ks * m.Cs * t.Specular;
  }
  return sum;
}

/// The largest |a − b| per channel, relative to max(1, |b|), over the elements.
double MaxRelative(vtkDataArray* a, const std::vector<V>& b)
{
  double worst = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const V d = glm::abs(Tuple(a, i) - b[i]) / glm::max(V(1), glm::abs(b[i]));
    worst = std::max({ worst, d.x, d.y, d.z });
  }
  return worst;
}

/// fn(p, n) at every point of a Gouraud output, with the point's normal there.
template <class F>
std::vector<V> AtPoints(vtkPolyData* out, F fn)
{
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  std::vector<V> values(out->GetNumberOfPoints());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    values[i] = fn(V(p[0], p[1], p[2]), Tuple(normals, i));
  }
  return values;
}

double MaxDifference(vtkDataArray* a, vtkDataArray* b)
{
  double worst = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const V d = glm::abs(Tuple(a, i) - Tuple(b, i));
    worst = std::max({ worst, d.x, d.y, d.z });
  }
  return worst;
}

vtkDataArray* PointIntensity(vtkPhongIntensityFilter* f)
{
  return f->GetOutput()->GetPointData()->GetArray("PhongIntensity");
}

/// Gouraud with exact shapes at every vertex against Expected() at the output's own points and
/// normals; the filter's evaluations all exact.
void CheckGouraud(vtkPolyData* input, const Mat& m, const V& eye, const phong::Light<double>& l)
{
  auto f = MakeFilter(input, m, eye);
  SetLight(f, 0, l);
  f->SetLightShapeTolerance(0);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  ASSERT_NE(out->GetPointData()->GetNormals(), nullptr);
  const std::vector<V> expected =
    AtPoints(out, [&](const V& p, const V& n) { return Expected(m, { l }, eye, p, n); });
  const double e = MaxRelative(PointIntensity(f), expected);
  std::printf("  %lld vertices: max relative difference to shapeTerms %.3g\n",
    static_cast<long long>(out->GetNumberOfPoints()), e);
  EXPECT_LE(e, 1e-12);
  EXPECT_EQ(f->GetLastNumberOfExactShapeEvaluations(), out->GetNumberOfPoints());
  EXPECT_EQ(f->GetLastNumberOfPointPathEvaluations(), 0);
}

const V kEye{ 0.5, -1, 3 };
const phong::Light<double> kRectangle =
  CoreLight(V(0.3, 0.2, 0.5), kColor, RectangleShape(V(0.1, 0.6, 0.15), V(0.8, 0, 0)));
const phong::Light<double> kSphere = CoreLight(V(1.2, 0.8, 1.5), kColor, SphereShape(0.5));
} // namespace

TEST(FilterLightShapes, GouraudEqualsShapeTermsAtEveryVertex)
{
  for (const int model : { vtkPhongIntensityFilter::PHONG, vtkPhongIntensityFilter::BLINN_PHONG })
  {
    Mat m;
    m.model = model;
    CheckGouraud(Plane(50), m, kEye, kRectangle);
    CheckGouraud(Sphere(48, 24), m, V(0, -1, 4), kSphere);
  }
}

TEST(FilterLightShapes, FlatEqualsShapeTermsAtCentroids)
{
  for (const bool rectangle : { true, false })
  {
    const vtkSmartPointer<vtkPolyData> input = rectangle ? Plane(30) : Sphere(32, 16);
    const phong::Light<double>& l = rectangle ? kRectangle : kSphere;
    const Mat m;
    auto f = MakeFilter(input, m, kEye, vtkPhongIntensityFilter::FLAT);
    SetLight(f, 0, l);
    f->SetLightShapeTolerance(0);
    f->Update();
    // The centroid (vertex average) and the Newell normal of each input face, computed here.
    std::vector<V> expected(input->GetNumberOfCells());
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      vtkCell* cell = input->GetCell(c);
      V centroid(0);
      for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
      {
        double p[3];
        cell->GetPoints()->GetPoint(k, p);
        centroid += V(p[0], p[1], p[2]) / double(cell->GetNumberOfPoints());
      }
      double n[3];
      vtkPolygon::ComputeNormal(cell->GetPoints(), n);
      expected[c] = Expected(m, { l }, kEye, centroid, V(n[0], n[1], n[2]));
    }
    const double e =
      MaxRelative(f->GetOutput()->GetCellData()->GetArray("PhongIntensity"), expected);
    std::printf("  %s, %lld faces: max relative difference to shapeTerms %.3g\n",
      rectangle ? "rectangle" : "sphere", static_cast<long long>(input->GetNumberOfCells()), e);
    EXPECT_LE(e, 1e-12);
  }
}

// The filter's exact shapes at a subsample of vertices against the long-double quadrature over
// the emitting surface (no closed form, no direction-space clipping).
TEST(FilterLightShapes, MatchesTheLongDoubleReference)
{
  for (const bool rectangle : { true, false })
  {
    for (const int model : { vtkPhongIntensityFilter::PHONG, vtkPhongIntensityFilter::BLINN_PHONG })
    {
      const vtkSmartPointer<vtkPolyData> input = rectangle ? Plane(40) : Sphere(32, 16);
      const phong::Light<double>& l = rectangle ? kRectangle : kSphere;
      Mat m;
      m.model = model;
      auto f = MakeFilter(input, m, kEye);
      SetLight(f, 0, l);
      f->SetLightShapeTolerance(0);
      f->Update();
      vtkPolyData* out = f->GetOutput();
      vtkDataArray* normals = out->GetPointData()->GetNormals();
      double worst = 0;
      for (vtkIdType i = 0; i < out->GetNumberOfPoints(); i += 23)
      {
        double p[3];
        out->GetPoint(i, p);
        const V n = Tuple(normals, i), v = glm::normalize(kEye - V(p[0], p[1], p[2]));
        auto L3 = [](const V& a) { return ref::V3(a.x, a.y, a.z); };
        auto integral = [&](ref::Integrand::Kind what)
        {
          const ref::Integrand g = ref::integrand(what, L3(n), L3(v), ref::LD(m.n));
          const ref::V3 c = L3(l.Position) - L3(V(p[0], p[1], p[2]));
          return double(rectangle ? ref::rectangle(c, L3(l.Shape.AxisU), L3(l.Shape.AxisV), g)
                                  : ref::sphere(c, l.Shape.Radius, g));
        };
        const double diffuse = integral(ref::Integrand::Diffuse);
        const double specular = integral(
          model == vtkPhongIntensityFilter::PHONG ? ref::Integrand::Phong : ref::Integrand::Blinn);
        const V shaped = m.kd * m.Cd * kColor * diffuse + m.ks * m.Cs * kColor * specular;
        const V got = Tuple(PointIntensity(f), i) - m.ka * m.Ia * m.Ca;
        const V e = glm::abs(got - shaped) / glm::max(shaped, V(1e-3));
        worst = std::max({ worst, e.x, e.y, e.z });
      }
      std::printf("  %s, %s: max relative difference to the reference %.3g\n",
        rectangle ? "rectangle" : "sphere", model ? "Blinn" : "Phong", worst);
      EXPECT_LE(worst, 1e-9); // ShapeOptions' quadrature targets 1e-10 relative
    }
  }
}

// Far from a small source every vertex takes the point path, close to a big one none; in
// between both, and everywhere the point path stays within LightShapeTolerance of the exact.
TEST(FilterLightShapes, PointPathWithinTheToleranceOfTheExactShape)
{
  const vtkSmartPointer<vtkPolyData> plane = Plane(40);
  const vtkIdType points = plane->GetNumberOfPoints();
  struct Case
  {
    const char* Name;
    phong::Light<double> Light;
    int Expect; ///< 1 all point path, 0 none, -1 both
  };
  const V tilt(0.2, 1, 0.3), side(1, 0, 0); // u × v points down, towards the plane
  const Case cases[] = {
    { "sphere r 0.01 at 30", CoreLight(V(0.3, 0.2, 30), kColor * 900.0, SphereShape(0.01)), 1 },
    { "rectangle 0.01 at 30",
      CoreLight(V(0.3, 0.2, 30), kColor * 900.0, RectangleShape(0.01 * tilt, 0.01 * side)), 1 },
    { "rectangle 6 x 6 at 0.2", // over all of the plane, facing it
      CoreLight(V(0.3, 0.2, 0.2), kColor, RectangleShape(V(0, 3, 0), V(3, 0, 0))), 0 },
    { "sphere r 0.5 at 1.5", CoreLight(V(0.3, 0.2, 1.5), kColor, SphereShape(0.5)), 0 },
    { "sphere r 0.1 at 3", CoreLight(V(0.3, 0.2, 3), kColor * 4.5, SphereShape(0.1)), -1 },
    { "sphere r 0.05 at 1", CoreLight(V(0.3, 0.2, 1), kColor, SphereShape(0.05)), -1 },
    { "rectangle 0.1 at 3",
      CoreLight(V(0.3, 0.2, 3), kColor * 9.0, RectangleShape(0.1 * tilt, 0.1 * side)), -1 },
  };
  const Mat m;
  for (const Case& c : cases)
  {
    auto approx = MakeFilter(plane, m, kEye);
    auto exact = MakeFilter(plane, m, kEye);
    SetLight(approx, 0, c.Light);
    SetLight(exact, 0, c.Light);
    exact->SetLightShapeTolerance(0);
    approx->Update();
    exact->Update();
    const vtkIdType point = approx->GetLastNumberOfPointPathEvaluations();
    EXPECT_EQ(point + approx->GetLastNumberOfExactShapeEvaluations(), points) << c.Name;
    EXPECT_EQ(exact->GetLastNumberOfPointPathEvaluations(), 0) << c.Name;
    EXPECT_TRUE(c.Expect >= 0 ? point == (c.Expect ? points : 0) : point > 0 && point < points)
      << c.Name << ": " << point << " of " << points;
    const double d = MaxDifference(PointIntensity(approx), PointIntensity(exact));
    std::printf("  %-24s point path %5.1f%%, max |point - exact| %.3g (%.3f/255)\n", c.Name,
      100.0 * double(point) / double(points), d, 255 * d);
    EXPECT_LE(d, approx->GetLightShapeTolerance() * (1 + 1e-9)) << c.Name;
  }
}

// A shaped directional light, a radius or axes that leave no source: errors with the reason.
TEST(FilterLightShapes, UnusableShapesAreErrorsWithAReason)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case
  {
    int Shape, Positional;
    double Radius;
    V U, V_;
    const char* Says;
  };
  const Case cases[] = { { 1, 0, 0.5, V(1, 0, 0), V(0, 1, 0), "must be positional" },
    { 2, 0, 0.5, V(1, 0, 0), V(0, 1, 0), "must be positional" },
    { 1, 1, 0.0, V(1, 0, 0), V(0, 1, 0), "radius must be > 0" },
    { 1, 1, -1.0, V(1, 0, 0), V(0, 1, 0), "radius must be > 0" },
    { 1, 1, nan, V(1, 0, 0), V(0, 1, 0), "must be finite" },
    { 2, 1, 1.0, V(1, 0, 0), V(2, 0, 0), "not parallel" },
    { 2, 1, 1.0, V(0, 0, 0), V(0, 1, 0), "not parallel" },
    { 2, 1, 1.0, V(inf, 0, 0), V(0, 1, 0), "must be finite" } };
  for (const Case& c : cases)
  {
    auto f = MakeFilter(Plane(4), Mat(), kEye);
    SetLight(f, 0, kRectangle);
    f->SetLightShape(0, c.Shape);
    f->SetLightPositional(0, c.Positional);
    f->SetLightRadius(0, c.Radius);
    f->SetLightAxes(0, c.U.x, c.U.y, c.U.z, c.V_.x, c.V_.y, c.V_.z);
    Messages messages(f);
    f->Update(); // RequestData returns 0: no output
    EXPECT_GT(messages.errors, 0) << c.Says;
    EXPECT_NE(messages.last.find(c.Says), std::string::npos) << messages.last;
    EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0) << c.Says;
  }
}

// The shape is a lighting parameter: changing it relights with the cached normals and topology.
TEST(FilterLightShapes, ShapeChangeRelightsWithoutRebuildingNormals)
{
  auto f = MakeFilter(Sphere(24, 12), Mat(), V(0, 0, 4));
  SetLight(f, 0, kSphere);
  f->Update();
  const vtkIdType computations = f->GetNumberOfNormalComputations();
  vtkNew<vtkDoubleArray> before;
  before->DeepCopy(PointIntensity(f));
  for (const int shape : { 2, 0, 1 })
  {
    f->SetLightShape(0, shape);
    f->Update();
    EXPECT_EQ(f->GetNumberOfNormalComputations(), computations);
    EXPECT_TRUE(f->GetLastNormalsReused());
    if (shape != 1)
    {
      EXPECT_GT(MaxDifference(PointIntensity(f), before), 1e-3) << shape;
    }
  }
  EXPECT_EQ(MaxDifference(PointIntensity(f), before), 0.0); // back to the same sphere
  f->SetLightRadius(0, 0.25);
  f->Update();
  EXPECT_EQ(f->GetNumberOfNormalComputations(), computations);
  EXPECT_GT(MaxDifference(PointIntensity(f), before), 1e-4);
}

TEST(FilterLightShapes, InputArraysPassThrough)
{
  for (const int mode : { vtkPhongIntensityFilter::FLAT, vtkPhongIntensityFilter::GOURAUD })
  {
    vtkSmartPointer<vtkPolyData> input = Plane(6);
    vtkNew<vtkIntArray> ids, faces;
    ids->SetName("PointIds");
    faces->SetName("FaceIds");
    ids->SetNumberOfValues(input->GetNumberOfPoints());
    faces->SetNumberOfValues(input->GetNumberOfCells());
    std::iota(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfValues(), 0);
    std::iota(faces->GetPointer(0), faces->GetPointer(0) + faces->GetNumberOfValues(), 7);
    input->GetPointData()->AddArray(ids);
    input->GetCellData()->AddArray(faces);
    auto f = MakeFilter(input, Mat(), kEye, mode);
    SetLight(f, 0, kRectangle);
    f->Update();
    vtkPolyData* out = f->GetOutput();
    auto* outIds = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("PointIds"));
    auto* outFaces = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("FaceIds"));
    ASSERT_TRUE(outIds && outFaces) << mode;
    EXPECT_EQ(outIds->GetValue(5), 5);
    EXPECT_EQ(outFaces->GetValue(2), 9);
    EXPECT_GT(
      f->GetLastNumberOfExactShapeEvaluations() + f->GetLastNumberOfPointPathEvaluations(), 0);
  }
}

// A camera light's rectangle is in the camera's frame: the same as a scene light placed where the
// camera light resolves, with the axes turned by the camera's rotation (its view transform's).
TEST(FilterLightShapes, CameraLightAxesTurnWithTheCamera)
{
  const vtkSmartPointer<vtkPolyData> sphere = Sphere(32, 16);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 4);
  camera->SetFocalPoint(0, 0, 0);
  camera->Azimuth(35);
  camera->Elevation(20);
  camera->Roll(15);
  camera->OrthogonalizeViewUp();
  // Camera coordinates; u × v points away from the viewer, towards the sphere.
  const V u(0, 0.3, -0.2), v(0.4, 0.1, 0), at(0.2, 0.5, 0.9);
  auto cameraLit = MakeFilter(sphere, Mat(), V(0));
  cameraLit->SetCamera(camera);
  cameraLit->SetLightType(0, 2);
  cameraLit->SetLightPositional(0, 1);
  cameraLit->SetLightPosition(0, at.x, at.y, at.z);
  cameraLit->SetLightShape(0, 2);
  cameraLit->SetLightAxes(0, u.x, u.y, u.z, v.x, v.y, v.z);
  cameraLit->Update();
  // Where it resolves: the camera light transform for the position, the inverse view rotation
  // (its columns: right, up, backward) for the axes.
  double p[4] = { at.x, at.y, at.z, 1 }, world[4];
  camera->GetCameraLightTransformMatrix()->MultiplyPoint(p, world);
  vtkNew<vtkMatrix4x4> toWorld;
  vtkMatrix4x4::Invert(camera->GetViewTransformMatrix(), toWorld);
  auto rotate = [&](const V& a)
  {
    double in[4] = { a.x, a.y, a.z, 0 }, out[4];
    toWorld->MultiplyPoint(in, out);
    return V(out[0], out[1], out[2]);
  };
  auto sceneLit = MakeFilter(sphere, Mat(), V(0));
  sceneLit->SetCamera(camera);
  const phong::Light<double> resolved = CoreLight(
    V(world[0], world[1], world[2]) / world[3], kColor, RectangleShape(rotate(u), rotate(v)));
  SetLight(sceneLit, 0, resolved);
  sceneLit->SetLightColor(0, 1, 1, 1);
  sceneLit->SetLightIntensity(0, 1);
  sceneLit->Update();
  const double d = MaxDifference(PointIntensity(cameraLit), PointIntensity(sceneLit));
  std::printf("  camera light vs resolved scene light: max difference %.3g\n", d);
  EXPECT_LE(d, 1e-12);
  EXPECT_GT(cameraLit->GetLastNumberOfExactShapeEvaluations(), 0);
}

// VTK's equation for shapes: no Ia, back faces lit with the normal turned to the eye, Phong's lobe
// against the per-point eye vector whatever the model.
TEST(FilterLightShapes, VTKCompatibleTreatsShapesAsVTKTreatsPointLights)
{
  Mat m;
  m.model = vtkPhongIntensityFilter::BLINN_PHONG; // VTK's shader has Phong's lobe only
  m.Ia = V(0.5, 0.5, 0.5);
  const V eye(0, 0, 4);
  for (const phong::Light<double>& l : { kSphere, kRectangle })
  {
    auto f = MakeFilter(Sphere(32, 16), m, eye);
    SetLight(f, 0, l);
    f->VTKCompatibleOn();
    f->Update();
    const std::vector<V> expected = AtPoints(
      f->GetOutput(), [&](const V& p, const V& n) { return Expected(m, { l }, eye, p, n, true); });
    for (const double tolerance : { 0.0, 0.5 / 255 }) // exact, then with the point path
    {
      f->SetLightShapeTolerance(tolerance);
      f->Update();
      EXPECT_LE(MaxRelative(PointIntensity(f), expected), std::max(1e-12, tolerance));
    }
  }
}

// A shaped light has no cone: a cone that would leave a point light out of every slice is not
// used (and a warning says so once), nor is its attenuation.
TEST(FilterLightShapes, ConeAndAttenuationAreNotUsedAndWarnedOnce)
{
  const vtkSmartPointer<vtkPolyData> plane = Plane(20);
  auto plain = MakeFilter(plane, Mat(), kEye);
  SetLight(plain, 0, kSphere);
  plain->Update();
  auto coned = MakeFilter(plane, Mat(), kEye);
  SetLight(coned, 0, kSphere);
  coned->SetLightFocalPoint(0, 1.2, 0.8, 10); // pointing away from the plane
  coned->SetLightConeAngle(0, 10);
  coned->SetLightAttenuation(0, 1, 2, 3);
  Messages messages(coned);
  coned->Update();
  EXPECT_EQ(messages.warnings, 1);
  EXPECT_NE(messages.last.find("attenuation values and spot cone are not used"), std::string::npos)
    << messages.last;
  EXPECT_EQ(coned->GetLastNumberOfCulledLightEvaluations(), 0);
  EXPECT_EQ(MaxDifference(PointIntensity(plain), PointIntensity(coned)), 0.0);
  coned->SetAmbient(0.2);
  coned->Update();
  EXPECT_EQ(messages.warnings, 1);        // once per light
  coned->SetLightAttenuation(0, 1, 0, 0); // a new text: warned again
  coned->Update();
  EXPECT_EQ(messages.warnings, 2);
  EXPECT_NE(messages.last.find("its spot cone is not used"), std::string::npos) << messages.last;
  // vtkLight's defaults (a 30 degree cone, no attenuation) and 1/R^2 say nothing.
  auto quiet = MakeFilter(plane, Mat(), kEye);
  SetLight(quiet, 0, kSphere);
  quiet->SetLightConeAngle(0, 30);
  quiet->SetLightAttenuation(0, 0, 0, 1);
  Messages none(quiet);
  quiet->Update();
  EXPECT_EQ(none.warnings, 0) << none.last;
}

// Point lights and shaped lights add: the mixed scene is the point-only one plus the shapes.
TEST(FilterLightShapes, PointAndShapedLightsAdd)
{
  const vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 12);
  const Mat m;
  const V eye(0, 0, 4);
  auto mixed = MakeFilter(sphere, m, eye);
  auto points = MakeFilter(sphere, m, eye);
  for (vtkPhongIntensityFilter* f : { mixed.Get(), points.Get() })
  {
    f->SetLightType(0, 3);
    f->SetLightPosition(0, -2, 1, 1);
    f->SetLightType(1, 1); // a headlight
  }
  SetLight(mixed, 2, kSphere);
  SetLight(mixed, 3, kRectangle);
  mixed->Update();
  points->Update();
  EXPECT_EQ(
    mixed->GetLastNumberOfExactShapeEvaluations() + mixed->GetLastNumberOfPointPathEvaluations(),
    2 * mixed->GetOutput()->GetNumberOfPoints());
  std::vector<V> expected = AtPoints(mixed->GetOutput(),
    [&](const V& p, const V& n) {
      return Expected(m, { kSphere, kRectangle }, eye, p, n);
    });
  for (std::size_t i = 0; i < expected.size(); ++i) // the point lights' part, ambient once
  {
    expected[i] += Tuple(PointIntensity(points), vtkIdType(i)) - m.ka * m.Ia * m.Ca;
  }
  // The default tolerance: some shapes may take the point path, within it (values below 1).
  EXPECT_LE(MaxRelative(PointIntensity(mixed), expected), 2 * mixed->GetLightShapeTolerance());
  EXPECT_EQ(mixed->GetLastNumberOfSkippedLights(), 0);
  EXPECT_EQ(mixed->GetLastNumberOfCulledLightEvaluations(), 0);
  const std::string stats = mixed->GetLastStatistics();
  EXPECT_NE(stats.find("shaped lights"), std::string::npos) << stats;
  std::ostringstream printed;
  mixed->Print(printed);
  EXPECT_NE(printed.str().find("LightShapeTolerance"), std::string::npos);
  EXPECT_NE(printed.str().find("Light 2: sphere"), std::string::npos) << printed.str();
}

// The by-number setters each set one key: any order gives the same light, and a radius or axes
// set under another kind are kept.
TEST(FilterLightShapes, ByNumberSettersInAnyOrder)
{
  vtkNew<vtkPhongIntensityFilter> f;
  f->SetLightRadius(0, 0.3);
  f->SetLightAxes(0, 1, 0, 0, 0, 2, 0); // still a point light
  f->SetLightShape(0, vtkPhongLightShape::SPHERE);
  EXPECT_EQ(vtkPhongLightShape::GetRadius(f->GetLight(0)), 0.3);
  f->SetLightShape(0, vtkPhongLightShape::RECTANGLE);
  double u[3], v[3];
  vtkPhongLightShape::GetAxes(f->GetLight(0), u, v);
  EXPECT_TRUE(V(u[0], u[1], u[2]) == V(1, 0, 0) && V(v[0], v[1], v[2]) == V(0, 2, 0));
  EXPECT_EQ(vtkPhongLightShape::GetRadius(f->GetLight(0)), 0.0); // not a sphere now
  f->SetLightShape(0, vtkPhongLightShape::POINT);
  f->SetLightShape(0, vtkPhongLightShape::SPHERE);
  EXPECT_EQ(vtkPhongLightShape::GetRadius(f->GetLight(0)), 0.3); // kept
  // Setting a value a light already has does not modify it (no re-execution).
  const vtkMTimeType t = f->GetLight(0)->GetMTime();
  f->SetLightShape(0, vtkPhongLightShape::SPHERE);
  f->SetLightRadius(0, 0.3);
  f->SetLightAxes(0, 1, 0, 0, 0, 2, 0);
  EXPECT_EQ(f->GetLight(0)->GetMTime(), t);
  // A sphere whose radius was never set has the default.
  vtkNew<vtkLight> light;
  vtkPhongLightShape::SetKind(light, vtkPhongLightShape::SPHERE);
  EXPECT_EQ(vtkPhongLightShape::GetRadius(light), vtkPhongLightShape::DefaultRadius);
}
