// SPDX-License-Identifier: BSD-3-Clause
// Extreme cases of the equation (Filters/Core/PhongLighting.h): the double evaluation against
// long double on the same inputs, each within its bound from conditioning (ExtremeBound.h,
// shared with the core fuzzer; ExtremeTable.h writes the table).
#include "ExtremeBound.h"
#include "ExtremeTable.h"
#include "PhongLighting.h"

#include <algorithm>
#include <limits>

namespace
{
using LD = long double;

using extreme::Bound;
using extreme::Case;
using extreme::Evaluate;

std::vector<Case> Cases()
{
  std::vector<Case> cases;
  const double a = 0.5; // light at 0.5 rad from the normal; R at −0.5 rad
  const glm::dvec3 L(std::sin(a), 0, std::cos(a)), R(-std::sin(a), 0, std::cos(a));
  auto towardsR = [&](double theta)
  { return 5.0 * glm::dvec3(-std::sin(a + theta), 0, std::cos(a + theta)); };
  for (bool vtk : { false, true })
  {
    for (double n : { 0.0, 1e-6, 1.0, 128.0, 1e4, 1e6 })
    {
      Case c;
      c.Name = "shininess " + extreme::Number(n) + ", R·V = cos 1e-3" + (vtk ? " (VTK)" : "");
      c.VTK = vtk, c.Shininess = n, c.Light = L, c.Eye = towardsR(1e-3);
      cases.push_back(c);
    }
    for (double e : { 1e-12, -1e-12 })
    {
      Case c;
      c.Name = "grazing N·L = " + extreme::Number(e) + (vtk ? " (VTK)" : "");
      c.VTK = vtk, c.Light = glm::dvec3(1.0, 0.0, e), c.Eye = towardsR(0.1);
      cases.push_back(c);
      c.Name = "grazing R·V = " + extreme::Number(e) + (vtk ? " (VTK)" : "");
      c.Light = L, c.Eye = 5.0 * (glm::dvec3(std::cos(a), 0, std::sin(a)) + e * R);
      for (double n : { 1.0, 1e-6 })
      {
        c.Shininess = n;
        cases.push_back(c);
        c.Name += ", n = 1e-6";
      }
    }
  }
  for (double n : { 32.0, 0.0 })
  {
    Case c; // Blinn's half vector L + V = 0
    c.Name = "L = −V, Blinn, n = " + extreme::Number(n);
    c.Blinn = true, c.Shininess = n, c.Positional = true, c.Light = 2.0 * L, c.Eye = -2.0 * L;
    cases.push_back(c);
  }
  for (double len : { 1e3, 1e-3, 0.0 })
  {
    Case c;
    c.Name = len ? "normal of length " + extreme::Number(len) : "zero normal";
    c.N = glm::dvec3(0.0, 0.0, len), c.Light = L, c.Eye = towardsR(0.05);
    cases.push_back(c);
  }
  const glm::dvec3 dir = glm::normalize(glm::dvec3(0.3, 0.4, 0.8));
  for (double d : { 0.0, 1e-9, 1e9 })
  {
    for (const glm::dvec3& att : { glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1) })
    {
      Case c;
      c.Name = "light at distance " + extreme::Number(d) + (att.z ? ", 1/d²" : ", att 1");
      c.Positional = true, c.Light = glm::dvec3(0.25, -0.5, 0.125) + d * dir, c.Attenuation = att;
      c.P = glm::dvec3(0.25, -0.5, 0.125), c.Eye = glm::dvec3(0.0, 0.0, 3.0);
      cases.push_back(c);
    }
  }
  Case over; // 1/a0 = 1e310 overflows double: the exact intensity is not representable
  over.Name = "attenuation overflow, a0 = 1e-310";
  over.Positional = true, over.Light = glm::dvec3(0.0, 0.0, 1.0),
  over.Attenuation = glm::dvec3(1e-310, 0, 0);
  cases.push_back(over);
  Case under = over; // d² = 1e400 overflows, so 1/d² underflows to 0
  under.Name = "attenuation underflow, 1/d² at d = 1e200";
  under.Light = glm::dvec3(0.0, 0.0, 1e200), under.Attenuation = glm::dvec3(0, 0, 1);
  cases.push_back(under);
  return cases;
}
} // namespace

TEST(ExtremeCore, DoubleAgainstLongDoubleWithinConditioningBounds)
{
  ASSERT_GT(std::numeric_limits<LD>::digits, std::numeric_limits<double>::digits);
  const LD u = std::numeric_limits<double>::epsilon() / 2;
  for (const Case& c : Cases())
  {
    const phong::Vec3<double> d = Evaluate<double>(c);
    const phong::Vec3<LD> ref = Evaluate<LD>(c);
    bool finite = true;
    const double err = extreme::Measured(d, ref, finite);
    const double bound = static_cast<double>(Bound(c, u));
    const bool overflow = std::isinf(static_cast<double>(ref.x));
    extreme::Check("core, double vs long double", c.Name, std::max(bound, 1e-300), err, finite,
      overflow ? "exact value overflows double: +∞ is the correctly rounded answer" : "",
      !overflow);
  }
}
