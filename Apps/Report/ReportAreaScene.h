// SPDX-License-Identifier: BSD-3-Clause
// The area scene of the report (`phongshade --scene area`, issue 25): the built-in sphere and
// torus under one rectangle light close to both, as a vtkLight carrying its shape
// (vtkPhongLightShape) for the "exact shape" rows, and the same light as its point
// approximation for the "_point" rows.
#pragma once

#include "vtkSmartPointer.h"

#include <string>

class vtkLight;

namespace phong
{
namespace report
{

/// The rectangle light: a 1.0 × 0.6 rectangle (half-edges 0.5 along x and 0.3 across) centred
/// at (0, -1.2, 1.2), above and in front of the gap between the sphere and the torus (1.14 from
/// the sphere's surface, 1.39 from the torus'), facing the origin (its normal (0, 1, -1)/√2, so
/// both objects see it at an emitter cosine of about 0.8); colour (1, 0.95, 0.9) × 2. A
/// positional scene light with attenuation (0, 0, 1) and no cone, which is what VTK's own
/// rendering (blind to shapes) draws: an inverse-square point light at the centre.
vtkSmartPointer<vtkLight> MakeAreaLight();

/// The same light as the shape's point approximation (LightShapeBound.h's shapePointFactors):
/// the inverse-square point light at the centre times the rectangle's emitter cosine
/// max(n_e·(p − c)/|p − c|, 0). VTK's spot model gives exactly that factor with the spot
/// direction n_e, exponent 1 and a cone of 89.999° (a cone of 90° or more is no spot: the cut
/// at cos 89.999° = 1.7e-5 drops contributions below 1.7e-5 of the light's on-axis value), so
/// the filters, the pass and VTK all draw it with their ordinary point-light code.
vtkSmartPointer<vtkLight> MakeAreaPointLight();

/// One paragraph for the report: the light.
std::string DescribeAreaLight();

/// One paragraph for the report: what the NAME and NAME_point rows are, and VTK's.
std::string DescribeAreaRows();

} // namespace report
} // namespace phong
