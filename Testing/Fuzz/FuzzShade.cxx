// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: random one-light scenes through the equation (phong::shade and shadeVTK,
// Filters/Core/PhongLighting.h) in double against long double. The double result must be
// finite and within the first-order bound from the problem's conditioning that the
// extreme-case suite uses (Testing/Cxx/ExtremeBound.h); an ill-posed case (infinite bound)
// only has to be finite. No VTK.
#include "ExtremeBound.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace
{
/// A magnitude spread over 1e-9 … 1e9 (or 0, or 1), with a sign: what the bytes choose.
double Magnitude(FuzzedDataProvider& in)
{
  switch (in.ConsumeIntegralInRange<int>(0, 7))
  {
    case 0:
      return 0.0;
    case 1:
      return 1.0;
    case 2:
      return -1.0;
    default:
    {
      const double e = in.ConsumeFloatingPointInRange<double>(-9.0, 9.0);
      return (in.ConsumeBool() ? -1.0 : 1.0) * std::pow(10.0, e);
    }
  }
}

/// A vector: small integers (exact, often degenerate), unit-ish or spread magnitudes.
glm::dvec3 Vector(FuzzedDataProvider& in)
{
  switch (in.ConsumeIntegralInRange<int>(0, 2))
  {
    case 0:
      return glm::dvec3(in.ConsumeIntegralInRange<int>(-4, 4),
        in.ConsumeIntegralInRange<int>(-4, 4), in.ConsumeIntegralInRange<int>(-4, 4));
    case 1:
      return glm::dvec3(in.ConsumeFloatingPointInRange<double>(-1, 1),
        in.ConsumeFloatingPointInRange<double>(-1, 1),
        in.ConsumeFloatingPointInRange<double>(-1, 1));
    default:
      return glm::dvec3(Magnitude(in), Magnitude(in), Magnitude(in));
  }
}

double Coefficient(FuzzedDataProvider& in)
{
  return in.ConsumeBool() ? in.ConsumeFloatingPointInRange<double>(0.0, 1.0)
                          : std::fabs(Magnitude(in));
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  extreme::Case c;
  c.VTK = in.ConsumeBool();
  c.Blinn = !c.VTK && in.ConsumeBool(); // shadeVTK has Phong's specular only
  c.Ka = Coefficient(in), c.Kd = Coefficient(in), c.Ks = Coefficient(in);
  static const double shininess[] = { 0.0, 1e-6, 0.5, 1.0, 2.0, 32.0, 128.0, 1e4, 1e6 };
  c.Shininess = in.ConsumeBool() ? shininess[in.ConsumeIntegralInRange<int>(0, 8)]
                                 : in.ConsumeFloatingPointInRange<double>(0.0, 1e6);
  c.Positional = in.ConsumeBool();
  c.Light = Vector(in);
  if (c.Positional)
  {
    c.Attenuation = glm::dvec3(Coefficient(in), Coefficient(in), Coefficient(in));
  }
  else if (glm::length(c.Light) > 0)
  {
    c.Light = glm::normalize(c.Light); // a directional light's direction is a unit vector
  }
  c.Eye = Vector(in), c.P = Vector(in), c.N = Vector(in);
  const double length = glm::length(c.N);
  // The filters pass unit normals (or zero). Longer ones make the lobe's cosine exceed 1 (up to
  // |R| = 2|N|² + 1 for Phong), and cos^n overflows double as an intermediate while ks·cos^n may
  // still be finite: an overflow, not a rounding question. Kept below 1e250.
  if (length > 0 &&
    (in.ConsumeBool() || (length > 1 && c.Shininess * std::log10(2 * length * length + 1) > 250)))
  {
    c.N = glm::normalize(c.N);
  }

  const phong::Vec3<double> d = extreme::Evaluate<double>(c);
  const phong::Vec3<extreme::LD> ref = extreme::Evaluate<extreme::LD>(c);
  const double rounded =
    static_cast<double>(std::max({ std::fabs(ref.x), std::fabs(ref.y), std::fabs(ref.z) }));
  if (std::isinf(rounded))
  {
    return 0; // the exact value overflows double: nothing finite to compare (the suite's row)
  }
  bool finite = true;
  const double err = extreme::Measured(d, ref, finite);
  const extreme::LD u = std::numeric_limits<double>::epsilon() / 2;
  // A NaN bound is 0·∞ in the error analysis (an infinite condition number, say the eye on
  // the point, times a zero coefficient): ill-posed there, like an infinite bound.
  double bound = static_cast<double>(extreme::Bound(c, u));
  // At least 1e-300, as the suite: results in gradual underflow have absolute errors of a
  // subnormal ulp, which no relative bound covers.
  bound = std::isnan(bound) ? std::numeric_limits<double>::infinity() : std::max(bound, 1e-300);
  if (!finite || err > bound)
  {
    std::fprintf(stderr,
      "FuzzShade mismatch: vtk=%d blinn=%d ka=%.17g kd=%.17g ks=%.17g n=%.17g positional=%d\n"
      "  light=(%.17g,%.17g,%.17g) att=(%.17g,%.17g,%.17g)\n  eye=(%.17g,%.17g,%.17g) "
      "p=(%.17g,%.17g,%.17g) "
      "n=(%.17g,%.17g,%.17g)\n  double=(%.17g,%.17g,%.17g) long double=(%.20Lg,%.20Lg,%.20Lg)\n"
      "  error %.3g, bound %.3g, finite %d\n",
      c.VTK, c.Blinn, c.Ka, c.Kd, c.Ks, c.Shininess, c.Positional, c.Light.x, c.Light.y, c.Light.z,
      c.Attenuation.x, c.Attenuation.y, c.Attenuation.z, c.Eye.x, c.Eye.y, c.Eye.z, c.P.x, c.P.y,
      c.P.z, c.N.x, c.N.y, c.N.z, d.x, d.y, d.z, ref.x, ref.y, ref.z, err, bound, finite);
    std::abort();
  }
  return 0;
}
