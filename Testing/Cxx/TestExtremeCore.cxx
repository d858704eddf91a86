// Extreme cases of the equation (Filters/Core/PhongLighting.h): the double evaluation against
// long double on the same inputs, each within its bound from conditioning (ExtremeTable.h).
#include "ExtremeTable.h"
#include "PhongLighting.h"

#include <algorithm>
#include <limits>

namespace
{
using LD = long double;

/// One point, one light: the inputs as doubles (so both precisions see the same numbers).
struct Case
{
  std::string Name;
  bool VTK = false, Blinn = false;
  double Ka = 0.1, Kd = 0.7, Ks = 0.5, Shininess = 32;
  bool Positional = false;
  glm::dvec3 Light{ 0.0, 0.0, 1.0 }; ///< positional: position; else the direction towards the light
  glm::dvec3 Attenuation{ 1.0, 0.0, 0.0 };
  glm::dvec3 Eye{ 0.0, 0.0, 5.0 }, P{ 0.0 }, N{ 0.0, 0.0, 1.0 };
};

template <typename T>
phong::Vec3<T> Evaluate(const Case& c)
{
  phong::Material<T> m;
  m.Ambient = T(c.Ka), m.Diffuse = T(c.Kd), m.Specular = T(c.Ks), m.SpecularPower = T(c.Shininess);
  phong::Light<T> light;
  light.Positional = c.Positional;
  light.Position = phong::Vec3<T>(c.Light);
  light.Direction = -phong::Vec3<T>(c.Light); // directional: shines along −(towards the light)
  light.Attenuation = phong::Vec3<T>(c.Attenuation);
  phong::Scene<T> s;
  s.Lights = &light;
  s.NumberOfLights = 1;
  s.Eye.Position = phong::Vec3<T>(c.Eye);
  s.Model = c.Blinn ? phong::SpecularModel::BlinnPhong : phong::SpecularModel::Phong;
  return phong::evaluate(c.VTK, m, s, phong::Vec3<T>(c.P), phong::Vec3<T>(c.N));
}

/// First-order bound on the evaluation error in precision u, relative to max(1, |I|): each
/// rounded quantity's error times the condition of what follows (C: a count of roundings).
LD Bound(const Case& c, LD u)
{
  using V = phong::Vec3<LD>;
  const LD C = 16;
  const V p(c.P), n(c.N), eye(c.Eye), lightPos(c.Light);
  V l;
  LD att = 1, g = 1; // g: relative error growth of the light direction (cancellation in Lp − P)
  if (c.Positional)
  {
    const V toLight = lightPos - p;
    const LD d = glm::length(toLight);
    if (!(d > 0))
    {
      return C * u; // no contribution: the ambient term only
    }
    l = toLight / d;
    const LD denom = c.Attenuation.x + c.Attenuation.y * d + c.Attenuation.z * d * d;
    att = denom > 0 ? 1 / denom : 0;
    g = 1 + (glm::length(lightPos) + glm::length(p)) / d;
  }
  else
  {
    l = phong::safeNormalize(lightPos);
  }
  const V toEye = eye - p;
  const LD gv = 1 + (glm::length(eye) + glm::length(p)) / std::max(glm::length(toEye), LD(1e-300));
  const V v = phong::safeNormalize(toEye);
  const LD nn = glm::length(n), NoL = glm::dot(n, l);
  LD cosine, dCos; // the lobe's cosine and its absolute error
  if (c.Blinn)
  {
    const LD h = glm::length(l + v);
    cosine = h > 0 ? glm::dot(n, (l + v) / h) : 0;
    dCos = h > 0 ? C * u * nn * (g + gv) / h : std::numeric_limits<LD>::infinity();
  }
  else
  {
    cosine = glm::dot(2 * NoL * n - l, v);
    dCos = C * u * (nn * nn * (2 * g + 1) + gv);
  }
  const LD floor = c.VTK ? LD(1e-5) : LD(0);
  const LD ce = std::max(cosine, floor), nExp = c.Shininess;
  const LD lobe = ce > 0 || nExp > 0 ? std::pow(ce, nExp) : 1;
  LD dLobe = nExp == 0 ? 0 : nExp * std::pow(std::max(ce, dCos), nExp - 1) * dCos;
  if (std::fabs(cosine - floor) < dCos) // max(·) could flip: the whole lobe is uncertain
  {
    dLobe = std::max(dLobe, std::pow(std::max(std::fabs(cosine), dCos), nExp));
  }
  const LD dNoL = C * u * nn * g;
  const LD lit = att * (c.Kd * std::max(NoL, LD(0)) + c.Ks * lobe);
  LD err = C * u * (c.Ka + lit) + att * (c.Kd * dNoL + c.Ks * dLobe) + lit * C * u * g;
  if (std::fabs(NoL) < dNoL) // the lit/unlit gate could flip
  {
    err += att * c.Ks * lobe;
  }
  const LD I = c.Ka + lit;
  return err / std::max(LD(1), I);
}

std::vector<Case> Cases()
{
  std::vector<Case> cases;
  const double a = 0.5; // light at 0.5 rad from the normal; R at −0.5 rad
  const glm::dvec3 L(std::sin(a), 0, std::cos(a)), R(-std::sin(a), 0, std::cos(a));
  auto towardsR = [&](double theta) { return 5.0 * glm::dvec3(-std::sin(a + theta), 0, std::cos(a + theta)); };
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
  over.Positional = true, over.Light = glm::dvec3(0.0, 0.0, 1.0), over.Attenuation = glm::dvec3(1e-310, 0, 0);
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
    double err = 0;
    bool finite = true;
    const LD scale = std::max(LD(1), std::max({ std::fabs(ref.x), std::fabs(ref.y), std::fabs(ref.z) }));
    for (int k = 0; k < 3; ++k)
    {
      finite = finite && std::isfinite(d[k]);
      const double rounded = static_cast<double>(ref[k]); // the correctly rounded double answer
      const double diff = (std::isinf(rounded) && rounded == d[k]) ? 0.0 : double(std::fabs(LD(d[k]) - LD(rounded)) / scale);
      err = std::max(err, std::isnan(diff) ? std::numeric_limits<double>::infinity() : diff);
    }
    const double bound = static_cast<double>(Bound(c, u));
    const bool overflow = std::isinf(static_cast<double>(ref.x));
    extreme::Check("core, double vs long double", c.Name, std::max(bound, 1e-300), err, finite,
      overflow ? "exact value overflows double: +∞ is the correctly rounded answer" : "", !overflow);
  }
}
