// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongBlockLights.h
 * \brief PHONG's per-block light subsets: each block's front and back fragments are lit by
 *        the lights that can reach them (raster::cullLights), with bit-identical results, and
 *        each shaped light by the path its block takes (vtkPhongPassLightShapes.h).
 *
 * Private to PhongShading::Rendering (not installed). One scene per distinct subset, holding
 * copies of the frame's lights in their order, so each fragment's sums are those of the full
 * scene with the skipped lights' (exactly zero) terms left out. With shaped lights a subset is
 * also their paths (ShapePaths): exact, point, or folded into the scene as the sphere's point
 * light (after the point lights), decided over the block's bounding ball and normal cone.
 */
#ifndef vtkPhongBlockLights_h
#define vtkPhongBlockLights_h

#include "LightCulling.h"
#include "vtkPhongPassShading.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <array>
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
  std::vector<std::uint32_t> Culled;       ///< of each scene: the frame's lights it leaves out
  std::vector<ShapePaths> Paths;           ///< of each scene, with shaped lights (else empty)

  /// Decides the subsets for a draw of the cones' blocks (skip: blocks not drawn, may be
  /// null), lit as `lighting` says through `toLighting` (normals: `normalMatrix`); `cull`:
  /// leave out lights that cannot reach a block (CullLights). False (and nothing to use) when
  /// no light can be left out anywhere and there is no shaped light.
  bool Build(const std::vector<raster::ShadingCone>& cones, const ActorLighting& lighting,
    const glm::mat4& toLighting, const glm::mat3& normalMatrix, const std::uint8_t* skip, bool cull,
    bool backFaces);

private:
  /// One scene per distinct subset: the frame's scene pointed at that subset's lights.
  void PointScenesAtLights(const phong::Scene<float>& scene);
  bool BuildPoints(const std::vector<raster::ShadingCone>& cones, const phong::Scene<float>& scene,
    const glm::mat4& toLighting, bool twoSided, const std::uint8_t* skip);
  void DecideShapes(const std::vector<raster::ShadingCone>& cones, const ActorLighting& lighting,
    const glm::mat4& toLighting, const glm::mat3& normalMatrix, const std::uint8_t* skip,
    bool backFaces);

  std::vector<std::uint32_t> Masks;
  std::vector<std::array<std::uint32_t, 4>> Keys;       ///< per block side: point mask, paths
  std::vector<std::vector<phong::Light<float>>> Lights; ///< of each scene
};
} // namespace pass
} // namespace phong

#endif
