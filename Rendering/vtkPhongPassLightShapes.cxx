// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongPassLightShapes.h"

#include "vtkPhongLightShape.h"
#include "vtkPhongScene.h"

#include "vtkLight.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <limits>

namespace phong
{
namespace pass
{
namespace
{
using glm::dvec3;

std::uint16_t PopCount(std::uint32_t bits)
{
  return static_cast<std::uint16_t>(std::bitset<32>(bits).count());
}

void Append(std::string& text, const std::string& what)
{
  text += (text.empty() ? "" : "; ") + what;
}

phong::LightShape<float> ToFloat(const phong::LightShape<double>& s)
{
  phong::LightShape<float> f;
  f.Kind = s.Kind;
  f.Radius = float(s.Radius);
  f.AxisU = phong::Vec3<float>(s.AxisU);
  f.AxisV = phong::Vec3<float>(s.AxisV);
  return f;
}
} // namespace

void ShapePaths::Count()
{
  this->PointCount = PopCount(this->Folded);
  this->ExactCount = PopCount(this->Exact);
  this->Evaluated = PopCount(this->Exact | this->Decide);
}

ShapeWeights WeightsOf(const phong::Material<float>& m, bool scalarColors)
{
  auto largest = [](const phong::Vec3<float>& c) {
    return double(std::max({ std::abs(c.x), std::abs(c.y), std::abs(c.z) }));
  };
  ShapeWeights w;
  w.Diffuse = std::abs(double(m.Diffuse)) * (scalarColors ? 1.0 : largest(m.DiffuseColor));
  w.Specular = std::abs(double(m.Specular)) * largest(m.SpecularColor);
  w.Shininess = m.SpecularPower;
  w.HasSpecular = m.Specular != 0.f;
  return w;
}

ShapeLights::ShapeLights()
  : Counts(std::array<std::size_t, 3>{ 0, 0, 0 })
{
  this->Options.Tolerance = Tolerance;
  this->Options.ClosedFormTolerance = ClosedFormTolerance;
  this->Options.AbsoluteTolerance = AbsoluteTolerance;
}

void ShapeLights::Begin(
  double tolerance, bool vtkCompatible, phong::SpecularModel model, const phong::Vec3<float>& eye)
{
  this->List.clear();
  this->ErrorText.clear();
  this->IgnoredText.clear();
  this->Total = tolerance;
  this->PerLight = tolerance;
  this->VTKCompatible = vtkCompatible;
  this->Model = vtkCompatible ? phong::SpecularModel::Phong : model; // VTK's lobe is Phong's
  this->Eye = dvec3(eye);
  this->Counts.clear();
}

bool ShapeLights::Add(
  vtkLight* light, int index, const phong::Light<double>& converted, const glm::dvec3& origin)
{
  const int kind = vtkPhongLightShape::GetShape(light);
  if (kind == vtkPhongLightShape::POINT)
  {
    return false;
  }
  const std::string name =
    "light " + std::to_string(index) + " (" + vtkPhongLightShape::GetShapeName(kind) + ")";
  const std::string why = vtkPhongLightShape::Check(light);
  if (!why.empty())
  {
    Append(this->ErrorText, name + ": " + why + "; drawn as VTK draws it, without its shape");
    return false;
  }
  const std::string ignored = vtkPhongScene::ShapeIgnores(light);
  if (!ignored.empty())
  {
    Append(this->IgnoredText, name + ": " + ignored);
  }
  ShapedLight s;
  s.Light = converted;
  s.Light.Position = converted.Position - origin;
  s.MaxIp = std::max({ s.Light.Color.x, s.Light.Color.y, s.Light.Color.z });
  const phong::LightShape<double>& shape = s.Light.Shape;
  s.Reach = shape.Kind == phong::LightShapeKind::Sphere
    ? shape.Radius
    : std::max(glm::length(shape.AxisU + shape.AxisV), glm::length(shape.AxisU - shape.AxisV));
  s.AsPoint.Positional = true;
  s.AsPoint.Position = phong::Vec3<float>(s.Light.Position);
  s.AsPoint.Color = phong::Vec3<float>(s.Light.Color);
  s.AsPoint.Attenuation = phong::Vec3<float>(0.f, 0.f, 1.f);
  s.AsPoint.ConeAngle = 180.f;
  s.Culling = s.AsPoint;
  s.Culling.Shape = ToFloat(s.Light.Shape);
  if (shape.Kind == phong::LightShapeKind::Rectangle)
  {
    s.AsPoint.ConeAngle = FoldedCone;
    s.AsPoint.Exponent = 1.f;
    s.AsPoint.Direction = phong::Vec3<float>(glm::normalize(glm::cross(shape.AxisU, shape.AxisV)));
  }
  this->List.push_back(s);
  // The point paths share the tolerance: the image stays within it of the exact shapes'.
  this->PerLight = this->Total / double(this->List.size());
  return true;
}

bool ShapeLights::PointWithin(const ShapedLight& s, const glm::dvec3& p, double reach,
  const glm::dvec3* axis, double halfAngle, const ShapeWeights& w, bool folded,
  bool viewChecked) const
{
  if (!(this->PerLight > 0) ||
    (w.HasSpecular && !viewChecked && this->Model == phong::SpecularModel::BlinnPhong))
  {
    return false; // (Blinn's lobe is bounded for N·V ≥ 0 only: a block may have N·V < 0)
  }
  const phong::ShapePointBound<double> b = phong::shapePointBoundCone(s.Light.Shape,
    s.Light.Position, p, reach, axis, halfAngle, this->Model, w.Shininess, w.HasSpecular);
  double diffuse = b.Diffuse, specular = w.HasSpecular ? b.Specular : 0.0;
  if (folded)
  {
    // As the point equation's light: VTK's equation lights with max(R·V, 1e-5)^n where N·L > 0,
    // at most 1e-5^n/d² more than the textbook lobe; a rectangle's spot leaves out cosines below
    // cos(FoldedCone), at most that times 1/d² of either term.
    const double nearest = glm::length(s.Light.Position - p) - reach;
    const double near2 = nearest > 0 ? nearest * nearest : 0.0;
    const bool rectangle = s.Light.Shape.Kind == phong::LightShapeKind::Rectangle;
    const double cut = rectangle
      ? 1.01 * double(std::cos(FoldedCone * 3.14159265358979323846f / 180.f)) + 1e-9
      : 0.0;
    const double floor =
      this->VTKCompatible && w.HasSpecular && w.Shininess > 0 ? std::pow(1e-5, w.Shininess) : 0.0;
    diffuse = near2 > 0 ? diffuse + cut / near2 : HUGE_VAL;
    specular = near2 > 0 ? specular + (cut + floor) / near2 : HUGE_VAL;
  }
  // (A zero coefficient takes no part: 0 · an infinite bound is no error.)
  const double error = s.MaxIp *
    ((w.Diffuse > 0 ? w.Diffuse * diffuse : 0.0) + (w.Specular > 0 ? w.Specular * specular : 0.0));
  return error <= this->PerLight; // (NaN: no)
}

/// A bound, per unit Ip, of |shape − point| for Phong's lobe from its size alone at a point
/// whose view is known: max(ω·R, 0)^n with R = 2(N·V)N − V is at most cos^n(angle(R, ĉ) − β) on
/// the source's directions (within β = asin(reach/d) of the direction ĉ to its centre), and both
/// factors are at most that times 1/ρ², ρ = d − reach the nearest distance to the source (Le·∫dω
/// ≤ 1/ρ² for either shape; the point's 1/d²). Infinite where the lobe may reach the source.
double ShapeLights::LobeAside(
  const ShapedLight& s, const dvec3& p, const dvec3& n, const dvec3& v, double shininess)
{
  const dvec3 c = s.Light.Position - p;
  const double d = glm::length(c), rho = d - s.Reach;
  const dvec3 r = 2.0 * glm::dot(n, v) * n - v;
  const double lr = glm::length(r);
  if (!(rho > 0) || !(shininess > 0) || !(lr > 0))
  {
    return HUGE_VAL;
  }
  const double axis = std::acos(std::clamp(glm::dot(r, c) / (lr * d), -1.0, 1.0));
  const double theta = axis - std::asin(std::min(1.0, s.Reach / d)) - 1e-6; // (float's inputs)
  if (!(theta > 0))
  {
    return HUGE_VAL;
  }
  return theta >= 0.5 * 3.14159265358979323846
    ? 0.0
    : std::exp(shininess * std::log(std::cos(theta))) / (rho * rho);
}

/// The evaluation at a point with its normal and view: the point approximation where the bound
/// (LightShapeBound.h at the point with its normal; for Phong's lobe also LobeAside()) keeps both
/// terms within the light's share of the tolerance; else the diffuse term exact (a closed form,
/// cheap) and the specular one the point's where its bound alone is within it; else exact.
ShapeLights::Evaluation ShapeLights::Choose(const ShapedLight& s, const dvec3& p, const dvec3& n,
  const dvec3& v, const ShapeWeights& w, bool blinnBounded) const
{
  if (!(this->PerLight > 0))
  {
    return Evaluation::Exact;
  }
  const phong::ShapePointBound<double> b = phong::shapePointBound(
    s.Light.Shape, s.Light.Position, p, 0.0, &n, this->Model, w.Shininess, w.HasSpecular);
  double specular = 0;
  if (w.HasSpecular)
  {
    specular = this->Model == phong::SpecularModel::Phong
      ? std::min(b.Specular, LobeAside(s, p, n, v, w.Shininess))
      : (blinnBounded ? b.Specular : HUGE_VAL); // (Blinn's bound: N·V ≥ 0 only)
  }
  // (A zero coefficient takes no part: 0 · an infinite bound is no error.)
  const double eD = w.Diffuse > 0 ? s.MaxIp * w.Diffuse * b.Diffuse : 0.0;
  const double eS = w.Specular > 0 ? s.MaxIp * w.Specular * specular : 0.0;
  if (eD + eS <= this->PerLight)
  {
    return Evaluation::Point;
  }
  return eS <= this->PerLight ? Evaluation::SpecularPoint : Evaluation::Exact;
}

phong::Vec3<float> ShapeLights::Terms(const phong::Material<float>& m, const phong::Vec3<float>& p,
  const phong::Vec3<float>& n, const ShapePaths* paths) const
{
  if (n == phong::Vec3<float>(0.f))
  {
    return phong::Vec3<float>(0.f); // a zero normal receives nothing (as from point lights)
  }
  const bool specular = m.Specular != 0.f;
  const dvec3 pd(p), nd(n);
  const dvec3 v = specular ? phong::safeNormalize(this->Eye - pd) : dvec3(0.0);
  const double shininess = m.SpecularPower;
  // Blinn's bound holds on the normal's side of the view (N·V ≥ 0), which one point can check.
  const bool blinnBounded = !specular || glm::dot(nd, v) >= 0.0;
  const ShapeWeights w = WeightsOf(m, false); // (m holds the scalar colour already)
  dvec3 diffuse(0.0), lobe(0.0);
  std::array<std::size_t, 3> counts{ 0, 0, 0 };
  for (std::size_t i = 0; i < this->List.size(); ++i)
  {
    const ShapedLight& s = this->List[i];
    Evaluation how = Evaluation::Exact;
    const std::uint32_t bit = i < MaxPerBlock ? std::uint32_t(1) << i : 0;
    if (paths && bit && !(paths->Decide & bit))
    {
      if (!(paths->Exact & bit))
      {
        continue; // left out, or a point light of the block's scene
      }
      how = Evaluation::Exact;
    }
    else // decided here, at p with n and v
    {
      how = this->Choose(s, pd, nd, v, w, blinnBounded);
      ++counts[how == Evaluation::Point ? 0 : 1];
      counts[2] += how == Evaluation::SpecularPoint;
    }
    phong::ShapeOptions<double> options = this->Options;
    options.Specular = specular && how == Evaluation::Exact;
    if (s.Light.Shape.Kind == phong::LightShapeKind::Sphere && this->PerLight > 0)
    {
      options.AbsoluteTolerance = 0; // (see AbsoluteTolerance: the points left are the hard ones)
    }
    const phong::ShapeFactors<double> f = how == Evaluation::Point
      ? phong::shapePointFactors(
          s.Light.Shape, s.Light.Position, pd, nd, v, this->Model, shininess, specular)
      : phong::shapeFactors(
          s.Light.Shape, s.Light.Position, pd, nd, v, this->Model, shininess, options);
    diffuse += f.Diffuse * s.Light.Color;
    lobe += how != Evaluation::SpecularPoint
      ? f.Specular * s.Light.Color
      : phong::shapePointFactors(
          s.Light.Shape, s.Light.Position, pd, nd, v, this->Model, shininess, specular)
          .Specular *
        s.Light.Color;
  }
  if (counts[0] + counts[1] > 0)
  {
    this->Count(counts[0], counts[1], counts[2]);
  }
  const dvec3 kdCd = double(m.Diffuse) * dvec3(m.DiffuseColor);
  const dvec3 ksCs = double(m.Specular) * dvec3(m.SpecularColor);
  return phong::Vec3<float>(kdCd * diffuse + (specular ? ksCs * lobe : dvec3(0.0)));
}

void ShapeLights::DecideBlock(const ShapeRegion region[2], const ShapeWeights weights[2],
  const std::uint32_t culled[2], ShapePaths paths[2]) const
{
  paths[0] = paths[1] = ShapePaths();
  const std::size_t n = std::min(this->List.size(), MaxPerBlock);
  for (std::size_t i = 0; i < n; ++i)
  {
    const ShapedLight& s = this->List[i];
    const std::uint32_t bit = std::uint32_t(1) << i;
    const bool sphere = s.Light.Shape.Kind == phong::LightShapeKind::Sphere;
    for (int side = 0; side < 2; ++side)
    {
      if (culled[side] & bit)
      {
        continue; // adds nothing to the block
      }
      const ShapeRegion& r = region[side];
      if (this->PointWithin(s, r.Centre, r.Radius, r.Bounded ? &r.Axis : nullptr,
            r.Bounded ? r.HalfAngle : 0.0, weights[side], sphere, false))
      {
        paths[side].Folded |= bit;
      }
      else
      {
        // Per fragment, with its normal and view, the point path or the specular term's
        // (a bound costs ~1/500 of an exact specular term; with no tolerance, always exact).
        (this->PerLight > 0 ? paths[side].Decide : paths[side].Exact) |= bit;
      }
    }
  }
  paths[0].Count();
  paths[1].Count();
}

std::array<std::size_t, 3> ShapeLights::Evaluations() const
{
  std::array<std::size_t, 3> sum{ 0, 0, 0 };
  for (const std::array<std::size_t, 3>& c : this->Counts)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += c[k];
    }
  }
  return sum;
}

} // namespace pass
} // namespace phong
