// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file LightReach.h
 * \brief Lights that add exactly nothing to a region, decided before any per-element work (no VTK).
 *
 * Both equations of PhongLighting.h skip a light at a point where its attenuation is 0, and a
 * light of colour 0 adds +0 to sums of non-negative terms: leaving such a light out of a scene
 * changes no bit of the result.
 * - a black light (Color = colour × intensity = 0) adds 0 everywhere;
 * - a spot light (positional, ConeAngle < 90) whose cone misses a sphere has spotFactor() = 0,
 *   hence att = 0, at every point of it. The test is conservative: the sphere is grown by the
 *   rounding of the positions, and the angle and the cosine keep margins far above double
 *   rounding; the attenuation plays no part.
 * The software pass has its own, float and block-based, version (Rendering/Core/LightCulling).
 */
#pragma once

#include "PhongLighting.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace phong
{

/// Whether the light's colour is zero: it adds nothing anywhere.
template <typename T>
inline bool isDark(const Light<T>& light)
{
  return light.Color == Vec3<T>(0);
}

/// Whether the light is a spot light whose cone reaches no point within `radius` of `centre`.
template <typename T>
inline bool spotMissesSphere(const Light<T>& light, const Vec3<T>& centre, T radius)
{
  if (!light.Positional || !(light.ConeAngle < T(90)))
  {
    return false; // no cone
  }
  using std::asin, std::atan2, std::cos;
  // The points' rounding (≈ an ulp of the coordinates) moves them by far less than this.
  const T grown = radius + T(1e-12) * (glm::length(centre) + glm::length(light.Position) + radius);
  const Vec3<T> w = centre - light.Position;
  const T d = glm::length(w);
  if (!(d > grown) || !std::isfinite(d) || !std::isfinite(grown))
  {
    return false; // the light is in (or next to) the sphere
  }
  const T fromAxis =
    atan2(glm::length(glm::cross(w, light.Direction)), glm::dot(w, light.Direction));
  const T closest = std::max(T(0), fromAxis - asin(grown / d) - T(1e-9));
  // spotFactor() lights where (p − L)/|p − L| · Direction ≥ cos(ConeAngle): the largest value of
  // the left side over the sphere is |Direction|·cos(closest).
  const T cosCone = cos(light.ConeAngle * T(3.14159265358979323846264338327950288L) / T(180));
  return glm::length(light.Direction) * cos(closest) < cosCone - T(1e-9);
}

/// spotMissesSphere() for the bounding sphere of the box [lo, hi].
template <typename T>
inline bool spotMissesBox(const Light<T>& light, const Vec3<T>& lo, const Vec3<T>& hi)
{
  return spotMissesSphere(light, T(0.5) * (lo + hi), T(0.5) * glm::length(hi - lo));
}

} // namespace phong
