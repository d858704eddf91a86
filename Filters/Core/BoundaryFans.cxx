// SPDX-License-Identifier: BSD-3-Clause
#include "BoundaryFans.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace phong
{
namespace
{
/// Union-find with path halving; the smaller index becomes the root (deterministic).
struct Groups
{
  std::vector<std::size_t> Parent;
  explicit Groups(std::size_t n)
    : Parent(n)
  {
    std::iota(Parent.begin(), Parent.end(), std::size_t(0));
  }
  std::size_t root(std::size_t i)
  {
    while (Parent[i] != i)
    {
      Parent[i] = Parent[Parent[i]];
      i = Parent[i];
    }
    return i;
  }
  void join(std::size_t a, std::size_t b)
  {
    a = root(a);
    b = root(b);
    if (a != b)
    {
      Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

double dot3(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
} // namespace

std::vector<long long> positionKeys(const double* xyz, std::size_t n, double relativeTolerance)
{
  double lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = i ? std::min(lo[c], xyz[3 * i + c]) : xyz[c];
      hi[c] = i ? std::max(hi[c], xyz[3 * i + c]) : xyz[c];
    }
  }
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  const double h = relativeTolerance * extent;
  Groups groups(n);
  // Grid cells of size h: positions within h lie in the same or a neighbouring cell.
  using Cell = std::array<long long, 3>;
  auto cellOf = [&](std::size_t i)
  {
    Cell c;
    for (int k = 0; k < 3; ++k)
    {
      c[k] = h > 0.0 ? static_cast<long long>(std::floor((xyz[3 * i + k] - lo[k]) / h)) : 0;
    }
    return c;
  };
  std::map<Cell, std::vector<std::size_t>> grid;
  for (std::size_t i = 0; i < n; ++i)
  {
    grid[cellOf(i)].push_back(i);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const Cell c = cellOf(i);
    for (int d = 0; d < 27; ++d)
    {
      const Cell q = { c[0] + d % 3 - 1, c[1] + d / 3 % 3 - 1, c[2] + d / 9 - 1 };
      const auto it = grid.find(q);
      if (it == grid.end())
      {
        continue;
      }
      for (const std::size_t j : it->second)
      {
        if (j < i && std::abs(xyz[3 * i] - xyz[3 * j]) <= h &&
          std::abs(xyz[3 * i + 1] - xyz[3 * j + 1]) <= h &&
          std::abs(xyz[3 * i + 2] - xyz[3 * j + 2]) <= h)
        {
          groups.join(i, j);
        }
      }
    }
  }
  std::vector<long long> keys(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    keys[i] = static_cast<long long>(groups.root(i));
  }
  return keys;
}

std::vector<double> joinBoundaryFans(
  const std::vector<BoundaryFan>& fans, bool split, double featureAngleDegrees)
{
  const std::size_t n = fans.size();
  Groups groups(n);
  if (!split)
  {
    std::unordered_map<long long, std::size_t> first;
    for (std::size_t i = 0; i < n; ++i)
    {
      groups.join(first.emplace(fans[i].Point, i).first->second, i);
    }
  }
  else
  {
    // Open ends by edge (point, neighbour): an edge inside the serial mesh has two faces, so
    // exactly two ends; more (a non-manifold edge) or fewer (a real boundary) stay cut.
    std::map<std::pair<long long, long long>, std::vector<std::pair<std::size_t, int>>> ends;
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int e = 0; e < 2; ++e)
      {
        if (fans[i].Neighbour[e] >= 0)
        {
          ends[{ fans[i].Point, fans[i].Neighbour[e] }].emplace_back(i, e);
        }
      }
    }
    // The same expression as the serial walk (MeshNormals.cxx), so the same decision.
    const double cosFeature = std::cos(featureAngleDegrees * M_PI / 180.0);
    for (const auto& edge : ends)
    {
      const auto& v = edge.second;
      if (v.size() == 2 &&
        !(dot3(fans[v[0].first].EndNormal + 3 * v[0].second,
            fans[v[1].first].EndNormal + 3 * v[1].second) < cosFeature))
      {
        groups.join(v[0].first, v[1].first);
      }
    }
  }
  std::vector<double> total(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t r = groups.root(i);
    for (int c = 0; c < 3; ++c)
    {
      total[3 * r + c] += fans[i].Sum[c];
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t r = groups.root(i);
    for (int c = 0; c < 3; ++c)
    {
      total[3 * i + c] = total[3 * r + c];
    }
  }
  return total;
}

} // namespace phong
