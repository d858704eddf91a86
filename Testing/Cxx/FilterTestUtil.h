// SPDX-License-Identifier: BSD-3-Clause
// Shared by the filter tests: includes, message counting and small scene builders.
#pragma once

#include "PhongLighting.h"
#include "vtkOpenMeshNormals.h"
#include "vtkPhongIntensityFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace filtertest
{
using V = phong::Vec3<double>;

/// Counts error and warning events of one algorithm (and keeps them off the console).
struct Messages
{
  int errors = 0, warnings = 0;
  std::string last;
  vtkNew<vtkCallbackCommand> cb;
  explicit Messages(vtkObject* o)
  {
    cb->SetClientData(this);
    cb->SetCallback(
      [](vtkObject*, unsigned long id, void* self, void* data)
      {
        auto* m = static_cast<Messages*>(self);
        (id == vtkCommand::ErrorEvent ? m->errors : m->warnings)++;
        m->last = data ? static_cast<const char*>(data) : "";
      });
    o->AddObserver(vtkCommand::ErrorEvent, cb);
    o->AddObserver(vtkCommand::WarningEvent, cb);
  }
};

inline vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(1.0);
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  s->Update();
  return s->GetOutput();
}

inline vtkSmartPointer<vtkPolyData> Cube()
{
  vtkNew<vtkCubeSource> c; // 24 points, 6 quads, unit cube at the origin
  c->Update();
  vtkSmartPointer<vtkPolyData> out = c->GetOutput();
  out->GetPointData()->Initialize(); // drop the source's own normals and tcoords
  return out;
}

inline V Tuple(vtkDataArray* a, vtkIdType i)
{
  double t[3];
  a->GetTuple(i, t);
  return { t[0], t[1], t[2] };
}

inline vtkSmartPointer<vtkLight> Directional(const V& towardsLight, double intensity = 1.0)
{
  vtkNew<vtkLight> l;
  l->SetLightTypeToSceneLight();
  l->SetPosition(towardsLight.x, towardsLight.y, towardsLight.z);
  l->SetFocalPoint(0, 0, 0);
  l->SetIntensity(intensity);
  return l;
}

inline double AngleBetween(const V& a, const V& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}
} // namespace filtertest
