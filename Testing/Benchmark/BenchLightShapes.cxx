// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (issue 25): distributed lights. (1) The cost of one evaluation in the core
// (LightShapes.h, LightShapeBound.h), single thread, over random points under the light: a point
// light, a sphere and a rectangle, diffuse only, Phong n = 32 and n = 1000, in double (the
// pass's choice) and float; the bound and the point approximation the leave-out uses. (2) A
// 1M-triangle sphere at 1920x1080 drawn per pixel with one rectangle (or sphere) light against
// the same frame with a point light: the CPU time of the software renderer (vertex stage,
// rasterise and shade; the mesh cache built before timing), the ratio, the share of evaluations
// that took the point path, and the floor: the core's own cost per exact evaluation of this
// frame's points times their number, over the threads, beside what the frame spends beyond the
// point light's. Frames of the configurations interleaved. Window-less (no X needed).
//   BenchLightShapes [--quick] [--frames N]
#include "LightShapeBound.h"
#include "LightShapes.h"
#include "vtkPhongLightShape.h"
#include "vtkPhongSoftwareRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;
using Renderer = vtkPhongSoftwareRenderer;
template <typename T>
using V3 = phong::Vec3<T>;

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
}

/// A shaded point: position relative to the light's centre, unit normal, unit view vector.
struct Point
{
  V3<double> P, N, V;
};

/// Points in a slab 1 to 4 below the light (its emitting side), normals within 80° of the
/// direction to the light, view vectors on the normal's side.
std::vector<Point> RandomPoints(std::size_t n)
{
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> u(-1, 1);
  auto unit = [&]()
  {
    V3<double> d;
    do
    {
      d = V3<double>(u(rng), u(rng), u(rng));
    } while (glm::length(d) > 1 || glm::length(d) < 0.1);
    return glm::normalize(d);
  };
  std::vector<Point> points(n);
  for (Point& q : points)
  {
    q.P = V3<double>(2 * u(rng), 2 * u(rng), -2.5 + 1.5 * u(rng));
    const V3<double> toLight = glm::normalize(-q.P);
    do
    {
      q.N = unit();
    } while (glm::dot(q.N, toLight) < std::cos(80 * 3.14159265358979 / 180));
    do
    {
      q.V = unit();
    } while (glm::dot(q.V, q.N) < 0.05);
  }
  return points;
}

template <typename T>
phong::LightShape<T> Shape(phong::LightShapeKind kind)
{
  phong::LightShape<T> s;
  s.Kind = kind;
  s.Radius = T(0.3);
  s.AxisU = V3<T>(T(0.5), 0, 0);
  s.AxisV = V3<T>(0, T(-0.3), 0); // u × v = −z: towards the points
  return s;
}

/// ns per call of f over the points (single thread), the least of three rounds; `sink` keeps
/// the results alive.
template <typename F>
double NsPerCall(const std::vector<Point>& points, F&& f, double& sink)
{
  double best = HUGE_VAL;
  for (int round = 0; round < 3; ++round)
  {
    const auto t0 = Clock::now();
    for (const Point& q : points)
    {
      sink += f(q);
    }
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    best = std::min(best, ns / double(points.size()));
  }
  return best;
}

/// One row: point, sphere, rectangle for one lobe (n < 0: diffuse only), in scalar type T: the
/// core's relative targets (the pass's, 1e-6 and 1e-7 in double; float's own) with the
/// bounded-absolute path at `absolute` (0: off, the filters' exact path; the pass's 1e-7).
template <typename T>
void CoreRow(
  const char* name, double n, double absolute, const std::vector<Point>& points, double& sink)
{
  phong::ShapeOptions<T> o;
  o.Tolerance = std::max(T(1e-6), o.Tolerance);
  o.ClosedFormTolerance = std::max(T(1e-7), o.ClosedFormTolerance);
  o.AbsoluteTolerance = T(absolute);
  o.Specular = n >= 0;
  const T shininess = T(n >= 0 ? n : 1);
  const V3<T> centre(0);
  double ns[3];
  int k = 0;
  for (phong::LightShapeKind kind : { phong::LightShapeKind::Point, phong::LightShapeKind::Sphere,
         phong::LightShapeKind::Rectangle })
  {
    const phong::LightShape<T> s = Shape<T>(kind);
    ns[k++] = NsPerCall(
      points,
      [&](const Point& q)
      {
        const phong::ShapeFactors<T> f = phong::shapeFactors(
          s, centre, V3<T>(q.P), V3<T>(q.N), V3<T>(q.V), phong::SpecularModel::Phong, shininess, o);
        return double(f.Diffuse + f.Specular);
      },
      sink);
  }
  std::printf("%-30s | %9.0f %9.0f %9.0f\n", name, ns[0], ns[1], ns[2]);
}

void CoreTable(bool quick)
{
  const std::vector<Point> points = RandomPoints(quick ? 200 : 4000);
  double sink = 0;
  std::printf("One evaluation in the core, ns (single thread, %zu random points 1 to 4 below "
              "the light; sphere r = 0.3, rectangle 1 x 0.6; quadrature 1e-6 and closed form's "
              "rounding 1e-7 relative; (pass): and the bounded-absolute path at 1e-7, the "
              "pass's)\n\n",
    points.size());
  std::printf("%-30s | %9s %9s %9s\n", "", "point", "sphere", "rectangle");
  CoreRow<double>("double, diffuse only", -1, 0, points, sink);
  CoreRow<double>("double, Phong n = 32, relative", 32, 0, points, sink);
  CoreRow<double>("double, Phong n = 32 (pass)", 32, 1e-7, points, sink);
  CoreRow<double>("double, Phong n = 1000, rel.", 1000, 0, points, sink);
  CoreRow<double>("double, Phong n = 1000 (pass)", 1000, 1e-7, points, sink);
  CoreRow<float>("float, diffuse only", -1, 0, points, sink);
  CoreRow<float>("float, Phong n = 32 (pass)", 32, 1e-7, points, sink);
  // The leave-out's own calls: the bound (at a point with its normal, and over a ball of radius
  // 0.05 with any normal) and the point approximation.
  double b[3][2];
  int k = 0;
  for (phong::LightShapeKind kind :
    { phong::LightShapeKind::Sphere, phong::LightShapeKind::Rectangle })
  {
    const phong::LightShape<double> s = Shape<double>(kind);
    b[k][0] = NsPerCall(
      points,
      [&](const Point& q)
      {
        const phong::ShapePointBound<double> r = phong::shapePointBound(
          s, V3<double>(0), q.P, 0.0, &q.N, phong::SpecularModel::Phong, 32.0, true);
        return r.Diffuse + r.Specular;
      },
      sink);
    b[k][1] = NsPerCall(
      points,
      [&](const Point& q)
      {
        const phong::ShapeFactors<double> f = phong::shapePointFactors(
          s, V3<double>(0), q.P, q.N, q.V, phong::SpecularModel::Phong, 32.0, true);
        return f.Diffuse + f.Specular;
      },
      sink);
    ++k;
  }
  std::printf("%-30s | %9s %9.0f %9.0f\n", "bound at a point (n = 32)", "", b[0][0], b[1][0]);
  std::printf("%-30s | %9s %9.0f %9.0f\n", "point approximation (n = 32)", "", b[0][1], b[1][1]);
  std::printf("(checksum %.3g)\n\n", sink);
}

/// The frame: a sphere of radius 1.6 seen from 6 away (30° view angle: ~0.9M pixels at 1080p),
/// Phong n = 32, lit by one light at `at` of the given shape, as bright on the sphere at any
/// distance (intensity ∝ distance²).
vtkSmartPointer<vtkRenderer> SphereScene(vtkPolyData* sphere, int shape, const V3<double>& at)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(sphere);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToPhong();
  actor->GetProperty()->SetAmbient(0.05);
  actor->GetProperty()->SetDiffuse(0.7);
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(32);
  renderer->AddActor(actor);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetPosition(at.x, at.y, at.z);
  light->SetFocalPoint(0, 0, 0);
  light->SetConeAngle(180);
  const double d = glm::length(at) - 1.6;
  light->SetIntensity(d * d);
  const V3<double> n = -glm::normalize(at), u = glm::normalize(glm::cross(n, V3<double>(0, 1, 0)));
  const V3<double> v = glm::cross(n, u); // u × v = n: the rectangle faces the sphere
  const double ua[3] = { 0.4 * u.x, 0.4 * u.y, 0.4 * u.z },
               va[3] = { 0.25 * v.x, 0.25 * v.y, 0.25 * v.z };
  if (shape == vtkPhongLightShape::RECTANGLE)
  {
    vtkPhongLightShape::SetRectangle(light, ua, va);
  }
  else if (shape == vtkPhongLightShape::SPHERE)
  {
    vtkPhongLightShape::SetSphere(light, 0.3);
  }
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
  return renderer;
}

/// The core's own cost of a frame's shaped-light evaluations (the floor of any pass making
/// them): the frame's pixels (every Stride-th row and column) ray-cast on the exact sphere, each
/// taking the path the pass's per-fragment rule takes there (vtkPhongPassLightShapes.cxx,
/// ShapeLights::Choose: LightShapeBound.h at the point with its normal, Phong's lobe aside of
/// the source, the tolerance 0.5/255); Time() runs the core on those paths on the frame's threads
/// (wall time: a loaded machine slows it as it slows the frame), times Stride². The point path
/// is left out (it replaces the point light's own evaluation).
struct FrameFloor
{
  static constexpr int Stride = 6;
  struct Sample
  {
    Point Q;
    int Path; ///< 0 point, 1 diffuse exact + specular point, 2 exact
  };
  std::vector<Sample> Samples;
  phong::LightShape<double> Shape;
  std::size_t Counts[3] = { 0, 0, 0 }; ///< the evaluations by path (× Stride²)

  FrameFloor(int shape, const V3<double>& at, int width, int height);
  double Time(bool allExact) const;
};

FrameFloor::FrameFloor(int shape, const V3<double>& at, int width, int height)
{
  const V3<double> eye(0, 0, 6);
  const double t = std::tan(15 * 3.14159265358979 / 180), aspect = double(width) / height;
  phong::LightShape<double>& s = this->Shape;
  s = ::Shape<double>(static_cast<phong::LightShapeKind>(shape));
  const V3<double> ln = -glm::normalize(at),
                   u = glm::normalize(glm::cross(ln, V3<double>(0, 1, 0)));
  s.AxisU = 0.4 * u;
  s.AxisV = 0.25 * glm::cross(ln, u);
  const double reach = shape == vtkPhongLightShape::SPHERE
    ? s.Radius
    : std::max(glm::length(s.AxisU + s.AxisV), glm::length(s.AxisU - s.AxisV));
  const double d = glm::length(at) - 1.6, ip = d * d, tolerance = 0.5 / 255;
  for (int j = Stride / 2; j < height; j += Stride)
  {
    for (int i = Stride / 2; i < width; i += Stride)
    {
      const V3<double> dir = glm::normalize(
        V3<double>((2 * (i + 0.5) / width - 1) * t * aspect, (2 * (j + 0.5) / height - 1) * t, -1));
      const double b = glm::dot(eye, dir), c = glm::dot(eye, eye) - 1.6 * 1.6;
      if (b * b - c < 0)
      {
        continue;
      }
      const V3<double> p = eye + (-b - std::sqrt(b * b - c)) * dir;
      Sample x{ { p - at, glm::normalize(p), glm::normalize(eye - p) }, 2 };
      const phong::ShapePointBound<double> bound = phong::shapePointBound(
        s, V3<double>(0), x.Q.P, 0.0, &x.Q.N, phong::SpecularModel::Phong, 32.0, true);
      // Phong's lobe aside of the source: cos^32(angle(R, ĉ) − β) / ρ².
      const V3<double> r = 2.0 * glm::dot(x.Q.N, x.Q.V) * x.Q.N - x.Q.V, cdir = -x.Q.P;
      const double dist = glm::length(cdir), rho = dist - reach;
      const double theta =
        std::acos(std::clamp(glm::dot(r, cdir) / (glm::length(r) * dist), -1.0, 1.0)) -
        std::asin(std::min(1.0, reach / dist)) - 1e-6;
      const double aside = !(rho > 0) || !(theta > 0) ? HUGE_VAL
        : theta >= 1.5707963                          ? 0.0
                                                      : std::pow(std::cos(theta), 32) / (rho * rho);
      const double eD = ip * 0.7 * bound.Diffuse, eS = ip * 0.4 * std::min(bound.Specular, aside);
      x.Path = eD + eS <= tolerance ? 0 : eS <= tolerance ? 1 : 2;
      this->Counts[x.Path] += Stride * Stride;
      this->Samples.push_back(x);
    }
  }
}

double FrameFloor::Time(bool allExact) const
{
  phong::ShapeOptions<double> o;
  o.Tolerance = 1e-6; // ShapeLights::Tolerance, ClosedFormTolerance, AbsoluteTolerance
  o.ClosedFormTolerance = 1e-7;
  // The pass's: the bounded-absolute path for rectangles (and for spheres without the leave-out).
  o.AbsoluteTolerance = this->Shape.Kind == phong::LightShapeKind::Sphere ? 0.0 : 1e-7;
  tbb::enumerable_thread_specific<double> sinks(0.0);
  const auto t0 = Clock::now();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, this->Samples.size(), 4),
    [&](const tbb::blocked_range<std::size_t>& range)
    {
      double& sink = sinks.local();
      for (std::size_t k = range.begin(); k != range.end(); ++k)
      {
        const Point& q = this->Samples[k].Q;
        const int path = allExact ? 2 : this->Samples[k].Path;
        phong::ShapeOptions<double> options = o;
        options.Specular = path == 2;
        if (path > 0)
        {
          const phong::ShapeFactors<double> f = phong::shapeFactors(
            this->Shape, V3<double>(0), q.P, q.N, q.V, phong::SpecularModel::Phong, 32.0, options);
          sink += f.Diffuse + f.Specular;
        }
        if (path == 1)
        {
          const phong::ShapeFactors<double> f = phong::shapePointFactors(
            this->Shape, V3<double>(0), q.P, q.N, q.V, phong::SpecularModel::Phong, 32.0, true);
          sink += f.Specular;
        }
      }
    });
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::printf("%s", sinks.combine(std::plus<double>()) == -1 ? " " : ""); // (results read)
  return Stride * Stride * ms;
}

struct Config
{
  const char* Name;
  int Shape;
  bool Far;
};

/// The frame table's rows: each configuration's median against its point light's, its
/// evaluations by path, and the floor beside it.
void PrintRows(const Config* configs, std::size_t count, const std::vector<std::vector<double>>& ms,
  const std::vector<Renderer::Report>& last, const std::vector<FrameFloor>& floors,
  const std::vector<std::vector<double>>& floorMs)
{
  std::printf("%-16s | %9s %7s | %9s %9s %9s %7s | %9s %9s %6s %9s\n", "light", "CPU ms", "ratio",
    "point ev", "exact ev", "(spec pt)", "point%", "extra ms", "floor ms", "x floor", "all exact");
  for (std::size_t c = 0; c < count; ++c)
  {
    const Renderer::Report& r = last[c];
    const double base = Median(ms[configs[c].Far ? 3 : 0]), t = Median(ms[c]);
    const std::size_t all = r.ShapePointEvaluations + r.ShapeExactEvaluations;
    if (configs[c].Shape == vtkPhongLightShape::POINT)
    {
      std::printf("%-16s | %9.1f %7.2f |\n", configs[c].Name, t, 1.0);
      continue;
    }
    // The floor: the core's own cost of this frame's evaluations (and of every one exact).
    const double floor = Median(floorMs[c]), allExact = floors[c].Time(true);
    std::printf("%-16s | %9.1f %7.2f | %9zu %9zu %9zu %6.1f%% | %9.1f %9.1f %6.2f %9.1f\n",
      configs[c].Name, t, t / base, r.ShapePointEvaluations, r.ShapeExactEvaluations,
      r.ShapeSpecularPointEvaluations,
      all ? 100.0 * double(r.ShapePointEvaluations) / double(all) : 0.0, t - base, floor,
      floor > 0 ? (t - base) / floor : 0.0, allExact);
    std::printf("%-16s   (the floor's evaluations, ray-cast: %zu point, %zu exact, %zu of them "
                "specular point)\n",
      "", floors[c].Counts[0], floors[c].Counts[1] + floors[c].Counts[2], floors[c].Counts[1]);
  }
}

void FrameTable(bool quick, int frames)
{
  const int width = quick ? 640 : 1920, height = quick ? 360 : 1080;
  vtkNew<vtkSphereSource> source; // 1000 × 500: 998,000 triangles
  source->SetThetaResolution(quick ? 200 : 1000);
  source->SetPhiResolution(quick ? 101 : 501);
  source->SetRadius(1.6);
  source->Update();
  const V3<double> near(1.0, 0.9, 2.2), far = 15.0 * near;
  const Config configs[] = { { "point, near", vtkPhongLightShape::POINT, false },
    { "rectangle, near", vtkPhongLightShape::RECTANGLE, false },
    { "sphere, near", vtkPhongLightShape::SPHERE, false },
    { "point, far", vtkPhongLightShape::POINT, true },
    { "rectangle, far", vtkPhongLightShape::RECTANGLE, true },
    { "sphere, far", vtkPhongLightShape::SPHERE, true } };
  const std::size_t count = sizeof(configs) / sizeof(configs[0]);
  std::vector<vtkSmartPointer<vtkRenderer>> scenes;
  std::vector<Renderer> software(count);
  std::vector<std::vector<double>> ms(count);
  std::vector<Renderer::Report> last(count);
  Renderer::Settings settings;
  settings.ShadingOverride = Renderer::PHONG;
  settings.Bytes = false;
  std::vector<FrameFloor> floors;
  std::vector<std::vector<double>> floorMs(count);
  for (const Config& c : configs)
  {
    scenes.push_back(SphereScene(source->GetOutput(), c.Shape, c.Far ? far : near));
    floors.emplace_back(c.Shape == vtkPhongLightShape::POINT ? vtkPhongLightShape::SPHERE : c.Shape,
      c.Far ? far : near, width, height);
  }
  for (int f = -1; f < frames; ++f) // frame −1: the warm-up (mesh caches)
  {
    for (std::size_t c = 0; c < count; ++c)
    {
      last[c] = software[c].Render(scenes[c], width, height, settings);
      if (f >= 0)
      {
        ms[c].push_back(last[c].SetupMs + last[c].RasterMs);
        if (configs[c].Shape != vtkPhongLightShape::POINT) // (its floor beside its frame)
        {
          floorMs[c].push_back(floors[c].Time(false));
        }
      }
    }
  }
  const int threads = tbb::this_task_arena::max_concurrency();
  std::printf("%lld-triangle sphere at %dx%d, PHONG, one light, %d threads: CPU ms, median of %d "
              "frames\n\n",
    static_cast<long long>(source->GetOutput()->GetNumberOfPolys()), width, height, threads,
    frames);
  PrintRows(configs, count, ms, last, floors, floorMs);
  std::printf(
    "\nGoals (issue 25): <= 3x the point light's frame where the shape is exact, "
    "<= 1.5x where the leave-out takes the point path on most blocks. 'extra ms': the "
    "frame beyond the point light's; 'floor ms': the core's own cost of the frame's "
    "exact evaluations on their paths (ray-cast, the pass's rule, on the frame's threads, "
    "beside each frame: median); 'x floor': extra / floor; 'all exact': every fragment "
    "exact.\n");
}
} // namespace

int main(int argc, char* argv[])
{
  bool quick = false;
  int frames = 5;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
      frames = 1;
    }
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else
    {
      std::fprintf(stderr, "usage: BenchLightShapes [--quick] [--frames N]\n");
      return 2;
    }
  }
  CoreTable(quick);
  FrameTable(quick, frames);
  return 0;
}
