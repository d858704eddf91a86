// SPDX-License-Identifier: BSD-3-Clause
// The one-point, one-light extreme case and its error bound from conditioning: shared by the
// extreme-case suite (TestExtremeCore.cxx) and the core fuzzer (Testing/Fuzz/FuzzShade.cxx).
// No gtest, no VTK; header-only.
#pragma once

#include "PhongLighting.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace extreme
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
inline phong::Vec3<T> Evaluate(const Case& c)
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
inline LD Bound(const Case& c, LD u)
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
    // As Evaluate() passes it: a unit vector rounded to double, not renormalised. Where the
    // problem is ill-conditioned (L + V ≈ 0), the last ulp of L decides the sign of N·H.
    l = lightPos;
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
    // The computed cosine lies within cosine ± dCos, so the lobe between its floor and
    // (|cosine| + dCos)^n: no two results differ by more than that.
    dLobe = std::max(dLobe, std::pow(std::fabs(cosine) + dCos, nExp));
  }
  const LD dNoL = C * u * nn * g;
  const LD lit = att * (c.Kd * std::max(NoL, LD(0)) + c.Ks * lobe);
  LD err = C * u * (c.Ka + lit) + att * (c.Kd * dNoL + c.Ks * dLobe) + lit * C * u * g;
  if (std::fabs(NoL) < dNoL) // the lit/unlit gate could flip
  {
    err += att * c.Ks * lobe;
  }
  // Relative to max(1, |I|) of the answer itself, as Measured() is, so the scale is the
  // smallest answer the roundings above allow: unlit (or where the N·L gate could flip) the
  // ambient term alone, whatever lit would have been; where the lobe's max(·) could flip (an
  // ill-conditioned cosine: Blinn's L + V near 0, say) the lobe at its floor, 0 for the
  // textbook max(c, 0)^n with n > 0, however large the lobe of the exact cosine is.
  const LD lobeMin = nExp == 0 ? LD(1) : (floor > 0 ? std::pow(floor, nExp) : LD(0));
  const LD lobeLow = std::max(lobe - dLobe, lobeMin);
  const LD litLow =
    NoL > dNoL ? att * (c.Kd * (NoL - dNoL) + c.Ks * lobeLow) * (1 - C * u * g) : LD(0);
  const LD I = c.Ka + std::max(litLow, LD(0));
  return err / std::max(LD(1), I);
}

/// The measured error of the double result d against the long double ref: against the
/// correctly rounded double answer, relative to max(1, |I|) (∞ for NaN); finite: d has no
/// NaN/Inf.
inline double Measured(const phong::Vec3<double>& d, const phong::Vec3<LD>& ref, bool& finite)
{
  double err = 0;
  finite = true;
  const LD scale =
    std::max(LD(1), std::max({ std::fabs(ref.x), std::fabs(ref.y), std::fabs(ref.z) }));
  for (int k = 0; k < 3; ++k)
  {
    finite = finite && std::isfinite(d[k]);
    const double rounded = static_cast<double>(ref[k]); // the correctly rounded double answer
    const double diff = (std::isinf(rounded) && rounded == d[k])
      ? 0.0
      : double(std::fabs(LD(d[k]) - LD(rounded)) / scale);
    err = std::max(err, std::isnan(diff) ? std::numeric_limits<double>::infinity() : diff);
  }
  return err;
}
} // namespace extreme
