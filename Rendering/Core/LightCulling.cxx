// SPDX-License-Identifier: BSD-3-Clause
#include "LightCulling.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{
namespace raster
{
namespace
{
constexpr double HalfPi = 1.57079632679489661923;

/// Angle between unit vectors, clamped against rounding.
double angle(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
}

double frobenius(const glm::dmat3& m)
{
  double s = 0;
  for (int c = 0; c < 3; ++c)
  {
    s += glm::dot(m[c], m[c]);
  }
  return std::sqrt(s);
}

/// A light as the tests need it: towards it in object space (a point, or a direction), and its
/// spot cone in the lighting frame.
struct Prepared
{
  bool Positional = false, Spot = false, Dark = false;
  glm::dvec3 Object{ 0.0 };   ///< positional: the light in object space; else towards it
  glm::dvec3 Position{ 0.0 }; ///< lighting frame
  glm::dvec3 SpotAxis{ 0.0 }; ///< unit, lighting frame
  double SpotLength = 0;      ///< |Direction|
  double CosCone = 1;         ///< as spotFactor() computes it
  /// A shaped light (LightShapes.h): every emitting point within Reach of Position (lighting
  /// frame) and, for a rectangle, emitting only to the side of its unit normal Emits.
  double Reach = 0;
  bool OneSided = false;
  glm::dvec3 Emits{ 0.0 };
};
} // namespace

std::vector<ShadingCone> buildShadingCones(const glm::vec3* points, const glm::vec3* vertexNormals,
  const glm::vec3* triangleNormals, const std::vector<Triangle>& triangles)
{
  constexpr std::size_t block = std::size_t(1) << Options::BlockShift;
  std::vector<ShadingCone> cones((triangles.size() + block - 1) / block);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cones.size(), 64),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t b = r.begin(); b != r.end(); ++b)
      {
        const std::size_t begin = b * block, end = std::min(triangles.size(), begin + block);
        auto normal = [&](std::size_t t, int k) {
          return glm::dvec3(
            vertexNormals ? vertexNormals[triangles[t].Index[k]] : triangleNormals[t]);
        };
        glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-lo), sum(0.0);
        bool finite = true;
        for (std::size_t t = begin; t < end; ++t)
        {
          for (int k = 0; k < 3; ++k)
          {
            const glm::dvec3 p(points[triangles[t].Index[k]]), n = normal(t, k);
            lo = glm::min(lo, p), hi = glm::max(hi, p);
            const double length = glm::length(n);
            finite = finite && std::isfinite(length) && std::isfinite(glm::dot(p, p));
            sum += length > 0 ? n / length : glm::dvec3(0.0);
          }
        }
        ShadingCone& cone = cones[b];
        cone.Center = 0.5 * (lo + hi);
        for (std::size_t t = begin; t < end; ++t)
        {
          for (int k = 0; k < 3; ++k)
          {
            cone.Radius = std::max(
              cone.Radius, glm::length(glm::dvec3(points[triangles[t].Index[k]]) - cone.Center));
          }
        }
        const double length = glm::length(sum);
        if (!finite || !(length > 0))
        {
          continue; // HalfAngle stays ≥ π/2: never culled by normals
        }
        cone.Axis = sum / length;
        cone.HalfAngle = 0;
        for (std::size_t t = begin; t < end; ++t)
        {
          for (int k = 0; k < 3; ++k)
          {
            const glm::dvec3 n = normal(t, k);
            const double l = glm::length(n);
            if (l > 0)
            {
              cone.HalfAngle = std::max(cone.HalfAngle, angle(cone.Axis, n / l));
            }
          }
        }
      }
    });
  return cones;
}

namespace
{
Prepared PrepareLight(const Light<float>& l, const glm::dmat3& inverse, const glm::dvec3& shift)
{
  Prepared p;
  p.Dark = l.Color == glm::vec3(0.f);
  p.Positional = l.Positional;
  p.Position = glm::dvec3(l.Position);
  p.Object = l.Positional ? inverse * (p.Position - shift)
                          : glm::normalize(inverse * -glm::dvec3(l.Direction));
  p.Spot = l.Positional && l.ConeAngle < 90 && glm::length(glm::dvec3(l.Direction)) > 0;
  p.SpotAxis = p.Spot ? glm::normalize(glm::dvec3(l.Direction)) : glm::dvec3(0.0);
  p.SpotLength = glm::length(glm::dvec3(l.Direction));
  p.CosCone = std::cos(double(l.ConeAngle) * HalfPi / 90);
  if (l.Positional && l.Shape.Kind != LightShapeKind::Point)
  {
    const glm::dvec3 u(l.Shape.AxisU), v(l.Shape.AxisV);
    p.Spot = false; // a shaped light has no cone
    p.Reach = l.Shape.Kind == LightShapeKind::Sphere
      ? double(l.Shape.Radius)
      : std::max(glm::length(u + v), glm::length(u - v)); // the farthest corner
    p.OneSided = l.Shape.Kind == LightShapeKind::Rectangle;
    const glm::dvec3 normal = glm::cross(u, v);
    p.Emits = glm::length(normal) > 0 ? glm::normalize(normal) : glm::dvec3(0.0);
  }
  return p;
}

/// Whether a rectangle light sends nothing to the sphere (centre, radius in the lighting frame):
/// the sphere lies wholly in its plane or behind it (LightShapes.h lights only the points with
/// Emits·(p − Position) > 0). The margin covers float's rounding of the points and the axes.
bool Behind(const Prepared& l, const glm::dvec3& centre, double radius)
{
  const glm::dvec3 w = centre - l.Position;
  const double margin =
    1e-4 * (radius + glm::length(w)) + 1e-6 * (glm::length(centre) + glm::length(l.Position));
  return l.OneSided && glm::dot(l.Emits, w) + radius + margin <= 0;
}

/// Whether the spot cone misses the sphere (centre, radius in the lighting frame): spotFactor()
/// compares (p − L)/|p − L| · Direction (not renormalised) with cos(ConeAngle); its largest
/// value over the sphere against that, with a margin.
bool SpotMisses(const Prepared& l, const glm::dvec3& centre, double radius, double margin)
{
  const glm::dvec3 w = centre - l.Position;
  const double d = glm::length(w);
  const double closest =
    d > radius ? std::max(0.0, angle(w / d, l.SpotAxis) - std::asin(radius / d) - margin) : 0.0;
  return l.SpotLength * std::cos(closest) < l.CosCone - 1e-4;
}

/// Whether every normal of the cone faces away from the light at every point of its sphere
/// (object space), for the cone's axis `axis` (−Axis: back fragments under two-sided lighting).
/// A shaped light's emitting points lie within `reach` (object space) of l.Object: the directions
/// from the block's sphere to them are within asin((Radius + reach)/d) of the centre's.
bool FacesAway(
  const Prepared& l, const ShadingCone& c, const glm::dvec3& axis, double margin, double reach)
{
  glm::dvec3 toLight = l.Object;
  double beta = 0;
  if (l.Positional)
  {
    const glm::dvec3 v = l.Object - c.Center;
    const double d = glm::length(v);
    if (!(d > c.Radius + reach))
    {
      return false; // the light is in the block's sphere
    }
    toLight = v / d;
    beta = std::asin((c.Radius + reach) / d);
  }
  return angle(axis, toLight) > HalfPi + c.HalfAngle + beta + margin;
}
} // namespace

bool cullLights(const std::vector<ShadingCone>& cones, const LightCullingInput& in,
  const std::uint8_t* skip, std::vector<std::uint32_t>& masks)
{
  masks.assign(2 * cones.size(), 0);
  const glm::dmat3 a(in.ToLighting);
  const double det = glm::determinant(a);
  if (!(std::fabs(det) > 0) || !std::isfinite(det))
  {
    return false;
  }
  const glm::dmat3 inverse = glm::inverse(a);
  const double stretch = frobenius(a);      // ≥ the largest singular value
  const double shrink = frobenius(inverse); // of lighting-frame lengths into object space
  if (!(stretch * shrink <= 100))
  {
    return false; // the object-space margins would not cover float rounding in the shader
  }
  const std::size_t n = std::min<std::size_t>(in.NumberOfLights, 32);
  std::vector<Prepared> lights(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    lights[i] = PrepareLight(in.Lights[i], inverse, glm::dvec3(in.ToLighting[3]));
  }
  const double margin = in.Margin;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cones.size(), 256),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t b = r.begin(); b != r.end(); ++b)
      {
        if (skip && skip[b])
        {
          continue;
        }
        const ShadingCone& c = cones[b];
        const glm::dvec3 centre = glm::dvec3(in.ToLighting * glm::dvec4(c.Center, 1.0));
        const bool bounded = c.HalfAngle < HalfPi;
        std::uint32_t front = 0, back = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
          const Prepared& l = lights[i];
          const bool both = l.Dark ||
            (l.Spot && SpotMisses(l, centre, c.Radius * stretch, margin)) ||
            Behind(l, centre, c.Radius * stretch);
          const double reach = l.Reach * shrink;
          front |= std::uint32_t(both || (bounded && FacesAway(l, c, c.Axis, margin, reach))) << i;
          back |= std::uint32_t(both ||
                    (bounded && FacesAway(l, c, in.TwoSided ? -c.Axis : c.Axis, margin, reach)))
            << i;
        }
        masks[2 * b] = front;
        masks[2 * b + 1] = back;
      }
    });
  return std::any_of(masks.begin(), masks.end(), [](std::uint32_t m) { return m != 0; });
}

} // namespace raster
} // namespace phong
