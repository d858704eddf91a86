// SPDX-License-Identifier: BSD-3-Clause
#include "ReportAreaScene.h"

#include "vtkPhongLightShape.h"

#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"

#include <cmath>
#include <sstream>

namespace phong
{
namespace report
{
namespace
{
// Written once: the shaped light, its point approximation and the description read them.
constexpr double Centre[3] = { 0.0, -1.2, 1.2 };
constexpr double Aim[3] = { 0.0, 0.0, 0.0 }; // the normal points from Centre to here
constexpr double HalfU = 0.5, HalfV = 0.3;   // 1.0 × 0.6
constexpr double Colour[3] = { 1.0, 0.95, 0.9 };
constexpr double Intensity = 2.0;
constexpr double PointCone = 89.999; // < 90: a spot, cos θ cut at 1.7e-5

/// The half-edges: u horizontal, v = n_e × u scaled, so that u × v points along n_e.
void Axes(double u[3], double v[3], double normal[3])
{
  for (int i = 0; i < 3; ++i)
  {
    normal[i] = Aim[i] - Centre[i];
  }
  vtkMath::Normalize(normal);
  const double up[3] = { 0, 0, 1 };
  double e1[3], e2[3];
  vtkMath::Cross(normal, up, e1);
  vtkMath::Normalize(e1);
  vtkMath::Cross(normal, e1, e2);
  for (int i = 0; i < 3; ++i)
  {
    u[i] = HalfU * e1[i] + 0.0; // + 0.0: no "-0" in the description
    v[i] = HalfV * e2[i] + 0.0;
  }
}

vtkSmartPointer<vtkLight> BaseLight()
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOn();
  light->SetPosition(Centre[0], Centre[1], Centre[2]);
  light->SetFocalPoint(Aim[0], Aim[1], Aim[2]);
  light->SetDiffuseColor(Colour[0], Colour[1], Colour[2]);
  light->SetIntensity(Intensity);
  light->SetAttenuationValues(0, 0, 1); // 1/R², what a shape falls off as far away
  return light;
}
}

vtkSmartPointer<vtkLight> MakeAreaLight()
{
  vtkSmartPointer<vtkLight> light = BaseLight();
  light->SetConeAngle(180); // no cone: a shaped light uses none, VTK then draws a point light
  double u[3], v[3], normal[3];
  Axes(u, v, normal);
  vtkPhongLightShape::SetRectangle(light, u, v);
  return light;
}

vtkSmartPointer<vtkLight> MakeAreaPointLight()
{
  vtkSmartPointer<vtkLight> light = BaseLight();
  light->SetConeAngle(PointCone); // the spot direction is n_e (position → focal point)
  light->SetExponent(1);          // pow(cos θ_e, 1): the emitter cosine
  return light;
}

std::string DescribeAreaLight()
{
  double u[3], v[3], normal[3];
  Axes(u, v, normal);
  std::ostringstream os;
  os << "one rectangle light, " << 2 * HalfU << " × " << 2 * HalfV << " (half-edges u = (" << u[0]
     << ", " << u[1] << ", " << u[2] << "), v = (" << v[0] << ", " << v[1] << ", " << v[2]
     << ")), centred at (" << Centre[0] << ", " << Centre[1] << ", " << Centre[2]
     << ") above and in front of the gap between the objects (1.14 from the sphere's surface, "
        "1.39 from the torus'), emitting one-sided towards the origin (normal ("
     << normal[0] << ", " << normal[1] << ", " << normal[2] << ")), colour (" << Colour[0] << ", "
     << Colour[1] << ", " << Colour[2] << ") × " << Intensity
     << " (radiance Ip / A, A = 4|u × v|: far away on its axis, the point light of the same Ip "
        "with 1/R²), plus the ambient term";
  return os.str();
}

std::string DescribeAreaRows()
{
  std::ostringstream os;
  os << "Every method runs twice. `NAME` lights the scene with the rectangle "
        "(vtkPhongLightShape::SetRectangle on its vtkLight): the filters and the pass evaluate "
        "its integrals (Filters/Core/LightShapes.h), or its point approximation where their "
        "derived bound of |shape − point| is within their tolerance (LightShapeBound.h; the "
        "statistics below count those evaluations). `NAME_point` lights it with the "
        "rectangle's point approximation, what the shape tends to as it shrinks: the "
        "inverse-square point light at its centre times its emitter cosine max(n_e·(p − c)/|p − "
        "c|, 0), which is LightShapeBound.h's shapePointFactors, given as a VTK spot light "
        "(direction n_e, exponent 1, cone "
     << PointCone
     << "°: the cut drops what is below 1.7e-5 of the on-axis value) so that every method, "
        "VTK's included, draws it with its point-light code. The gap between a `NAME` row and "
        "its `NAME_point` row is what leaving the shape out costs. VTK's own OpenGL rows "
        "(`vtk_*`) ignore shapes (VTK sees point lights only): `vtk_*` draws the rectangle's "
        "vtkLight as the inverse-square point light at its centre (no emitter cosine: "
        "attenuation (0, 0, 1), no cone), `vtk_*_point` the point approximation; neither can "
        "show the rectangle. The rectangle's terms are the same in both equations (VTK's 1e-5 "
        "floor on R·V adds 1e-160 at n = 32; both use the per-point eye vector), and the "
        "ambient is the run's equation's.";
  return os.str();
}

} // namespace report
} // namespace phong
