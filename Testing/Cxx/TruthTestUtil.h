// SPDX-License-Identifier: BSD-3-Clause
// Shared by the analytic-truth tests: long-double types and a tilted torus.
#pragma once

#include "AnalyticTruth.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

namespace truthtest
{
using LD = long double;
using LVec = glm::vec<3, long double, glm::defaultp>;
using LMat = glm::mat<3, 3, long double, glm::defaultp>;

inline LVec L(const glm::dvec3& v)
{
  return LVec(v.x, v.y, v.z);
}

/// A torus tilted about x by `degrees`, then moved by `shift` (as the report's scene places it).
inline phong::truth::Torus tiltedTorus(double R, double r, double degrees, const glm::dvec3& shift)
{
  phong::truth::Torus t;
  t.R = R, t.r = r;
  t.ToWorld = glm::translate(glm::dmat4(1.0), shift) *
    glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::dvec3(1, 0, 0));
  return t;
}
} // namespace truthtest
