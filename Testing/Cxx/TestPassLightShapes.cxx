// SPDX-License-Identifier: BSD-3-Clause
// Distributed lights in the software pass (vtkPhongPassLightShapes.h): per pixel against the
// core's independent long-double quadrature (PassLightShapesScene.h) at pixel centres of a plane,
// GOURAUD against vtkPhongIntensityFilter's per-vertex values, the point path where the block
// bound allows it, bad shapes, and point-only scenes unchanged bit for bit.
#include "PassLightShapesScene.h"
#include "vtkPhongIntensityFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <sstream>

namespace
{
/// (a): the pass per pixel (AdaptiveTolerance 0: exact everywhere) at a grid of pixel centres on
/// the plane, against the long-double reference, within 1e-4 relative: the textbook equation
/// and VTK's (the same terms here: no ambient, Phong's lobe), VTK's at `vtkShininess` only (a
/// sphere's exact specular term is a quadrature of ~0.1 ms a pixel).
void ExpectPlaneMatchesReference(
  int shape, const dvec3& light, double radius, int stride, double vtkShininess = -1)
{
  vtkSmartPointer<vtkPolyData> plane = Plane(1);
  vtkNew<vtkLight> l = MakeLight(light, shape, radius);
  const dvec3 eye(0.4, -2.2, 2.0);
  for (double shininess : { 1.0, 32.0, 128.0 })
  {
    vtkNew<vtkRenderer> renderer = Scene(plane, shininess, { l.Get() }, eye);
    double worst[2] = { 0, 0 }, worstFloat = 0, refMs = 0;
    int samples = 0;
    std::vector<float> images[2], depth;
    const int modes = vtkShininess < 0 || vtkShininess == shininess ? 2 : 1;
    for (int vtkCompatible = 0; vtkCompatible < modes; ++vtkCompatible)
    {
      Renderer software;
      Renderer::Settings settings;
      settings.VTKCompatible = vtkCompatible != 0;
      settings.ShadingOverride = Renderer::PHONG;
      settings.AdaptiveTolerance = 0; // exact everywhere
      const Renderer::Report report = software.Render(renderer, W, H, settings);
      EXPECT_EQ(report.ShapePointEvaluations, 0u);
      EXPECT_EQ(report.ShapeExactEvaluations, report.Fragments);
      images[vtkCompatible] = software.GetFramebuffer().Color;
      depth = software.GetFramebuffer().Depth;
    }
    for (int j = 3; j < H; j += stride)
    {
      for (int i = 5; i < W; i += stride)
      {
        const std::size_t at = std::size_t(j) * W + i;
        if (!(depth[at] < 1.f))
        {
          continue; // background
        }
        Sample sample;
        if (!PassPoint(renderer, plane, i, j, sample))
        {
          continue;
        }
        const dvec3 p = sample.Point;
        if (shape == vtkPhongLightShape::SPHERE && glm::length(p - light) < 1.05 * radius)
        {
          continue; // inside the sphere (or on it): the reference integrates from outside
        }
        const auto t0 = std::chrono::steady_clock::now();
        const std::array<double, 3> expected = Reference(shape, light, p, eye, shininess, radius);
        refMs +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        for (int k = 0; k < modes; ++k)
        {
          worst[k] = std::max(worst[k], RelativeError(&images[k][3 * at], expected));
        }
        const std::array<double, 3> f = FloatCore(shape, light, p, eye, shininess, radius);
        const float ff[3] = { float(f[0]), float(f[1]), float(f[2]) };
        worstFloat = std::max(worstFloat, RelativeError(ff, expected));
        ++samples;
      }
    }
    char vtk[64] = "";
    if (modes == 2)
    {
      std::snprintf(vtk, sizeof(vtk), ", %.3g (VTK-compatible)", worst[1]);
    }
    std::printf("[%s, n = %g] %d pixel centres: largest relative error %.3g (textbook)%s; the core "
                "in float would give %.3g (reference %.1f ms each)\n",
      vtkPhongLightShape::GetShapeName(shape), shininess, samples, worst[0], vtk, worstFloat,
      refMs / std::max(samples, 1));
    EXPECT_GT(samples, 30000 / (stride * stride));
    EXPECT_LE(worst[0], 1e-4) << "n = " << shininess;
    EXPECT_LE(worst[1], 1e-4) << "n = " << shininess;
  }
}
} // namespace

TEST(PassLightShapes, PlaneUnderARectangleLightMatchesTheReferenceAtPixelCentres)
{
  ExpectPlaneMatchesReference(vtkPhongLightShape::RECTANGLE, dvec3(0.1, 0.2, 0.5), 0, 16);
}

TEST(PassLightShapes, PlaneUnderASphereLightMatchesTheReferenceAtPixelCentres)
{
  // Above the plane (wholly above every point's horizon), then crossing it: every point of the
  // plane then sees the sphere cut by its horizon (the points inside it are left out).
  ExpectPlaneMatchesReference(vtkPhongLightShape::SPHERE, dvec3(0.1, 0.2, 0.45), 0.15, 32, 32);
  ExpectPlaneMatchesReference(vtkPhongLightShape::SPHERE, dvec3(-0.3, 0.1, 0.03), 0.06, 32, 32);
}

namespace
{
/// vtkPhongIntensityFilter per vertex on `mesh` with SetMaterial()'s material (n = 32), textbook,
/// every shape exact: its PhongIntensity.
vtkDataArray* FilterIntensity(
  vtkPhongIntensityFilter* filter, vtkPolyData* mesh, vtkLight* light, vtkCamera* camera)
{
  filter->SetInputData(mesh);
  filter->SetShadingModeToGouraud();
  filter->VTKCompatibleOff();
  filter->SetAmbient(0);
  filter->SetDiffuse(0.7);
  filter->SetDiffuseColor(0.9, 0.8, 0.7);
  filter->SetSpecular(0.4);
  filter->SetSpecularPower(32);
  filter->SetLightShapeTolerance(0);
  filter->AddLight(light);
  filter->SetCamera(camera);
  filter->Update();
  return filter->GetOutput()->GetPointData()->GetArray("PhongIntensity");
}
} // namespace

namespace
{
/// Where the pass's GOURAUD and the filter differ at a pixel: each against the reference at the
/// triangle's vertices, interpolated with the pixel's weights.
void ExplainVertices(vtkPolyData* plane, const Sample& s, int shape, const dvec3& eye,
  const float* pass, const std::array<double, 3>& filter, int i, int j)
{
  std::array<double, 3> r{ 0, 0, 0 };
  for (int k = 0; k < 3; ++k)
  {
    double x[3];
    plane->GetPoint(s.Ids[k], x);
    const std::array<double, 3> v =
      Reference(shape, dvec3(0.1, 0.2, 0.45), dvec3(x[0], x[1], x[2]), eye, 32, 0.15);
    for (int c = 0; c < 3; ++c)
    {
      r[c] += s.Weights[k] * v[c];
    }
  }
  const float f[3] = { float(filter[0]), float(filter[1]), float(filter[2]) };
  std::printf("  pixel (%d, %d): against the reference at its vertices, the pass %.3g, the "
              "filter %.3g (relative)\n",
    i, j, RelativeError(pass, r), RelativeError(f, r));
}
} // namespace

TEST(PassLightShapes, GouraudMatchesTheFilterPerVertexAndPhongConvergesToIt)
{
  // (b) The pass's GOURAUD interpolates its vertex colours; at each sampled pixel centre the
  // filter's per-vertex PhongIntensity interpolated with the same weights gives the same colour.
  // PHONG − GOURAUD then shrinks as h² (here h / 4: about 16 times).
  const dvec3 eye(0.4, -2.2, 2.0);
  for (int shape : { vtkPhongLightShape::RECTANGLE, vtkPhongLightShape::SPHERE })
  {
    vtkNew<vtkLight> light = MakeLight(dvec3(0.1, 0.2, 0.45), shape, 0.15);
    double gap[2] = { 0, 0 };
    for (int level = 0; level < 2; ++level)
    {
      vtkSmartPointer<vtkPolyData> plane = Plane(level ? 48 : 12);
      vtkNew<vtkRenderer> renderer = Scene(plane, 32, { light.Get() }, eye);
      Renderer software;
      Renderer::Settings settings;
      settings.VTKCompatible = false;
      settings.AdaptiveTolerance = 0;
      settings.ShadingOverride = Renderer::GOURAUD;
      software.Render(renderer, W, H, settings);
      const std::vector<float> gouraud = software.GetFramebuffer().Color;
      settings.ShadingOverride = Renderer::PHONG;
      software.Render(renderer, W, H, settings);
      const std::vector<float>& phong = software.GetFramebuffer().Color;
      vtkNew<vtkPhongIntensityFilter> filter;
      vtkDataArray* intensity = FilterIntensity(filter, plane, light, renderer->GetActiveCamera());
      ASSERT_NE(intensity, nullptr);
      double worst = 0;
      int samples = 0, explained = 0;
      for (int j = 2; j < H; j += 7)
      {
        for (int i = 3; i < W; i += 7)
        {
          Sample s;
          const std::size_t at = 3 * (std::size_t(j) * W + i);
          if (!PassPoint(renderer, plane, i, j, s) ||
            !(software.GetFramebuffer().Depth[at / 3] < 1))
          {
            continue;
          }
          std::array<double, 3> expected{ 0, 0, 0 };
          for (int k = 0; k < 3; ++k)
          {
            for (int c = 0; c < 3; ++c)
            {
              expected[c] += s.Weights[k] * intensity->GetComponent(s.Ids[k], c);
            }
          }
          const double e = RelativeError(&gouraud[at], expected);
          worst = std::max(worst, e);
          if (e > 1e-5 && explained++ < 4) // which is off: the reference at the vertices
          {
            ExplainVertices(plane, s, shape, eye, &gouraud[at], expected, i, j);
          }
          for (int c = 0; c < 3; ++c)
          {
            gap[level] = std::max(gap[level], std::abs(double(phong[at + c]) - gouraud[at + c]));
          }
          ++samples;
        }
      }
      std::printf("[%s, %d quads a side] GOURAUD against the filter's vertices at %d pixel "
                  "centres: largest relative error %.3g; max |PHONG - GOURAUD| %.4g\n",
        vtkPhongLightShape::GetShapeName(shape), level ? 48 : 12, samples, worst, gap[level]);
      EXPECT_GT(samples, 500);
      EXPECT_LE(worst, 1e-5);
    }
    EXPECT_LT(gap[1], gap[0] / 8) << "PHONG and GOURAUD converge (second order)";
  }
}

namespace
{
/// Where the leave-out's image and the exact one differ by more than the tolerance, which is
/// right: up to 8 such pixels against the long-double reference at the fragment the pass shades
/// (LightShapes.h's exact path has been seen off by far more than the tolerance there).
void ExplainDifference(vtkRenderer* renderer, vtkPolyData* mesh, const Renderer& leave,
  const std::vector<float>& exact, const std::vector<RefLight>& lights, double tolerance)
{
  const std::vector<float>& c = leave.GetFramebuffer().Color;
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  int shown = 0, exactWrong = 0, leaveWrong = 0;
  for (std::size_t at = 0; at < c.size() / 3 && shown < 8; at += 7)
  {
    double d = 0;
    for (int k = 0; k < 3; ++k)
    {
      d = std::max(d, std::abs(double(c[3 * at + k]) - exact[3 * at + k]));
    }
    Sample s;
    if (!(d > tolerance) || !PassPoint(renderer, mesh, int(at % W), int(at / W), s))
    {
      continue;
    }
    dvec3 n(0.0);
    for (int k = 0; k < 3; ++k)
    {
      double v[3];
      normals->GetTuple(s.Ids[k], v);
      n += s.Weights[k] * dvec3(v[0], v[1], v[2]);
    }
    const double* e = renderer->GetActiveCamera()->GetPosition();
    const std::array<double, 3> r =
      ReferenceColour(lights, s.Point, glm::normalize(n), dvec3(e[0], e[1], e[2]), 32);
    double le = 0, ee = 0;
    for (int k = 0; k < 3; ++k)
    {
      le = std::max(le, std::abs(c[3 * at + k] - r[k]));
      ee = std::max(ee, std::abs(exact[3 * at + k] - r[k]));
    }
    std::printf("  pixel %zu: |leave-out - exact| %.3g; against the reference: leave-out %.3g, "
                "exact %.3g\n",
      at, d, le, ee);
    exactWrong += ee > tolerance;
    leaveWrong += le > tolerance;
    ++shown;
  }
  EXPECT_EQ(leaveWrong, 0) << "the leave-out's image is off the reference";
  EXPECT_EQ(exactWrong, 0) << "the exact path (LightShapes.h) is off the reference";
}
} // namespace

namespace
{
/// Up to two lights `distance` from the origin, of the given shapes (−1: none) and size (a
/// rectangle 1.5 size × size, facing the origin), as bright at the origin at any distance; and
/// the same as the reference sees them.
std::vector<vtkLight*> FarLights(const int shapes[2], double distance, double size,
  std::vector<vtkSmartPointer<vtkLight>>& lights, std::vector<RefLight>& refs)
{
  std::vector<vtkLight*> raw;
  for (int k = 0; k < 2 && shapes[k] >= 0; ++k)
  {
    const dvec3 at = distance * glm::normalize(dvec3(k ? -0.6 : 0.5, -0.4, 1.0));
    vtkNew<vtkLight> l = MakeLight(at, vtkPhongLightShape::POINT);
    l->SetIntensity(0.8 * distance * distance);
    if (shapes[k] == vtkPhongLightShape::SPHERE)
    {
      vtkPhongLightShape::SetSphere(l, size);
    }
    else // facing the origin
    {
      const dvec3 n = glm::normalize(-at), u = glm::normalize(glm::cross(n, dvec3(0, 1, 0)));
      const dvec3 v = glm::cross(n, u) * size, uu = u * size * 1.5;
      const double ua[3] = { uu.x, uu.y, uu.z }, va[3] = { v.x, v.y, v.z };
      vtkPhongLightShape::SetRectangle(l, ua, va); // u × v ∝ u × (n × u) = n: towards it
    }
    lights.push_back(l.Get());
    raw.push_back(l);
    RefLight r;
    r.Shape = shapes[k];
    r.Position = at;
    r.Radius = size;
    double u[3], v[3];
    vtkPhongLightShape::GetAxes(l, u, v);
    r.U = dvec3(u[0], u[1], u[2]);
    r.V = dvec3(v[0], v[1], v[2]);
    for (int ch = 0; ch < 3; ++ch)
    {
      r.Ip[ch] = l->GetDiffuseColor()[ch] * l->GetIntensity();
    }
    refs.push_back(r);
  }
  return raw;
}
} // namespace

TEST(PassLightShapes, FarFromASmallLightMostBlocksTakeThePointPathWithinTheTolerance)
{
  // (c) A sphere of ~32K triangles under small lights far away, per pixel, per vertex, per face:
  // the point path on most evaluations, the image within AdaptiveTolerance of the exact one
  // (tolerance 0); nearer lights take it on fewer, and stay within it. Two lights share it.
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(128);
  source->SetPhiResolution(128);
  source->Update();
  struct Case
  {
    const char* Name;
    double Distance, Size;
    int Shapes[2];
  };
  const Case cases[] = { { "far rectangle", 8, 0.05, { vtkPhongLightShape::RECTANGLE, -1 } },
    { "far sphere", 8, 0.05, { vtkPhongLightShape::SPHERE, -1 } },
    { "near rectangle + sphere", 1.6, 0.15,
      { vtkPhongLightShape::RECTANGLE, vtkPhongLightShape::SPHERE } } };
  const double tolerance = 0.5 / 255;
  for (const Case& c : cases)
  {
    std::vector<vtkSmartPointer<vtkLight>> lights;
    std::vector<RefLight> refs;
    const std::vector<vtkLight*> raw = FarLights(c.Shapes, c.Distance, c.Size, lights, refs);
    vtkNew<vtkRenderer> renderer = Scene(source->GetOutput(), 32, raw, dvec3(0.3, -0.8, 3.2));
    for (int mode : { Renderer::PHONG, Renderer::GOURAUD, Renderer::FLAT, Renderer::ADAPTIVE })
    {
      Renderer software;
      Renderer::Settings settings;
      settings.VTKCompatible = mode == Renderer::ADAPTIVE;
      settings.ShadingOverride = mode == Renderer::ADAPTIVE ? Renderer::PHONG : mode;
      settings.AdaptiveTolerance = 0;
      const Renderer::Report exact = software.Render(renderer, W, H, settings);
      const std::vector<float> reference = software.GetFramebuffer().Color;
      settings.ShadingOverride = mode;
      settings.AdaptiveTolerance = tolerance;
      const Renderer::Report leave = software.Render(renderer, W, H, settings);
      const double difference = MaxDifference(software, reference);
      const double share = double(leave.ShapePointEvaluations) /
        double(leave.ShapePointEvaluations + leave.ShapeExactEvaluations);
      std::printf("[%s, mode %d] %zu point / %zu exact evaluations (%.1f%% point; exact run: "
                  "%zu exact), max |leave-out - exact| %.3g (tolerance %.3g)\n",
        c.Name, mode, leave.ShapePointEvaluations, leave.ShapeExactEvaluations, 100 * share,
        exact.ShapeExactEvaluations, difference, tolerance);
      EXPECT_EQ(exact.ShapePointEvaluations, 0u);
      EXPECT_LE(difference, tolerance) << c.Name << ", mode " << mode;
      if (difference > tolerance && mode == Renderer::PHONG)
      {
        ExplainDifference(renderer, source->GetOutput(), software, reference, refs, tolerance);
      }
      if (c.Distance > 4 && mode != Renderer::ADAPTIVE)
      {
        EXPECT_GT(share, 0.9) << c.Name << ", mode " << mode;
      }
      EXPECT_GT(leave.ShapePointEvaluations, 0u) << c.Name << ", mode " << mode;
    }
  }
}

class PassLightShapesRender : public RenderTest
{
};

namespace
{
/// A scene for PassTestUtil's Render(): the plane with SetMaterial()'s material, lit by `light`.
std::function<void(vtkRenderer*)> PlaneWith(vtkPolyData* plane, vtkLight* light)
{
  vtkSmartPointer<vtkPolyData> keep = plane;
  vtkSmartPointer<vtkLight> lit = light;
  return [keep, lit](vtkRenderer* r)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(keep);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    SetMaterial(actor->GetProperty(), 32);
    r->AddActor(actor);
    r->AddLight(lit);
  };
}

/// The HDR image of the last render of `pass`, as floats.
std::vector<float> HDR(vtkSoftwarePhongPass* pass)
{
  const float* c = static_cast<float*>(pass->GetHDRImage()->GetScalarPointer());
  return std::vector<float>(c, c + 3 * W * H);
}
} // namespace

TEST_F(PassLightShapesRender, ABadShapeGivesAnErrorAndTheLightAsVTKDrawsItWithoutNaN)
{
  // (d) A sphere on a directional light, a zero radius, parallel axes: one error naming each
  // (again only when what it says changes); the light drawn as VTK draws it (the image equals
  // that of the same light without a shape); no NaN. A shaped light's attenuation and cone,
  // not used: a warning.
  vtkSmartPointer<vtkPolyData> plane = Plane(8);
  auto scene = [&](vtkLight* light) { return PlaneWith(plane, light); };
  vtkNew<vtkLight> directional;
  directional->SetLightTypeToSceneLight();
  directional->SetPositional(false);
  directional->SetPosition(0.3, 0.2, 1);
  directional->SetFocalPoint(0, 0, 0);
  vtkNew<vtkLight> zero = MakeLight(dvec3(0.1, 0.2, 0.5), vtkPhongLightShape::POINT);
  vtkNew<vtkLight> parallel = MakeLight(dvec3(0.1, 0.2, 0.5), vtkPhongLightShape::POINT);
  struct Case
  {
    vtkLight* Light;
    std::function<void()> Shape;
    const char* Says;
  };
  const double u[3] = { 0.2, 0, 0 }, v[3] = { 0.4, 0, 0 };
  const Case cases[] = { { directional, [&]() { vtkPhongLightShape::SetSphere(directional, 0.2); },
                           "positional" },
    { zero, [&]() { vtkPhongLightShape::SetSphere(zero, 0.0); }, "radius must be > 0" },
    { parallel, [&]() { vtkPhongLightShape::SetRectangle(parallel, u, v); }, "not parallel" } };
  for (const Case& c : cases)
  {
    vtkNew<vtkSoftwarePhongPass> plain;
    Render(scene(c.Light), plain);
    const std::vector<float> without = HDR(plain);
    c.Shape();
    vtkNew<vtkSoftwarePhongPass> pass;
    std::vector<std::string> errors;
    vtkNew<vtkCallbackCommand> observer;
    observer->SetClientData(&errors);
    observer->SetCallback([](vtkObject*, unsigned long, void* data, void* text)
      { static_cast<std::vector<std::string>*>(data)->push_back(static_cast<const char*>(text)); });
    pass->AddObserver(vtkCommand::ErrorEvent, observer);
    vtkNew<vtkRenderWindow> window;
    Render(scene(c.Light), pass, window);
    window->Render(); // the same again: no second error
    const std::vector<float> with = HDR(pass);
    ASSERT_EQ(errors.size(), 1u) << c.Says;
    std::printf("[%s] %s\n", c.Says, errors[0].c_str());
    EXPECT_NE(errors[0].find(c.Says), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("drawn as VTK draws it"), std::string::npos) << errors[0];
    EXPECT_FALSE(AnyNaN(with));
    std::size_t differ = 0;
    for (std::size_t k = 0; k < with.size(); ++k)
    {
      differ += with[k] != without[k];
    }
    EXPECT_EQ(differ, 0u) << c.Says << ": the light without its shape";
    EXPECT_EQ(pass->GetLastNumberOfShapedLights(), 0);
    vtkPhongLightShape::SetPoint(c.Light);
  }
  // What a shaped light does not use.
  vtkNew<vtkLight> attenuated = MakeLight(dvec3(0.1, 0.2, 0.5), vtkPhongLightShape::SPHERE);
  attenuated->SetAttenuationValues(1, 0.5, 0);
  attenuated->SetConeAngle(45);
  vtkNew<vtkSoftwarePhongPass> pass;
  const std::vector<std::string>& warnings = RecordWarnings(pass);
  Render(scene(attenuated), pass);
  ASSERT_EQ(warnings.size(), 1u);
  std::printf("[not used] %s\n", warnings[0].c_str());
  EXPECT_NE(warnings[0].find("attenuation values and spot cone are not used"), std::string::npos);
  EXPECT_EQ(pass->GetLastNumberOfShapedLights(), 1);
  EXPECT_FALSE(AnyNaN(HDR(pass)));
}

TEST_F(PassLightShapesRender, PointOnlyScenesRenderBitIdenticallyAndTheStatisticsSaySo)
{
  // (e) Point lights only (positional, directional, a headlight-only scene): the image of a
  // light given a shape and then set back to a point is the image it had, bit for bit, colour
  // and depth; statistics, Print and the statistics line name the shapes only when there are.
  vtkSmartPointer<vtkPolyData> plane = Plane(16);
  vtkNew<vtkSphereSource> ball;
  ball->SetCenter(0.2, 0.1, 0.3);
  ball->SetRadius(0.3);
  ball->Update();
  vtkNew<vtkLight> positional = MakeLight(dvec3(0.1, 0.2, 0.8), vtkPhongLightShape::POINT);
  vtkNew<vtkLight> directional;
  directional->SetLightTypeToSceneLight();
  directional->SetPosition(-1, 0.5, 1);
  for (int lights = 0; lights < 2; ++lights) // 0: VTK's headlight alone (no light added)
  {
    auto scene = [&](vtkRenderer* r)
    {
      for (vtkPolyData* pd : { plane.Get(), ball->GetOutput() })
      {
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(pd);
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        SetMaterial(actor->GetProperty(), 32);
        r->AddActor(actor);
      }
      if (lights)
      {
        r->AddLight(positional);
        r->AddLight(directional);
      }
    };
    auto hdr = [](vtkSoftwarePhongPass* p)
    {
      vtkImageData* image = p->GetHDRImage();
      const float* c = static_cast<float*>(image->GetScalarPointer());
      std::vector<float> all(c, c + 3 * W * H);
      const float* d = static_cast<float*>(p->GetDepthImage()->GetScalarPointer());
      all.insert(all.end(), d, d + W * H);
      return all;
    };
    vtkNew<vtkSoftwarePhongPass> before, shaped, after;
    Render(scene, before);
    const std::vector<float> a = hdr(before);
    vtkPhongLightShape::SetSphere(positional, 0.2);
    Render(scene, shaped);
    const std::vector<float> b = hdr(shaped);
    vtkPhongLightShape::SetPoint(positional);
    Render(scene, after);
    EXPECT_EQ(hdr(after), a) << "lights " << lights;
    EXPECT_EQ(before->GetLastNumberOfShapedLights(), 0);
    EXPECT_EQ(before->GetLastNumberOfShapePointEvaluations(), 0);
    EXPECT_EQ(before->GetLastNumberOfShapeExactEvaluations(), 0);
    EXPECT_EQ(before->GetLastStatistics().find("shaped"), std::string::npos);
    if (lights)
    {
      EXPECT_NE(b, a) << "the shape is drawn";
      EXPECT_EQ(shaped->GetLastNumberOfShapedLights(), 1);
      EXPECT_GT(shaped->GetLastNumberOfShapePointEvaluations() +
          shaped->GetLastNumberOfShapeExactEvaluations(),
        0);
      EXPECT_NE(shaped->GetLastStatistics().find("shaped lights (drawn by this pass only)"),
        std::string::npos)
        << shaped->GetLastStatistics();
      std::ostringstream print;
      shaped->Print(print);
      EXPECT_NE(print.str().find("drawn by this pass only"), std::string::npos);
      EXPECT_NE(print.str().find("LastNumberOfShapePointEvaluations"), std::string::npos);
      std::printf("%s\n", shaped->GetLastStatistics().c_str());
    }
  }
}
