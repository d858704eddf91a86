// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the distributed lights' evaluator (Filters/Core/LightShapes.h) on random
// shapes, points, normals, views and shininess, finite or not. For finite input with a usable
// shape the factors must be finite, non-negative and within what any emitter can give
// (per unit Ip: diffuse ≤ π/A, the projected solid angle of a hemisphere over the area;
// specular ≤ 2π/A, the lobe being ≤ 1); for NaN or Inf input, or an unusable shape, the
// status must say so and the factors be zero. No VTK.
#include "LightShapes.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace
{
using V = phong::Vec3<double>;

/// A number: 0, ±1, a magnitude from 1e-12 to 1e12, rarely one near the ends of double's
/// range, or (when `special`) NaN or ±Inf.
double Number(FuzzedDataProvider& in, bool special)
{
  switch (in.ConsumeIntegralInRange<int>(0, 9))
  {
    case 0:
      return 0.0;
    case 1:
      return in.ConsumeBool() ? 1.0 : -1.0;
    case 2:
      return (in.ConsumeBool() ? -1.0 : 1.0) * std::pow(10.0, in.ConsumeIntegralInRange(-300, 300));
    case 3:
      if (special)
      {
        const int k = in.ConsumeIntegralInRange<int>(0, 2);
        return k == 0 ? std::numeric_limits<double>::quiet_NaN()
                      : (k == 1 ? 1.0 : -1.0) * std::numeric_limits<double>::infinity();
      }
      return 0.5;
    default:
      return (in.ConsumeBool() ? -1.0 : 1.0) *
        std::pow(10.0, in.ConsumeFloatingPointInRange<double>(-12.0, 12.0));
  }
}

V Vector(FuzzedDataProvider& in, bool special)
{
  if (in.ConsumeBool())
  {
    return V(in.ConsumeIntegralInRange<int>(-3, 3), in.ConsumeIntegralInRange<int>(-3, 3),
      in.ConsumeIntegralInRange<int>(-3, 3)); // exact, often on a plane or an axis
  }
  return V(Number(in, special), Number(in, special), Number(in, special));
}

/// A unit vector (the evaluator's contract for N and V), or the raw vector when `special`.
V Direction(FuzzedDataProvider& in, bool special)
{
  const V d = Vector(in, special);
  const double l = glm::length(d);
  return special || !(l > 0.0) || !std::isfinite(l) ? d : d / l;
}

bool Finite(const V& a)
{
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

[[noreturn]] void Fail(const char* what, const phong::LightShape<double>& s, const V& light,
  const V& p, const V& n, const V& v, int model, double shininess,
  const phong::ShapeFactors<double>& f)
{
  std::fprintf(stderr,
    "FuzzLightShapes: %s\n  kind=%d r=%.17g u=(%.17g,%.17g,%.17g) v=(%.17g,%.17g,%.17g)\n"
    "  light=(%.17g,%.17g,%.17g) p=(%.17g,%.17g,%.17g)\n  n=(%.17g,%.17g,%.17g) "
    "view=(%.17g,%.17g,%.17g) model=%d shininess=%.17g\n  status=%d diffuse=%.17g "
    "specular=%.17g\n",
    what, static_cast<int>(s.Kind), s.Radius, s.AxisU.x, s.AxisU.y, s.AxisU.z, s.AxisV.x, s.AxisV.y,
    s.AxisV.z, light.x, light.y, light.z, p.x, p.y, p.z, n.x, n.y, n.z, v.x, v.y, v.z, model,
    shininess, static_cast<int>(f.Status), f.Diffuse, f.Specular);
  std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  const bool special = in.ConsumeIntegralInRange<int>(0, 7) == 0;
  phong::LightShape<double> s;
  s.Kind = in.ConsumeBool() ? phong::LightShapeKind::Sphere : phong::LightShapeKind::Rectangle;
  s.Radius = std::fabs(Number(in, special));
  s.AxisU = Vector(in, special);
  s.AxisV = Vector(in, special);
  const V light = Vector(in, special), p = Vector(in, special);
  const V n = Direction(in, special), v = Direction(in, special);
  const int model = in.ConsumeIntegralInRange<int>(0, 1);
  static const double shininess[] = { 0.0, 0.5, 1.0, 2.0, 7.25, 32.0, 128.0, 1000.0, 1e4 };
  double power = shininess[in.ConsumeIntegralInRange<int>(0, 8)];
  if (special && in.ConsumeBool())
  {
    power = Number(in, true);
  }
  phong::ShapeOptions<double> options;
  options.Specular = in.ConsumeIntegralInRange<int>(0, 3) != 0;
  const auto kind = model == 0 ? phong::SpecularModel::Phong : phong::SpecularModel::BlinnPhong;
  const phong::ShapeFactors<double> f =
    phong::shapeFactors(s, light, p, n, v, kind, power, options);

  // What the shape reads: its radius or its axes, not both.
  const bool finiteShape = s.Kind == phong::LightShapeKind::Sphere
    ? std::isfinite(s.Radius)
    : Finite(s.AxisU) && Finite(s.AxisV);
  const bool finiteInput =
    finiteShape && Finite(light) && Finite(p) && Finite(n) && Finite(v) && std::isfinite(power);
  if (!(f.Diffuse >= 0.0) || !(f.Specular >= 0.0) || !std::isfinite(f.Diffuse) ||
    !std::isfinite(f.Specular))
  {
    Fail("a factor is negative, NaN or infinite", s, light, p, n, v, model, power, f);
  }
  if (!finiteInput && f.Status == phong::ShapeStatus::Ok)
  {
    Fail("NaN or Inf input was not reported", s, light, p, n, v, model, power, f);
  }
  if (f.Status != phong::ShapeStatus::Ok && (f.Diffuse != 0.0 || f.Specular != 0.0))
  {
    Fail("a failed status with a non-zero result", s, light, p, n, v, model, power, f);
  }
  if (f.Status == phong::ShapeStatus::Ok && glm::length(n) > 0.5 && glm::length(n) < 2.0)
  {
    // Per unit Ip: Le/Ip = 1/A, and ∫ max(N·ω,0) dω ≤ π, ∫ lobe dω ≤ 2π over a hemisphere.
    const double area = s.Kind == phong::LightShapeKind::Sphere
      ? phong::kPi<double> * s.Radius * s.Radius
      : 4.0 * glm::length(glm::cross(s.AxisU, s.AxisV));
    const double slack = 1.0 + 1e-9;
    if (area > 0.0 && std::isfinite(area) &&
      (f.Diffuse * area > phong::kPi<double> * slack ||
        f.Specular * area > 2.0 * phong::kPi<double> * slack))
    {
      Fail("more light than the emitter can give", s, light, p, n, v, model, power, f);
    }
  }
  return 0;
}
