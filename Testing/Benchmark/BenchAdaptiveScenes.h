// SPDX-License-Identifier: BSD-3-Clause
// BenchAdaptive's scenes, each a vtkRenderer with its actor, lights and camera (no window): the
// report's scene at a number of segments, a 1M-triangle sphere under the report's lights and
// camera, and a coarse scene of three spheres of a few dozen segments.
#pragma once

#include "vtkSmartPointer.h"

#include <string>

class vtkRenderer;

namespace benchadaptive
{

struct BenchScene
{
  enum Kind
  {
    REPORT,
    SPHERE,
    COARSE
  };
  Kind What = REPORT;
  int Segments = 0; ///< the report scene's level (0 for the others)
  std::string Name; ///< as printed
  vtkSmartPointer<vtkRenderer> Renderer;
};

/// The report's default scene (sphere + torus, key and fill light) at `segments`.
BenchScene MakeReportScene(int segments);

/// A 1000 × 500 sphere (998,000 triangles) under the report's material, lights and camera.
BenchScene MakeMillionTriangleSphere();

/// Three spheres of 24–40 × 12–20 segments and different sizes in one mesh (the face ids the
/// per-face floor reads are per mesh), ks 0.4 and n 24, a directional key and a positional fill.
BenchScene MakeCoarseScene();

} // namespace benchadaptive
