// SPDX-License-Identifier: BSD-3-Clause
// A wavy terrain (an elevation-warped plane, as ParaView users make them) and four lights, two
// of them from below: the light-culling scene of TestPassPrecision and BenchRender. Its blocks
// of 64 consecutive triangles are patches, unlike vtkSphereSource's pole-to-pole meridians.
#pragma once

#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <cmath>

namespace terrain
{
/// z = 0.25·sin(4x)·cos(3y) over [−1, 1]², res × res quads as triangles; with its analytic
/// (unnormalised) point normals or none.
inline vtkSmartPointer<vtkPolyData> Terrain(int res, bool normals)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(res, res);
  plane->SetOrigin(-1, -1, 0);
  plane->SetPoint1(1, -1, 0);
  plane->SetPoint2(-1, 1, 0);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  vtkSmartPointer<vtkPolyData> pd = triangles->GetOutput();
  vtkNew<vtkFloatArray> n;
  n->SetNumberOfComponents(3);
  n->SetNumberOfTuples(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    const double a = 0.25, z = a * std::sin(4 * p[0]) * std::cos(3 * p[1]);
    pd->GetPoints()->SetPoint(i, p[0], p[1], z);
    n->SetTuple3(i, -4 * a * std::cos(4 * p[0]) * std::cos(3 * p[1]),
      3 * a * std::sin(4 * p[0]) * std::sin(3 * p[1]), 1);
  }
  pd->GetPointData()->SetNormals(normals ? n.Get() : nullptr);
  return pd;
}

/// Directional from above and from below, positional below, a narrow spot aside.
inline void AddLights(vtkRenderer* renderer)
{
  const double positions[4][3] = { { 2, 1, 3 }, { 0.3, 0.2, -3 }, { 0, 0, -1 }, { 3, 0, 1 } };
  for (int i = 0; i < 4; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(positions[i][0], positions[i][1], positions[i][2]);
    light->SetFocalPoint(i == 3 ? 3 : 0, i == 3 ? 2 : 0, 0);
    light->SetPositional(i >= 2);
    light->SetConeAngle(i == 3 ? 15 : 180);
    light->SetDiffuseColor(1, 0.9 - 0.2 * i, 0.7 + 0.1 * i);
    renderer->AddLight(light);
  }
}
} // namespace terrain
