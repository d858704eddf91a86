// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongLightSelection
 * @brief   The lights of vtkPhongIntensityFilter that can contribute to a set of elements.
 *
 * Not a vtkObject. Collect() converts the switched-on lights once per execution (the default
 * headlight when the filter has none); Reaching() keeps those that can add something to a box
 * of points, before any per-element work, for the whole input and again per slice of elements:
 * a light is left out when it is black (colour × intensity = 0) or a spot light whose cone
 * misses the box's bounding sphere (phong::spotMissesBox in LightReach.h). Its every term is
 * then exactly 0, so the intensities are the same bits as with every light evaluated. A shaped
 * light (sphere, rectangle) has no cone, whatever its vtkLight's ConeAngle: only its colour
 * can leave it out.
 */
#ifndef vtkPhongLightSelection_h
#define vtkPhongLightSelection_h

#include "PhongLighting.h"             // for phong::Light
#include "phongshadingFiltersModule.h" // for export macro
#include "vtkType.h"                   // for vtkIdType

#include <vector> // for the lights

class vtkCamera;
class vtkLight;
class vtkLightCollection;

class PHONGSHADINGFILTERS_EXPORT vtkPhongLightSelection
{
public:
  using Lights = std::vector<phong::Light<double>>;

  /// The switched-on lights of `lights` (`defaultHeadlight` when it is empty) for `camera`,
  /// and whether VTK's headlight-only shortcut applies to them (vtkPhongScene::IsHeadlightOnly).
  void Collect(vtkLightCollection* lights, vtkLight* defaultHeadlight, vtkCamera* camera);

  /// The switched-on lights, converted.
  const Lights& GetSwitchedOn() const { return this->On; }
  bool GetHeadlightOnly() const { return this->HeadlightOnly; }

  /// The switched-on lights that can reach a point of `bounds` (xmin, xmax, ymin, ymax, zmin,
  /// zmax; nullptr: anywhere, only black lights are left out).
  Lights Reaching(const double* bounds) const { return Reaching(this->On, bounds); }
  /// Those of `from` that can reach a point of `bounds`, in their order.
  static Lights Reaching(const Lights& from, const double* bounds);

  /// Whether a light of `lights` has a spot cone (a box can make it miss).
  static bool HasSpot(const Lights& lights);

  /// The bounds of positions [begin, end) of `positions` (xyz triples); empty: inverted.
  static void ComputeBounds(
    const double* positions, vtkIdType begin, vtkIdType end, double bounds[6]);

private:
  Lights On;
  bool HeadlightOnly = false;
};

#endif
