// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongFrameLights.h
 * \brief The software pass's lights of one frame: vtkRenderer's switched-on lights as the
 *        point equation's scene, and the shaped ones (vtkPhongPassLightShapes.h) beside it.
 *
 * Private to PhongShading::Rendering (not installed). Positions are relative to the frame's
 * origin (the eye), taken in double before float: a light 1e9 away or a scene 1e8 from the world
 * origin keep float's relative precision.
 */
#ifndef vtkPhongFrameLights_h
#define vtkPhongFrameLights_h

#include "vtkPhongPassLightShapes.h"
#include "vtkPhongSoftwareRenderer.h"

#include <glm/vec3.hpp>

#include <vector>

class vtkRenderer;

namespace phong
{
namespace pass
{
struct FrameLights
{
  std::vector<phong::Light<float>> Points; ///< the scene's lights (and unusable shapes' lights)
  ShapeLights Shapes;                      ///< the usable shaped lights, not in the scene
  bool MayOverflow = false; ///< a light's values can overflow float's products (NaN pixels)

  /// The frame's scene: its point lights (Points), eye and model; the shaped lights into Shapes.
  phong::Scene<float> Gather(vtkRenderer* renderer, const glm::dvec3& origin,
    const vtkPhongSoftwareRenderer::Settings& settings);
};

/// Values whose float products can overflow to ∞ (and ∞·0 give NaN): beyond ~1e12, the cube
/// root of float's range. Only then are the frame's pixels checked for NaN.
bool Overflows(const phong::Light<double>& l);
bool Overflows(const phong::Material<float>& m);
} // namespace pass
} // namespace phong

#endif
