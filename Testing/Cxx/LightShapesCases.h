// SPDX-License-Identifier: BSD-3-Clause
// What TestLightShapes' files share: a light and a shaded point in double, the reference's
// value for it (LightShapesReference*.h), random configurations (seeded), the bounds each
// result is held to (LightShapesConditioning.h), and the "measured:" lines they print.
#pragma once

#include "LightShapes.h"
#include "LightShapesConditioning.h"
#include "LightShapesReferenceSphere.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace lightcases
{
using V = phong::Vec3<double>;
using ref::LD;
using Kind = ref::Integrand::Kind;
const double kU = std::numeric_limits<double>::epsilon() / 2; // unit roundoff
const double kPi = 3.14159265358979323846;

inline ref::V3 L(const V& a)
{
  return ref::V3(a.x, a.y, a.z);
}

/// A light and a shaded point, in double (the reference reads the same doubles).
struct Config
{
  phong::LightShape<double> Shape;
  V P{ 0 }, Point{ 0 }, N{ 0, 0, 1 }, View{ 0, 0, 1 };
};

inline Config rectangle(const V& c, const V& u, const V& v, const V& n, const V& view)
{
  Config k;
  k.Shape.Kind = phong::LightShapeKind::Rectangle;
  k.Shape.AxisU = u;
  k.Shape.AxisV = v;
  k.P = c;
  k.N = n;
  k.View = view;
  return k;
}

inline Config sphere(const V& c, double r, const V& n, const V& view)
{
  Config k;
  k.Shape.Kind = phong::LightShapeKind::Sphere;
  k.Shape.Radius = r;
  k.P = c;
  k.N = n;
  k.View = view;
  return k;
}

/// Le ∫ g dω by the reference, for the light relative to the point.
inline LD reference(const Config& k, Kind what, double shininess)
{
  const ref::Integrand g = ref::integrand(what, L(k.N), L(k.View), shininess);
  const ref::V3 c = L(k.P) - L(k.Point);
  return k.Shape.Kind == phong::LightShapeKind::Sphere
    ? ref::sphere(c, k.Shape.Radius, g)
    : ref::rectangle(c, L(k.Shape.AxisU), L(k.Shape.AxisV), g);
}

inline double areaOf(const Config& k)
{
  return k.Shape.Kind == phong::LightShapeKind::Sphere
    ? kPi * k.Shape.Radius * k.Shape.Radius
    : 4 * glm::length(glm::cross(k.Shape.AxisU, k.Shape.AxisV));
}

inline phong::ShapeFactors<double> evaluate(const Config& k, phong::SpecularModel model, double n,
  const phong::ShapeOptions<double>& o = phong::ShapeOptions<double>())
{
  return phong::shapeFactors(k.Shape, k.P, k.Point, k.N, k.View, model, n, o);
}

inline std::mt19937_64& rng()
{
  static std::mt19937_64 g(20250125);
  return g;
}
/// Each test seeds its own configurations, so that a filtered run draws the same ones.
inline void reseed(unsigned seed)
{
  rng().seed(20250125 + seed);
}
inline double uniform(double a, double b)
{
  return std::uniform_real_distribution<double>(a, b)(rng());
}
inline double logUniform(double a, double b)
{
  return std::exp(uniform(std::log(a), std::log(b)));
}
inline V unitVector()
{
  for (;;)
  {
    const V x(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const double l = glm::length(x);
    if (l > 0.1 && l <= 1)
    {
      return x / l;
    }
  }
}

/// A random shaded point facing roughly towards the light (the horizon cuts many sources),
/// the eye on its front side (N·V > 0.05).
inline void randomSurface(Config& k, const V& towardsLight)
{
  k.N = glm::normalize(unitVector() + towardsLight);
  V view = unitVector();
  view = glm::dot(view, k.N) < 0 ? -view : view;
  k.View = glm::dot(view, k.N) < 0.05 ? glm::normalize(view + 0.1 * k.N) : view;
}

inline Config randomRectangle()
{
  const V dir = unitVector();
  const V c = logUniform(0.05, 5) * dir;
  V u = logUniform(0.02, 2) * unitVector(), v;
  do
  {
    v = logUniform(0.02, 2) * unitVector();
  } while (glm::length(glm::cross(glm::normalize(u), glm::normalize(v))) < 0.3);
  v = glm::dot(glm::cross(u, v), c) > 0 ? -v : v; // the point on the emitting side
  Config k = rectangle(c, u, v, V(0, 0, 1), V(0, 0, 1));
  randomSurface(k, dir);
  return k;
}

inline Config randomSphere()
{
  const V dir = unitVector();
  const double d = logUniform(0.05, 5);
  Config k = sphere(d * dir, d * logUniform(1e-3, 0.95), V(0, 0, 1), V(0, 0, 1));
  randomSurface(k, dir);
  return k;
}

/// The bound a result is held to, and what it is made of: the method's own target (closed
/// forms 1e-12, the quadrature its Tolerance) relative to the truth, plus kConditioning times
/// the conditioning u·A (LightShapesConditioning.h: the first-order change for one rounding of
/// every input, what a backward-stable computation in double is within a few times of), plus
/// the bottom of double's normal range (a truth below it rounds to 0 or a subnormal).
struct Bound
{
  double Value = 0;
  double Conditioning = 0; ///< u·A / truth: the relative error one rounding of the inputs makes
};
const double kConditioning = 4;
const double kClosedForm = 1e-12;

inline Bound boundFor(const Config& k, Kind what, double n, LD truth, double target)
{
  truth = std::max(truth, LD(0)); // a reference of a vanishing value may round below 0
  const ref::Integrand g = ref::integrand(what, L(k.N), L(k.View), n);
  const ref::V3 c = L(k.P) - L(k.Point);
  const bool isSphere = k.Shape.Kind == phong::LightShapeKind::Sphere;
  const LD a = lightcond::sensitivity(
    isSphere, c, k.Shape.Radius, L(k.Shape.AxisU), L(k.Shape.AxisV), g, truth);
  Bound b;
  const LD floor = std::numeric_limits<double>::min();
  b.Conditioning = static_cast<double>(kU * a / std::max(truth, floor));
  b.Value = static_cast<double>(target * truth + kConditioning * kU * a) +
    std::numeric_limits<double>::min();
  return b;
}

/// |value − truth| and its ratio to the truth (to double's smallest normal number when the
/// truth is below it: there double has no relative precision to give), in long double.
inline double absError(double value, LD truth)
{
  return static_cast<double>(std::fabs(value - truth));
}
inline double relError(double value, LD truth)
{
  const LD floor = std::numeric_limits<double>::min();
  return static_cast<double>(std::fabs(value - truth) / std::max(truth, floor));
}

/// Largest measured error and its ratio to the bound, printed as a "measured:" line.
struct Tally
{
  std::string Name;
  double MaxRel = 0, MaxToBound = 0, MaxConditioning = 0;
  int Count = 0, Closed = 0;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  void add(double value, LD truth, const Bound& bound, bool closed = false)
  {
    const double err = absError(value, truth);
    this->MaxRel = std::max(this->MaxRel, relError(value, truth));
    this->MaxToBound = std::max(this->MaxToBound, err / bound.Value);
    this->MaxConditioning = std::max(this->MaxConditioning, bound.Conditioning);
    ++this->Count;
    this->Closed += closed ? 1 : 0;
    EXPECT_LE(err, bound.Value) << this->Name << " #" << this->Count << ": " << value << " vs "
                                << static_cast<double>(truth);
  }
  ~Tally()
  {
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - this->Start)
        .count();
    std::printf("measured: %s: %d cases (%d closed form), max rel err %.2e, max err/bound "
                "%.2e, max u·A/truth %.1e (%.0f ms with the reference)\n",
      this->Name.c_str(), this->Count, this->Closed, this->MaxRel, this->MaxToBound,
      this->MaxConditioning, ms);
  }
};

/// The target of a specular result: 1e-12 for a closed form, the quadrature's tolerance.
inline double specularTarget(const phong::ShapeFactors<double>& f,
  const phong::ShapeOptions<double>& o = phong::ShapeOptions<double>())
{
  return f.Method == phong::SpecularMethod::ClosedForm ? kClosedForm : o.Tolerance;
}

inline void checkDiffuse(Tally& t, const Config& k)
{
  const phong::ShapeFactors<double> f = evaluate(k, phong::SpecularModel::Phong, 1);
  ASSERT_EQ(f.Status, phong::ShapeStatus::Ok);
  const LD truth = reference(k, Kind::Diffuse, 0);
  t.add(f.Diffuse, truth, boundFor(k, Kind::Diffuse, 0, truth, kClosedForm), true);
}

inline void checkSpecular(Tally& t, const Config& k, phong::SpecularModel model, double n)
{
  const phong::ShapeFactors<double> f = evaluate(k, model, n);
  ASSERT_EQ(f.Status, phong::ShapeStatus::Ok);
  const Kind what = model == phong::SpecularModel::Phong ? Kind::Phong : Kind::Blinn;
  const LD truth = reference(k, what, n);
  const bool closed = f.Method == phong::SpecularMethod::ClosedForm;
  t.add(f.Specular, truth, boundFor(k, what, n, truth, specularTarget(f)), closed);
}
/// Points the lobe's axis R_V at a random point of the source (V = its mirror about N), when
/// that point is above the horizon: a highlight on the source.
inline void aimLobe(Config& k)
{
  const V c = k.P - k.Point;
  const V target = k.Shape.Kind == phong::LightShapeKind::Sphere
    ? c + k.Shape.Radius * unitVector()
    : c + uniform(-1, 1) * k.Shape.AxisU + uniform(-1, 1) * k.Shape.AxisV;
  const V l = glm::normalize(target);
  const double NoL = glm::dot(k.N, l);
  if (NoL > 0.05)
  {
    k.View = glm::normalize(2 * NoL * k.N - l);
  }
}

inline void randomSpecular(const char* shape, Config (*make)(), phong::SpecularModel model,
  std::initializer_list<double> exponents, int count)
{
  const char* name = model == phong::SpecularModel::Phong ? "Phong" : "Blinn";
  for (double n : exponents)
  {
    char label[96];
    std::snprintf(label, sizeof label, "%s %s n = %g, random", shape, name, n);
    Tally t{ label };
    for (int i = 0; i < (n < 1000 ? count : std::max(2, count / 3)); ++i)
    {
      Config k = make();
      if (i % 2 == 1)
      {
        aimLobe(k); // half the cases with the highlight on the source
      }
      checkSpecular(t, k, model, n);
    }
  }
}

} // namespace lightcases
