// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongBlockLights.h"

#include <map>

namespace phong
{
namespace pass
{
bool BlockLights::Build(const std::vector<raster::ShadingCone>& cones,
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
      this->Lights.push_back(std::move(kept));
    }
    this->SceneOf[k] = found->second;
  }
  this->Scenes.assign(this->Lights.size(), scene);
  for (std::size_t s = 0; s < this->Scenes.size(); ++s)
  {
    this->Scenes[s].Lights = this->Lights[s].data();
    this->Scenes[s].NumberOfLights = this->Lights[s].size();
  }
  return true;
}
} // namespace pass
} // namespace phong
