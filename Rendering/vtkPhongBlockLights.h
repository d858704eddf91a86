// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongBlockLights.h
 * \brief PHONG's per-block light subsets: each block's front and back fragments are lit by
 *        the lights that can reach them (raster::cullLights), with bit-identical results.
 *
 * Private to PhongShading::Rendering (not installed). One scene per distinct subset, holding
 * copies of the frame's lights in their order, so each fragment's sums are those of the full
 * scene with the skipped lights' (exactly zero) terms left out.
 */
#ifndef vtkPhongBlockLights_h
#define vtkPhongBlockLights_h

#include "LightCulling.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <vector>

namespace phong
{
namespace pass
{
struct BlockLights
{
  std::vector<phong::Scene<float>> Scenes; ///< one per distinct subset
  std::vector<std::uint16_t> SceneOf;      ///< 2 per block: front, back

  /// Decides the subsets for a draw of the cones' blocks (skip: blocks not drawn, may be
  /// null); false (and nothing to use) when no light can be left out anywhere.
  bool Build(const std::vector<raster::ShadingCone>& cones, const phong::Scene<float>& scene,
    const glm::mat4& toLighting, bool twoSided, const std::uint8_t* skip);

private:
  std::vector<std::uint32_t> Masks;
  std::vector<std::vector<phong::Light<float>>> Lights; ///< of each scene
};
} // namespace pass
} // namespace phong

#endif
