// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongScene.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPhongLightShape.h"

#include <algorithm>
#include <cmath>

namespace
{
phong::Vec3<double> ToVec(const double v[3])
{
  return { v[0], v[1], v[2] };
}

phong::Vec3<double> TransformPoint(vtkMatrix4x4* m, const double p[3])
{
  const double in[4] = { p[0], p[1], p[2], 1.0 };
  double out[4];
  m->MultiplyPoint(in, out);
  const double w = out[3] != 0.0 ? out[3] : 1.0;
  return { out[0] / w, out[1] / w, out[2] / w };
}

// The camera's rotation (camera frame to world): its view-up, right and backward axes, so that
// a camera light's or headlight's shape turns with the camera without its distance's scale.
phong::Vec3<double> CameraRotate(vtkCamera* camera, const double a[3])
{
  const phong::Vec3<double> up = phong::safeNormalize(ToVec(camera->GetViewUp()));
  const phong::Vec3<double> back = -phong::safeNormalize(ToVec(camera->GetDirectionOfProjection()));
  const phong::Vec3<double> right = phong::safeNormalize(glm::cross(up, back));
  const phong::Vec3<double> trueUp = glm::cross(back, right);
  return a[0] * right + a[1] * trueUp + a[2] * back;
}

// The light's shape (vtkPhongLightShape), its axes in world coordinates.
phong::LightShape<double> ConvertShape(vtkLight* light, vtkCamera* camera)
{
  phong::LightShape<double> shape;
  shape.Kind = static_cast<phong::LightShapeKind>(vtkPhongLightShape::GetShape(light));
  shape.Radius = vtkPhongLightShape::GetRadius(light);
  double u[3], v[3];
  vtkPhongLightShape::GetAxes(light, u, v);
  const bool cameraFrame = light->LightTypeIsHeadlight() || light->LightTypeIsCameraLight();
  shape.AxisU = cameraFrame ? CameraRotate(camera, u) : ToVec(u);
  shape.AxisV = cameraFrame ? CameraRotate(camera, v) : ToVec(v);
  return shape;
}
}

phong::Light<double> vtkPhongScene::ConvertLight(vtkLight* light, vtkCamera* camera)
{
  phong::Vec3<double> position, focal;
  if (light->LightTypeIsHeadlight())
  {
    position = ToVec(camera->GetPosition());
    focal = ToVec(camera->GetFocalPoint());
  }
  else if (light->LightTypeIsCameraLight())
  {
    vtkMatrix4x4* m = camera->GetCameraLightTransformMatrix();
    position = TransformPoint(m, light->GetPosition());
    focal = TransformPoint(m, light->GetFocalPoint());
  }
  else
  {
    double p[3], f[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    position = ToVec(p);
    focal = ToVec(f);
  }
  phong::Light<double> out;
  out.Positional = light->GetPositional() != 0;
  out.Position = position;
  out.Direction = phong::safeNormalize(focal - position);
  out.Color = ToVec(light->GetDiffuseColor()) * light->GetIntensity();
  out.Attenuation = ToVec(light->GetAttenuationValues());
  out.ConeAngle = light->GetConeAngle();
  out.Exponent = light->GetExponent();
  out.Shape = ConvertShape(light, camera);
  if (out.Shape.Kind != phong::LightShapeKind::Point && vtkPhongLightShape::Check(light).empty())
  {
    // What a usable shaped light is: no cone (so no spot culling leaves it out) and the 1/R^2
    // its solid angle falls off as; shapeTerms() reads neither, the point approximation is
    // this. A shape that cannot be used keeps the light as VTK draws it.
    out.Attenuation = phong::Vec3<double>(0, 0, 1);
    out.ConeAngle = 180;
    out.Exponent = 1;
  }
  return out;
}

phong::Viewer<double> vtkPhongScene::ConvertCamera(vtkCamera* camera, bool localViewer)
{
  phong::Viewer<double> eye;
  eye.Local = localViewer;
  eye.Position = ToVec(camera->GetPosition());
  eye.Direction = -ToVec(camera->GetDirectionOfProjection());
  return eye;
}

bool vtkPhongScene::IsHeadlightOnly(vtkLight* const* lights, int count)
{
  int on = 0;
  vtkLight* only = nullptr;
  for (int i = 0; i < count; ++i)
  {
    if (lights[i]->GetSwitch())
    {
      ++on;
      only = lights[i];
    }
  }
  return on == 1 && only->LightTypeIsHeadlight() && !only->GetPositional();
}

bool vtkPhongScene::Validate(vtkLight* light, std::string& error)
{
  const double intensity = light->GetIntensity();
  if (!IsFiniteNonNegative(&intensity, 1) || !IsFiniteNonNegative(light->GetDiffuseColor(), 3))
  {
    error = "light intensity and colour must be finite and non-negative";
    return false;
  }
  const double exponent = light->GetExponent(), cone = light->GetConeAngle();
  if (!IsFiniteNonNegative(light->GetAttenuationValues(), 3) ||
    !IsFiniteNonNegative(&exponent, 1) || !std::isfinite(cone))
  {
    error = "light attenuation values, cone angle and exponent must be finite and non-negative";
    return false;
  }
  const double* a = light->GetAttenuationValues();
  if (light->GetPositional() && a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0 &&
    vtkPhongLightShape::GetShape(light) == vtkPhongLightShape::POINT) // (a shape does not use it)
  {
    error = "a positional light needs a non-zero attenuation (a0, a1, a2); (0, 0, 1) is 1/R^2";
    return false;
  }
  error = vtkPhongLightShape::Check(light);
  if (!error.empty())
  {
    return false;
  }
  const double* p = light->GetPosition();
  const double* f = light->GetFocalPoint();
  if (!light->LightTypeIsHeadlight() && p[0] == f[0] && p[1] == f[1] && p[2] == f[2])
  {
    error = "light position equals its focal point, so it has no direction";
    return false;
  }
  return true;
}

bool vtkPhongScene::IsFiniteNonNegative(const double* values, int n)
{
  for (int i = 0; i < n; ++i)
  {
    if (!std::isfinite(values[i]) || values[i] < 0.0)
    {
      return false;
    }
  }
  return true;
}

vtkLight* vtkPhongScene::LightAt(vtkLightCollection* lights, int i, vtkObject* owner)
{
  if (i < 0 || i >= 16)
  {
    vtkErrorWithObjectMacro(
      owner, "Cannot use light " << i << ": the index is out of range [0, 16).");
    return nullptr;
  }
  while (lights->GetNumberOfItems() <= i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    lights->AddItem(light);
  }
  return vtkLight::SafeDownCast(lights->GetItemAsObject(i));
}

bool vtkPhongScene::ValidateMaterial(
  const double coefficients[4], const double* const colors[4], std::string& error)
{
  if (!IsFiniteNonNegative(coefficients, 4))
  {
    error = "Ambient, Diffuse, Specular and SpecularPower must be finite and >= 0 (got " +
      std::to_string(coefficients[0]) + ", " + std::to_string(coefficients[1]) + ", " +
      std::to_string(coefficients[2]) + ", " + std::to_string(coefficients[3]) + ")";
    return false;
  }
  for (int c = 0; c < 4; ++c)
  {
    if (!IsFiniteNonNegative(colors[c], 3))
    {
      error = "colours must be finite and >= 0";
      return false;
    }
  }
  return true;
}

bool vtkPhongScene::ValidateLights(vtkLightCollection* lights, std::string& error)
{
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  int index = 0;
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!Validate(light, error))
    {
      error = "light " + std::to_string(index) + ": " + error;
      return false;
    }
    ++index;
  }
  return true;
}

vtkMTimeType vtkPhongScene::LightsMTime(vtkLightCollection* lights)
{
  vtkMTimeType t = lights->GetMTime();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    t = std::max(t, light->GetMTime());
  }
  return t;
}

std::string vtkPhongScene::ShapeIgnores(vtkLight* light)
{
  if (vtkPhongLightShape::GetShape(light) == vtkPhongLightShape::POINT)
  {
    return std::string();
  }
  // vtkLight's defaults (attenuation (1, 0, 0), a 30 degree cone) say nothing, nor does the
  // textbook 1/R^2 (0, 0, 1), which is what a shape falls off as.
  const double* a = light->GetAttenuationValues();
  const bool attenuation =
    !(a[0] == 1.0 && a[1] == 0.0 && a[2] == 0.0) && !(a[0] == 0.0 && a[1] == 0.0 && a[2] == 1.0);
  const double angle = light->GetConeAngle();
  const bool cone = angle < 90.0 && angle != 30.0;
  if (!attenuation && !cone)
  {
    return std::string();
  }
  return std::string("a ") + vtkPhongLightShape::GetShapeName(vtkPhongLightShape::GetShape(light)) +
    " light falls off as its solid angle does (1/R^2 far away) and emits in every direction of "
    "its emitting side: its " +
    (attenuation ? "attenuation values" : "") + (attenuation && cone ? " and " : "") +
    (cone ? "spot cone" : "") + (attenuation ? " are" : " is") + " not used";
}
