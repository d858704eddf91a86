// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongLightSelection.h"

#include "LightReach.h"
#include "vtkPhongScene.h"

#include "vtkLight.h"
#include "vtkLightCollection.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <limits>

void vtkPhongLightSelection::Collect(
  vtkLightCollection* lights, vtkLight* defaultHeadlight, vtkCamera* camera)
{
  std::vector<vtkLight*> on;
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      on.push_back(light);
    }
  }
  if (lights->GetNumberOfItems() == 0)
  {
    on.push_back(defaultHeadlight);
  }
  this->On.clear();
  for (vtkLight* light : on)
  {
    this->On.push_back(vtkPhongScene::ConvertLight(light, camera));
  }
  this->HeadlightOnly = vtkPhongScene::IsHeadlightOnly(on.data(), static_cast<int>(on.size()));
}

vtkPhongLightSelection::Lights vtkPhongLightSelection::Reaching(
  const Lights& from, const double* bounds)
{
  Lights kept;
  for (const phong::Light<double>& light : from)
  {
    const bool spot = light.Shape.Kind == phong::LightShapeKind::Point; // shapes have no cone
    const bool misses = phong::isDark(light) ||
      (bounds && spot &&
        phong::spotMissesBox(light, phong::Vec3<double>(bounds[0], bounds[2], bounds[4]),
          phong::Vec3<double>(bounds[1], bounds[3], bounds[5])));
    if (!misses)
    {
      kept.push_back(light);
    }
  }
  return kept;
}

bool vtkPhongLightSelection::HasSpot(const Lights& lights)
{
  return std::any_of(lights.begin(), lights.end(),
    [](const phong::Light<double>& l)
    { return l.Positional && l.ConeAngle < 90.0 && l.Shape.Kind == phong::LightShapeKind::Point; });
}

void vtkPhongLightSelection::ComputeBounds(
  const double* positions, vtkIdType begin, vtkIdType end, double bounds[6])
{
  using Box = std::array<double, 6>;
  constexpr double big = std::numeric_limits<double>::max();
  const Box empty = { big, -big, big, -big, big, -big };
  const Box box = tbb::parallel_reduce(
    tbb::blocked_range<vtkIdType>(begin, end, 4096), empty,
    [&](const tbb::blocked_range<vtkIdType>& r, Box b)
    {
      for (vtkIdType i = r.begin(); i != r.end(); ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          b[2 * c] = std::min(b[2 * c], positions[3 * i + c]);
          b[2 * c + 1] = std::max(b[2 * c + 1], positions[3 * i + c]);
        }
      }
      return b;
    },
    [](Box a, const Box& b)
    {
      for (int c = 0; c < 3; ++c)
      {
        a[2 * c] = std::min(a[2 * c], b[2 * c]);
        a[2 * c + 1] = std::max(a[2 * c + 1], b[2 * c + 1]);
      }
      return a;
    });
  std::copy(box.begin(), box.end(), bounds);
}
