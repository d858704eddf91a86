// SPDX-License-Identifier: BSD-3-Clause
// The mesh edges the Mach-band figures sample, in window coordinates, and the test of which
// triangle a pixel shows (a ray against the triangle, checked against the drawn depth).
#pragma once

#include "AnalyticTruth.h"
#include "ImageMetrics.h"

#include <functional>
#include <vector>

class vtkPolyData;

namespace phong
{
namespace report
{

struct EdgeSet
{
  std::vector<ScreenEdge> Edges;
  ShowsTriangle Shows;
};

/// Interior edges of `mesh`'s triangles whose two triangles face the eye and are big enough on
/// screen for the one-sided samples (the opposite corners at least 5 px from the edge line, the
/// edge at least 6 px long). `project` maps world to window (x, y, depth); `depth` is the drawn
/// window depth (row 0 at the bottom) that decides occlusion.
EdgeSet BuildEdges(vtkPolyData* mesh, const truth::Camera& camera,
  const std::function<void(const double*, double*)>& project, std::vector<float> depth);

} // namespace report
} // namespace phong
