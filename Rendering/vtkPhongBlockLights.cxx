// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongBlockLights.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bitset>
#include <cmath>
#include <map>

namespace phong
{
namespace pass
{
namespace
{
constexpr double HalfPi = 1.57079632679489661923, Pi = 2 * HalfPi;

/// Bounds of a 3×3 map's singular values: those of mᵀm lie within ‖mᵀm − s²I‖_F of its mean
/// eigenvalue s² (Weyl), exactly s² for a rotation times a uniform scale.
struct Singular
{
  double Max = 0, Min = 0;
};
Singular SingularRange(const glm::dmat3& m)
{
  const glm::dmat3 g = glm::transpose(m) * m;
  const double mean = (g[0][0] + g[1][1] + g[2][2]) / 3;
  double spread = 0;
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      const double e = g[c][r] - (c == r ? mean : 0.0);
      spread += e * e;
    }
  }
  spread = std::sqrt(spread);
  return { std::sqrt(std::min(mean + spread, 3 * mean)), std::sqrt(std::max(mean - spread, 0.0)) };
}

/// The half-angle about M·a of the normals M·n (normalised) for unit n within θ of a, κ = σmax/σmin
/// of M: n = cos θ a + sin θ b puts M·n within σmax sin θ of the line of M·a and |M·n| ≥ σmin, so
/// sin φ ≤ κ sin θ; M·n·M·a ≥ σmin² cos θ − σmax² sin θ > 0 while tan θ < 1/κ² keeps φ acute.
/// A margin covers float's rounding of the normals; π: not bounded.
double MappedHalfAngle(double theta, double kappa)
{
  if (!(theta < HalfPi) || !(kappa * kappa * std::tan(theta) < 1))
  {
    return Pi;
  }
  return std::asin(std::min(1.0, kappa * std::sin(theta))) + 1e-3;
}

std::uint32_t LowBits(std::size_t n)
{
  return n >= 32 ? ~std::uint32_t(0) : (std::uint32_t(1) << n) - 1;
}
} // namespace

bool BlockLights::Build(const std::vector<raster::ShadingCone>& cones,
  const ActorLighting& lighting, const glm::mat4& toLighting, const glm::mat3& normalMatrix,
  const std::uint8_t* skip, bool cull, bool backFaces)
{
  const phong::Scene<float>& scene = *lighting.Scene;
  const ShapeLights* shapes = lighting.Shapes;
  this->Paths.clear();
  if (!shapes || shapes->Empty())
  {
    return cull && this->BuildPoints(cones, scene, toLighting, lighting.TwoSided, skip);
  }
  // The point lights, then the shaped ones: bit np + i of a mask is shaped light i.
  const std::size_t np = scene.NumberOfLights,
                    ns = std::min(shapes->Size(), ShapeLights::MaxPerBlock);
  std::vector<phong::Light<float>> all(scene.Lights, scene.Lights + np);
  for (const ShapedLight& s : shapes->Lights())
  {
    all.push_back(s.Culling);
  }
  raster::LightCullingInput in;
  in.Lights = all.data();
  in.NumberOfLights = all.size();
  in.ToLighting = glm::dmat4(toLighting);
  in.TwoSided = lighting.TwoSided;
  if (!(cull && raster::cullLights(cones, in, skip, this->Masks)))
  {
    this->Masks.assign(2 * cones.size(), 0);
  }
  this->DecideShapes(cones, lighting, toLighting, normalMatrix, skip, backFaces);
  // Distinct keys → scenes, in order of first use (deterministic).
  std::map<std::array<std::uint32_t, 4>, std::uint16_t> index;
  this->SceneOf.resize(this->Keys.size());
  this->Lights.clear();
  this->Culled.clear();
  for (std::size_t k = 0; k < this->Keys.size(); ++k)
  {
    const std::array<std::uint32_t, 4>& key = this->Keys[k];
    auto found = index.find(key);
    if (found == index.end())
    {
      if (index.size() == 0xFFFF)
      {
        this->Paths.clear();
        return false; // (far beyond what 32 lights per block side give in practice)
      }
      found = index.emplace(key, static_cast<std::uint16_t>(this->Lights.size())).first;
      std::vector<phong::Light<float>> kept;
      for (std::size_t i = 0; i < np; ++i)
      {
        if (i >= 32 || !(key[0] >> i & 1u))
        {
          kept.push_back(scene.Lights[i]);
        }
      }
      ShapePaths paths;
      paths.Exact = key[1];
      paths.Folded = key[2];
      paths.Decide = key[3];
      paths.Count();
      const std::size_t keptPoints = kept.size();
      for (std::size_t i = 0; i < ns; ++i)
      {
        if (paths.Folded >> i & 1u)
        {
          kept.push_back(shapes->Lights()[i].AsPoint);
        }
      }
      const std::size_t reaching = std::bitset<32>(key[1] | key[2] | key[3]).count();
      this->Culled.push_back(static_cast<std::uint32_t>(np - keptPoints + ns - reaching));
      this->Paths.push_back(paths);
      this->Lights.push_back(std::move(kept));
    }
    this->SceneOf[k] = found->second;
  }
  this->PointScenesAtLights(scene);
  return true;
}

/// Per block side, its key: the point lights left out, and each shaped light's path over the
/// block's ball (the cone's sphere in the lighting frame, widened for float's rounding of the
/// fragments' points) and normal cone (mapped by the normal matrix, MappedHalfAngle()).
void BlockLights::DecideShapes(const std::vector<raster::ShadingCone>& cones,
  const ActorLighting& lighting, const glm::mat4& toLighting, const glm::mat3& normalMatrix,
  const std::uint8_t* skip, bool backFaces)
{
  const ShapeLights& shapes = *lighting.Shapes;
  const std::size_t np = lighting.Scene->NumberOfLights;
  const std::size_t ns = std::min(shapes.Size(), ShapeLights::MaxPerBlock);
  const glm::dmat4 toL(toLighting);
  const glm::dmat3 normals(normalMatrix);
  const double stretch = SingularRange(glm::dmat3(toL)).Max;
  const Singular n = SingularRange(normals);
  const double kappa = n.Min > 0 ? n.Max / n.Min : HUGE_VAL;
  const ShapeWeights weights[2] = { WeightsOf(lighting.Front, lighting.ScalarColors),
    WeightsOf(lighting.Back, lighting.ScalarColors) };
  const std::uint32_t pointBits = LowBits(np), none = LowBits(ns);
  this->Keys.resize(this->Masks.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cones.size(), 16),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t b = r.begin(); b != r.end(); ++b)
      {
        std::uint32_t culled[2] = { none, backFaces ? 0u : none };
        if (skip && skip[b])
        {
          culled[1] = culled[0] = none; // not drawn: nothing decided
        }
        else if (np < 32)
        {
          culled[0] = this->Masks[2 * b] >> np;
          culled[1] = backFaces ? this->Masks[2 * b + 1] >> np : none;
        }
        else
        {
          culled[0] = 0;
        }
        const raster::ShadingCone& c = cones[b];
        ShapeRegion region[2];
        region[0].Centre = glm::dvec3(toL * glm::dvec4(c.Center, 1.0));
        const double radius = c.Radius * stretch;
        region[0].Radius = radius + 1e-6 * (glm::length(region[0].Centre) + radius);
        const glm::dvec3 axis = normals * c.Axis;
        const double half = MappedHalfAngle(c.HalfAngle, kappa);
        region[0].Bounded = half < Pi && glm::length(axis) > 0;
        region[0].Axis = region[0].Bounded ? glm::normalize(axis) : glm::dvec3(0, 0, 1);
        region[0].HalfAngle = half;
        region[1] = region[0];
        region[1].Axis = lighting.TwoSided ? -region[0].Axis : region[0].Axis;
        ShapePaths paths[2];
        shapes.DecideBlock(region, weights, culled, paths);
        for (int side = 0; side < 2; ++side)
        {
          this->Keys[2 * b + std::size_t(side)] = { this->Masks[2 * b + std::size_t(side)] &
              pointBits,
            paths[side].Exact, paths[side].Folded, paths[side].Decide };
        }
      }
    });
}

bool BlockLights::BuildPoints(const std::vector<raster::ShadingCone>& cones,
  const phong::Scene<float>& scene, const glm::mat4& toLighting, bool twoSided,
  const std::uint8_t* skip)
{
  raster::LightCullingInput in;
  in.Lights = scene.Lights;
  in.NumberOfLights = scene.NumberOfLights;
  in.ToLighting = glm::dmat4(toLighting);
  in.TwoSided = twoSided;
  if (!raster::cullLights(cones, in, skip, this->Masks))
  {
    return false;
  }
  // Distinct masks → scenes, in order of first use (deterministic).
  std::map<std::uint32_t, std::uint16_t> index;
  this->SceneOf.resize(this->Masks.size());
  this->Lights.clear();
  this->Culled.clear();
  for (std::size_t k = 0; k < this->Masks.size(); ++k)
  {
    const std::uint32_t mask = this->Masks[k];
    auto found = index.find(mask);
    if (found == index.end())
    {
      if (index.size() == 0xFFFF)
      {
        return false; // (never with ≤ 32 lights in practice: a subset per block side at most)
      }
      found = index.emplace(mask, static_cast<std::uint16_t>(this->Lights.size())).first;
      std::vector<phong::Light<float>> kept;
      for (std::size_t i = 0; i < scene.NumberOfLights; ++i)
      {
        if (i >= 32 || !(mask >> i & 1u))
        {
          kept.push_back(scene.Lights[i]);
        }
      }
      this->Culled.push_back(static_cast<std::uint32_t>(scene.NumberOfLights - kept.size()));
      this->Lights.push_back(std::move(kept));
    }
    this->SceneOf[k] = found->second;
  }
  this->PointScenesAtLights(scene);
  return true;
}

void BlockLights::PointScenesAtLights(const phong::Scene<float>& scene)
{
  this->Scenes.assign(this->Lights.size(), scene);
  for (std::size_t s = 0; s < this->Scenes.size(); ++s)
  {
    this->Scenes[s].Lights = this->Lights[s].data();
    this->Scenes[s].NumberOfLights = this->Lights[s].size();
  }
}

} // namespace pass
} // namespace phong
