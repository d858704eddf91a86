// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongScene
 * @brief   Converts VTK's vtkLight / vtkCamera into the VTK-free core's phong::Light / Viewer.
 *
 * Not a vtkObject: a few static functions shared by vtkPhongIntensityFilter and the software
 * render pass, so that both resolve lights exactly as vtkRenderer does:
 * - Headlight: at the camera position, pointing at the camera's focal point;
 * - CameraLight: Position and FocalPoint in camera coordinates, moved by the camera's
 *   GetCameraLightTransformMatrix();
 * - SceneLight: world coordinates (GetTransformedPosition / GetTransformedFocalPoint).
 * The light's colour is DiffuseColor × Intensity; a positional light with ConeAngle < 90 is a
 * spot light (VTK semantics: hard cone, pow(cos, Exponent) inside). A light's shape
 * (vtkPhongLightShape) comes with it, its axes in world coordinates.
 */
#ifndef vtkPhongScene_h
#define vtkPhongScene_h

#include "PhongLighting.h"             // for phong::Light
#include "phongshadingFiltersModule.h" // for export macro
#include "vtkType.h"                   // for vtkMTimeType

#include <string> // for error text

class vtkCamera;
class vtkLight;
class vtkLightCollection;
class vtkObject;

class PHONGSHADINGFILTERS_EXPORT vtkPhongScene
{
public:
  /// World-space light as the renderer would place it for `camera`. A shaped light (sphere,
  /// rectangle) comes with no cone (ConeAngle 180) and attenuation (0, 0, 1), whatever its
  /// vtkLight says: the shape uses neither (ShapeIgnores), and so no spot culling leaves it out
  /// and the point approximation of a sphere is this point light. A shape that cannot be used
  /// (vtkPhongLightShape::Check) keeps the vtkLight's attenuation and cone.
  static phong::Light<double> ConvertLight(vtkLight* light, vtkCamera* camera);

  /// Eye at the camera position; Direction = towards the viewer (−direction of projection).
  static phong::Viewer<double> ConvertCamera(vtkCamera* camera, bool localViewer);

  /// VTK's "light complexity 1": exactly one switched-on light, a non-positional headlight.
  static bool IsHeadlightOnly(vtkLight* const* lights, int count);

  /// False (with a reason) for parameters the equation cannot use: negative or non-finite
  /// intensity, colour, attenuation, cone exponent; all-zero attenuation of a positional light;
  /// position equal to focal point; a shape (vtkPhongLightShape::Check) that cannot be used.
  static bool Validate(vtkLight* light, std::string& error);

  /// What a shaped light (vtkPhongLightShape) does not use but has set: its attenuation values
  /// when neither vtkLight's default (1, 0, 0) nor the 1/R^2 (0, 0, 1) it falls off as, its
  /// spot cone when below 90 degrees and not vtkLight's default 30 (a positional vtkLight is a
  /// 30 degree spot light unless told otherwise); empty otherwise. Filters and the pass warn
  /// with it once per light.
  static std::string ShapeIgnores(vtkLight* light);

  /// Light i of `lights`, appending default scene lights up to it; nullptr, with an error
  /// reported by `owner`, outside [0, 16). Lets filters set lights by index (ParaView, scripts).
  static vtkLight* LightAt(vtkLightCollection* lights, int i, vtkObject* owner);

  /// The latest modification time of the collection and of its lights.
  static vtkMTimeType LightsMTime(vtkLightCollection* lights);

  /// False (with a reason) for a material the equation cannot use: ka, kd, ks, n and the
  /// colours (Ca, Cd, Cs, Ia) must be finite and non-negative.
  static bool ValidateMaterial(
    const double coefficients[4], const double* const colors[4], std::string& error);

  /// Validate() for every light of the collection; the reason names the light's index.
  static bool ValidateLights(vtkLightCollection* lights, std::string& error);

  /// True when all n values are finite and >= 0 (coefficients, colours, attenuation).
  static bool IsFiniteNonNegative(const double* values, int n);
};

#endif
