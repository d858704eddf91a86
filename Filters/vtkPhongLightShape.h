// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongLightShape
 * @brief   Distributed light sources on a vtkLight: a sphere or a rectangle about its Position.
 *
 * The shape is kept in the light's vtkInformation (keys SHAPE, RADIUS, AXES), so any VTK scene
 * carries it: the filters (vtkPhongIntensityFilter, vtkPhongSoftwareImageFilter) and the software
 * render pass read it from their lights, while VTK's own OpenGL rendering ignores it and sees a
 * point light. docs/distributed-lights.md gives the model:
 * - sphere of radius r centred at the light's Position, emitting in every direction;
 * - rectangle centred at Position with half-edge vectors u, v (corners Position ± u ± v; a
 *   parallelogram when u is not ⊥ v), emitting one-sided towards n = normalize(u × v).
 * Radiance Ip / A (A = π r² or 4|u × v|): far away, on the axis, the shape is the point light of
 * the same Intensity × Color with 1/R² fall-off. The light's AttenuationValues and cone are not
 * used for a shaped light. The light must be positional.
 *
 * For a scene light, u and v are world vectors. For headlights and camera lights they are in the
 * camera's frame (x right, y up, z towards the viewer) and turn with the camera, as the light's
 * position does; they are rotated, not scaled by the camera's distance.
 *
 * The kind, the radius and the axes are three keys, each set on its own by SetKind, SetRadius
 * and SetAxes (what the filters' by-number SetLightShape / SetLightRadius / SetLightAxes and
 * ParaView's properties call, in any order): a radius or axes set while the light is of another
 * kind are kept for when it becomes a sphere or a rectangle. Unset, they are DefaultRadius (0.5)
 * and the axes (0.5,0,0), (0,0.5,0) (a unit sphere's half, a 1 x 1 square).
 *
 * Each setter calls light->Modified() when it changes a key (not otherwise), so filters that
 * hold the light re-execute, and only then.
 */
#ifndef vtkPhongLightShape_h
#define vtkPhongLightShape_h

#include "phongshadingFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for Check

class vtkInformationDoubleKey;
class vtkInformationDoubleVectorKey;
class vtkInformationIntegerKey;
class vtkLight;

class PHONGSHADINGFILTERS_EXPORT vtkPhongLightShape : public vtkObject
{
public:
  static vtkPhongLightShape* New();
  vtkTypeMacro(vtkPhongLightShape, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Shapes
  {
    POINT = 0,
    SPHERE = 1,
    RECTANGLE = 2
  };

  /// The radius of a sphere light whose radius was never set.
  static constexpr double DefaultRadius = 0.5;

  /// A sphere of radius r (> 0, finite) about the light's Position.
  static void SetSphere(vtkLight* light, double radius);
  /// A rectangle (parallelogram) with half-edges u and v (finite, not parallel).
  static void SetRectangle(vtkLight* light, const double u[3], const double v[3]);
  /// Back to a point light (removes the keys, the radius and axes too).
  static void SetPoint(vtkLight* light);
  /// The kind alone (POINT, SPHERE or RECTANGLE; others are POINT): the radius and the axes
  /// stay as they are (set or default).
  static void SetKind(vtkLight* light, int shape);
  /// The radius alone, kept whatever the kind (used while the light is a sphere).
  static void SetRadius(vtkLight* light, double radius);
  /// The half-edges alone, kept whatever the kind (used while the light is a rectangle).
  static void SetAxes(vtkLight* light, const double u[3], const double v[3]);
  /// POINT, SPHERE or RECTANGLE; POINT for a null light or one with no shape.
  static int GetShape(vtkLight* light);
  /// The sphere's radius (DefaultRadius when never set); 0 when the light is not a sphere.
  static double GetRadius(vtkLight* light);
  /// The rectangle's half-edges; (0.5,0,0) and (0,0.5,0) when the light is not a rectangle or
  /// they were never set.
  static void GetAxes(vtkLight* light, double u[3], double v[3]);
  /// Sets the shape by number, as ParaView's properties do: shape POINT, SPHERE or RECTANGLE
  /// with the radius and the axes (u then v) it needs; the others are ignored.
  static void SetShape(vtkLight* light, int shape, double radius, const double axes[6]);
  /// The shape's name ("point", "sphere", "rectangle").
  static const char* GetShapeName(int shape);

  /// Why the light's shape cannot be used (empty when it can): a shape on a directional light, a
  /// radius that is not finite and positive, axes that are not finite or parallel.
  static std::string Check(vtkLight* light);

  static vtkInformationIntegerKey* SHAPE();
  static vtkInformationDoubleKey* RADIUS();
  static vtkInformationDoubleVectorKey* AXES();

protected:
  vtkPhongLightShape() = default;
  ~vtkPhongLightShape() override = default;

private:
  vtkPhongLightShape(const vtkPhongLightShape&) = delete;
  void operator=(const vtkPhongLightShape&) = delete;
};

#endif
