// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongFrameLights.h"

#include "vtkPhongScene.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

namespace phong
{
namespace pass
{
namespace
{
constexpr double OverflowScale = 1e12;
using Vec3f = phong::Vec3<float>;

Vec3f ToVec(const double* v)
{
  return { float(v[0]), float(v[1]), float(v[2]) };
}
} // namespace

bool Overflows(const phong::Light<double>& l)
{
  const double c = std::max({ std::abs(l.Color.x), std::abs(l.Color.y), std::abs(l.Color.z) });
  return !(c < OverflowScale) || (l.Positional && !(l.Attenuation.x > 1.0 / OverflowScale));
}

bool Overflows(const phong::Material<float>& m)
{
  auto big = [](float k, const Vec3f& c)
  {
    const float v = std::abs(k) * std::max({ std::abs(c.x), std::abs(c.y), std::abs(c.z) });
    return !(v < float(OverflowScale));
  };
  return big(m.Ambient, m.AmbientColor) || big(m.Diffuse, m.DiffuseColor) ||
    big(m.Specular, m.SpecularColor);
}

phong::Scene<float> FrameLights::Gather(vtkRenderer* renderer, const glm::dvec3& origin,
  const vtkPhongSoftwareRenderer::Settings& settings)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  std::vector<vtkLight*> on;
  std::vector<int> index; ///< of each in the renderer's lights (for messages)
  vtkCollectionSimpleIterator lit;
  renderer->GetLights()->InitTraversal(lit);
  for (int i = 0; vtkLight* light = renderer->GetLights()->GetNextLight(lit); ++i)
  {
    if (light->GetSwitch())
    {
      on.push_back(light);
      index.push_back(i);
    }
  }
  this->Points.clear();
  this->MayOverflow = false;
  const phong::Viewer<double> eye = vtkPhongScene::ConvertCamera(camera, true);
  const phong::SpecularModel model =
    settings.BlinnPhong ? phong::SpecularModel::BlinnPhong : phong::SpecularModel::Phong;
  this->Shapes.Begin(
    settings.AdaptiveTolerance, settings.VTKCompatible, model, Vec3f(eye.Position - origin));
  for (std::size_t k = 0; k < on.size(); ++k)
  {
    const phong::Light<double> l = vtkPhongScene::ConvertLight(on[k], camera);
    if (this->Shapes.Add(on[k], index[k], l, origin))
    {
      // Drawn by its shape (vtkPhongPassLightShapes.h), not as a point light: only its colour
      // can overflow (its attenuation, (0, 0, 1) as converted, is not used).
      phong::Light<double> colour = l;
      colour.Positional = false;
      this->MayOverflow = this->MayOverflow || Overflows(colour);
      continue;
    }
    this->MayOverflow = this->MayOverflow || Overflows(l);
    // A shape that cannot be used comes converted as the light VTK draws (its own attenuation
    // and cone).
    phong::Light<float> f;
    f.Positional = l.Positional;
    f.Position = Vec3f(l.Position - origin);
    f.Direction = Vec3f(l.Direction);
    f.Color = Vec3f(l.Color);
    f.Attenuation = Vec3f(l.Attenuation);
    f.ConeAngle = float(l.ConeAngle);
    f.Exponent = float(l.Exponent);
    this->Points.push_back(f);
  }
  phong::Scene<float> scene;
  scene.Lights = this->Points.data();
  scene.NumberOfLights = this->Points.size();
  scene.AmbientLight = ToVec(renderer->GetAmbient());
  scene.Eye.Local = true;
  scene.Eye.Position = Vec3f(eye.Position - origin);
  scene.Eye.Direction = Vec3f(eye.Direction);
  scene.Model = model;
  scene.VTKHeadlightOnly =
    settings.VTKCompatible && vtkPhongScene::IsHeadlightOnly(on.data(), int(on.size()));
  return scene;
}
} // namespace pass
} // namespace phong
