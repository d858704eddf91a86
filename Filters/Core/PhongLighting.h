// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file PhongLighting.h
 * \brief The Phong lighting equation, once, in plain C++17 + GLM (no VTK).
 *
 * Textbook form (Phong 1975, Blinn 1977):
 *
 *   I = ka·Ia·Ca + Σ_i att_i·Ip_i·( kd·Cd·max(N·L_i,0) + ks·Cs·spec_i )
 *   spec_i = max(R_i·V,0)^n  (Phong)   or   max(N·H_i,0)^n  (Blinn-Phong),
 *   evaluated only where N·L_i > 0.
 *
 * `shade()` evaluates it; `shadeVTK()` evaluates what VTK 9.2's OpenGL2 fragment shader computes
 * (vtkOpenGLPolyDataMapper::ReplaceShaderLight), so that images can be compared with VTK's pixel
 * for pixel. Both are templates on the scalar type so tests can run them in long double; the
 * headlight shortcut also takes phong::Float4 (Lanes.h), four points per call, same bits.
 *
 * All vectors are in one frame (world coordinates); N, L, V are unit vectors. Every function
 * returns a finite value for finite input: zero vectors (degenerate normals, a point on a light)
 * contribute nothing instead of NaN.
 */
#pragma once

#include "Lanes.h" // select(), and the four-lane type the templates also accept

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstddef>

namespace phong
{

template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

enum class SpecularModel
{
  Phong,     ///< max(R·V,0)^n with R = 2(N·L)N − L
  BlinnPhong ///< max(N·H,0)^n with H = normalize(L + V)
};

/// A light's shape about its Position (LightShapes.h evaluates the shaped ones; numbered as
/// vtkPhongLightShape numbers them: 0 point, 1 sphere, 2 rectangle).
enum class LightShapeKind
{
  Point = 0,
  Sphere = 1,
  Rectangle = 2
};

/// The emitting surface of a positional light, in the frame of Light::Position (world, once
/// vtkPhongScene has resolved headlights and camera lights). A point shape is the light as the
/// point equation sees it; shade() evaluates only that: callers with shaped lights use
/// shapeTerms() (LightShapes.h) for them.
template <typename T>
struct LightShape
{
  LightShapeKind Kind = LightShapeKind::Point;
  T Radius = 0;                  ///< sphere: r > 0
  Vec3<T> AxisU{ T(0.5), 0, 0 }; ///< rectangle: half-edge u (corners Position ± u ± v)
  Vec3<T> AxisV{ 0, T(0.5), 0 }; ///< rectangle: half-edge v; emits towards u × v only
};

/// A light as the equation sees it, in world coordinates.
template <typename T>
struct Light
{
  bool Positional = false;        ///< false: directional ("infinite"), rays parallel to Direction
  Vec3<T> Position{ 0, 0, 1 };    ///< positional lights: where the light is
  Vec3<T> Direction{ 0, 0, -1 };  ///< unit vector the light shines along (position → focal point)
  Vec3<T> Color{ 1, 1, 1 };       ///< Ip per channel: light colour × intensity
  Vec3<T> Attenuation{ 1, 0, 0 }; ///< (a0,a1,a2): att = 1/(a0 + a1·d + a2·d²); (0,0,1) is 1/R²
  T ConeAngle = 180;              ///< spot half-angle in degrees; ≥ 90 means no cone (VTK)
  T Exponent = 1;                 ///< spot fall-off: pow(cos θ, Exponent) inside the cone
  LightShape<T> Shape;            ///< a point unless set (then Attenuation and cone are unused)
};

/// Surface coefficients: ka kd ks, shininess n and the three colours.
template <typename T>
struct Material
{
  T Ambient = 0, Diffuse = 1, Specular = 0, SpecularPower = 1;
  Vec3<T> AmbientColor{ 1, 1, 1 }, DiffuseColor{ 1, 1, 1 }, SpecularColor{ 1, 1, 1 };
};

/// The eye: local (V from the point to Position) or at infinity (constant V = Direction).
template <typename T>
struct Viewer
{
  bool Local = true;
  Vec3<T> Position{ 0, 0, 1 };  ///< eye position (camera position)
  Vec3<T> Direction{ 0, 0, 1 }; ///< unit vector towards the eye, used when !Local
};

/// Everything but the surface point: the lights, the ambient light Ia and the model switches.
template <typename T>
struct Scene
{
  const Light<T>* Lights = nullptr;
  std::size_t NumberOfLights = 0;
  Vec3<T> AmbientLight{ 1, 1, 1 }; ///< Ia (textbook only; VTK ignores it)
  Viewer<T> Eye;
  SpecularModel Model = SpecularModel::Phong;
  /// VTK only: the one-headlight shortcut (VTK's "light complexity 1"), lit along Eye.Direction.
  bool VTKHeadlightOnly = false;
};

// ---------------------------------------------------------------------------------------------
// The terms, each a small pure function named after the equation.

/// Unit vector or zero: a zero-length input gives the zero vector, never NaN. One division
/// and three products (within an ulp of three divisions, and much cheaper per pixel).
template <typename T>
inline Vec3<T> safeNormalize(const Vec3<T>& v)
{
  const T len = glm::length(v);
  return select(len > T(0), v * (T(1) / len), Vec3<T>(0));
}

/// Lambert's cosine law: max(N·L, 0).
template <typename T>
inline T lambert(T NoL)
{
  return NoL > T(0) ? NoL : T(0);
}

/// Mirror direction of L about N: R = 2(N·L)N − L (Phong 1975).
template <typename T>
inline Vec3<T> reflectAbout(const Vec3<T>& l, const Vec3<T>& n, T NoL)
{
  return T(2) * NoL * n - l;
}

/// x ↦ x^n for x >= 0, with n fixed: whole exponents up to 1024 (the usual shininess) by
/// repeated squaring, a handful of multiplications instead of a pow() call, within a few ulp
/// of std::pow; others through std::pow. 0^0 = 1, as std::pow defines it. Deciding which once
/// lets a caller raise many values to one shininess without re-checking it.
template <typename T>
struct Power
{
  explicit Power(T n)
    : N(n)
    , Whole(n >= T(0) && n <= T(1024) && n == static_cast<T>(static_cast<int>(n)))
    , E(this->Whole ? static_cast<int>(n) : 0)
  {
  }
  /// The same exponent for another scalar type (say, broadcast to Float4 lanes).
  template <typename S>
  explicit Power(const Power<S>& p)
    : N(p.N)
    , Whole(p.Whole)
    , E(p.E)
  {
  }
  T operator()(T x) const
  {
    if (!this->Whole)
    {
      using std::pow;
      return pow(x, this->N);
    }
    T result(1), base = x;
    for (int e = this->E; e > 0; e >>= 1)
    {
      if (e & 1)
      {
        result *= base;
      }
      base *= base;
    }
    return result;
  }
  T N;
  bool Whole;
  int E;
};

/// x^n for x >= 0 (see Power).
template <typename T>
inline T powNonNegative(T x, T n)
{
  return Power<T>(n)(x);
}

/// max(c, 0)^n; shininess is never negative here.
template <typename T>
inline T specularLobe(T c, T n)
{
  return powNonNegative(c > T(0) ? c : T(0), n);
}

/// Phong's specular term: max(R·V, 0)^n.
template <typename T>
inline T phongSpecular(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, T NoL, T shininess)
{
  return specularLobe(glm::dot(reflectAbout(l, n, NoL), v), shininess);
}

/// Blinn's specular term: max(N·H, 0)^n with the half vector H = normalize(L + V) (Blinn 1977).
template <typename T>
inline T blinnPhongSpecular(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, T shininess)
{
  return specularLobe(glm::dot(n, safeNormalize(l + v)), shininess);
}

/// Distance fall-off 1/(a0 + a1·d + a2·d²); a non-positive denominator gives 0 (no light).
template <typename T>
inline T distanceAttenuation(const Vec3<T>& a, T d)
{
  const T denom = a.x + a.y * d + a.z * d * d;
  return denom > T(0) ? T(1) / denom : T(0);
}

/// VTK's spot cone: hard edge at ConeAngle, pow(cos, Exponent) inside; 1 when not a spot.
/// `toPoint` is the unit vector from the light to the surface point.
template <typename T>
inline T spotFactor(const Light<T>& light, const Vec3<T>& toPoint)
{
  if (!(light.ConeAngle < T(90)))
  {
    return T(1);
  }
  const T coneDot = glm::dot(toPoint, light.Direction);
  const T cosCone = std::cos(light.ConeAngle * T(3.14159265358979323846264338327950288L) / T(180));
  return coneDot >= cosCone ? powNonNegative(coneDot, light.Exponent) : T(0);
}

/// Direction from the point towards the light (unit or zero) and the light's attenuation there.
/// Directional lights do no attenuation work at all.
template <typename T>
inline T incidentLight(const Light<T>& light, const Vec3<T>& p, Vec3<T>& l)
{
  if (!light.Positional)
  {
    l = -light.Direction;
    return T(1);
  }
  const Vec3<T> toLight = light.Position - p;
  const T d = glm::length(toLight);
  if (!(d > T(0)))
  {
    l = Vec3<T>(0);
    return T(0); // the point sits on the light: direction undefined, no contribution
  }
  l = toLight / d;
  return distanceAttenuation(light.Attenuation, d) * spotFactor(light, -l);
}

/// Unit vector from the point to the eye.
template <typename T>
inline Vec3<T> viewVector(const Viewer<T>& eye, const Vec3<T>& p)
{
  return eye.Local ? safeNormalize(eye.Position - p) : eye.Direction;
}

// ---------------------------------------------------------------------------------------------
// The equation.

/// Textbook Phong / Blinn-Phong at point p with unit normal n (n = 0 gives the ambient term only).
template <typename T>
inline Vec3<T> shade(const Material<T>& m, const Scene<T>& s, const Vec3<T>& p, const Vec3<T>& n)
{
  const Vec3<T> ambient = m.Ambient * s.AmbientLight * m.AmbientColor;
  const Vec3<T> kdCd = m.Diffuse * m.DiffuseColor;
  const Vec3<T> ksCs = m.Specular * m.SpecularColor;
  const bool wantSpecular = m.Specular != T(0); // no specular work when ks = 0
  const Vec3<T> v = wantSpecular ? viewVector(s.Eye, p) : Vec3<T>(0);

  Vec3<T> sum(0);
  for (std::size_t i = 0; i < s.NumberOfLights; ++i)
  {
    const Light<T>& light = s.Lights[i];
    Vec3<T> l;
    const T att = incidentLight(light, p, l);
    const T NoL = glm::dot(n, l);
    if (!(att > T(0)) || !(NoL > T(0)))
    {
      continue; // unlit side, outside the cone, or no light: neither diffuse nor specular
    }
    Vec3<T> term = kdCd * lambert(NoL);
    if (wantSpecular)
    {
      const T spec = s.Model == SpecularModel::Phong ? phongSpecular(n, l, v, NoL, m.SpecularPower)
                                                     : blinnPhongSpecular(n, l, v, m.SpecularPower);
      term += ksCs * spec;
    }
    sum += att * light.Color * term;
  }
  return ambient + sum;
}

/// shadeVTK()'s headlight-only shortcut: diffuse max(1e-6, N·z), specular diffuse^n. What does
/// not depend on the point is computed once, so one object can shade many points.
template <typename T>
struct VTKHeadlight
{
  VTKHeadlight(const Material<T>& m, const Scene<T>& s)
    : Ambient(m.Ambient * m.AmbientColor)
    , KdCd(m.Diffuse * m.DiffuseColor)
    , KsCs(m.Specular * m.SpecularColor)
    , LightColor(s.Lights[0].Color)
    , Axis(s.Eye.Direction)
    , Specular(m.Specular != T(0))
    , Shininess(m.SpecularPower)
  {
  }
  /// The same light and material for another scalar type (say, broadcast to Float4 lanes).
  template <typename S>
  explicit VTKHeadlight(const VTKHeadlight<S>& h)
    : Ambient(h.Ambient)
    , KdCd(h.KdCd)
    , KsCs(h.KsCs)
    , LightColor(h.LightColor)
    , Axis(h.Axis)
    , Specular(h.Specular)
    , Shininess(h.Shininess)
  {
  }
  Vec3<T> operator()(const Vec3<T>& n) const
  {
    const T NoZ = glm::dot(n, this->Axis);
    const T df = select(NoZ > T(1e-6), NoZ, T(1e-6));
    const T sf = this->Specular ? this->Shininess(df) : T(0); // none when ks = 0
    return this->Ambient + this->LightColor * (df * this->KdCd + sf * this->KsCs);
  }
  Vec3<T> Ambient, KdCd, KsCs, LightColor, Axis;
  bool Specular;
  Power<T> Shininess;
};

template <typename T>
inline Vec3<T> shadeVTKHeadlight(const Material<T>& m, const Scene<T>& s, const Vec3<T>& n)
{
  return VTKHeadlight<T>(m, s)(n);
}

/// shadeVTK() with its lights: sign(df)-gated diffuse, Phong specular with VTK's 1e-5 floor.
template <typename T>
inline Vec3<T> shadeVTKLights(
  const Material<T>& m, const Scene<T>& s, const Vec3<T>& p, const Vec3<T>& n)
{
  const Vec3<T> ambient = m.Ambient * m.AmbientColor;
  const Vec3<T> kdCd = m.Diffuse * m.DiffuseColor;
  const Vec3<T> ksCs = m.Specular * m.SpecularColor;
  const bool wantSpecular = m.Specular != T(0); // no specular work when ks = 0
  // Per-point eye vector, as VTK's shader; only the specular term needs it.
  const Vec3<T> v = wantSpecular ? safeNormalize(s.Eye.Position - p) : Vec3<T>(0);
  Vec3<T> diffuse(0), specular(0);
  for (std::size_t i = 0; i < s.NumberOfLights; ++i)
  {
    const Light<T>& light = s.Lights[i];
    Vec3<T> l;
    const T att = incidentLight(light, p, l);
    const T dfRaw = att * glm::dot(n, l);
    const T df = dfRaw > T(0) ? dfRaw : T(0);
    if (!(df > T(0)))
    {
      continue; // sign(df) = 0
    }
    diffuse += df * light.Color;
    if (wantSpecular)
    {
      const T RoV = glm::dot(reflectAbout(l, n, glm::dot(n, l)), v);
      specular +=
        att * powNonNegative(RoV > T(1e-5) ? RoV : T(1e-5), m.SpecularPower) * light.Color;
    }
  }
  return ambient + diffuse * kdCd + specular * ksCs;
}

/// Whether shadeVTK() takes VTK's one-headlight shortcut (VTKHeadlight) for this scene.
template <typename T>
inline bool usesVTKHeadlight(const Scene<T>& s)
{
  return s.VTKHeadlightOnly && s.NumberOfLights == 1;
}

/// What VTK 9.2's OpenGL2 shader computes (vtkOpenGLPolyDataMapper::ReplaceShaderLight), for
/// image comparison. Differences from shade(): no Ia; the headlight-only shortcut (diffuse
/// max(1e-6, N·z), specular diffuse^n against the view axis z); otherwise sign(df)-gated Phong
/// against the per-point eye vector with VTK's floor of 1e-5 on R·V; n is assumed already
/// flipped for back faces by the caller, as gl_FrontFacing does. No clamping (the framebuffer
/// clamps).
template <typename T>
inline Vec3<T> shadeVTK(const Material<T>& m, const Scene<T>& s, const Vec3<T>& p, const Vec3<T>& n)
{
  if (usesVTKHeadlight(s))
  {
    return shadeVTKHeadlight(m, s, n);
  }
  return shadeVTKLights(m, s, p, n);
}

/// Whether the equation reads the surface point at all: VTK's headlight-only shortcut does not,
/// so a caller can skip computing (interpolating) positions.
template <typename T>
inline bool readsPosition(bool vtkCompatible, const Scene<T>& s)
{
  return !(vtkCompatible && usesVTKHeadlight(s));
}

/// Either equation, picked at run time (filters and the render pass call this one).
template <typename T>
inline Vec3<T> evaluate(
  bool vtkCompatible, const Material<T>& m, const Scene<T>& s, const Vec3<T>& p, const Vec3<T>& n)
{
  return vtkCompatible ? shadeVTK(m, s, p, n) : shade(m, s, p, n);
}

/// 8-bit colour as an OpenGL framebuffer stores it: clamp to [0,1], scale in float, round to
/// nearest even (what Mesa llvmpipe does: 0.3f -> 76, 0.1f -> 26).
template <typename T>
inline unsigned char toByte(T c)
{
  const float clamped = c > T(0) ? (c < T(1) ? static_cast<float>(c) : 1.0f) : 0.0f; // NaN -> 0
  // Adding and subtracting 2^23 rounds 0 <= r < 2^23 to an integer under the default IEEE
  // rounding (nearest, ties to even): no branch, no library call. Needs no -ffast-math.
  const float r = clamped * 255.0f;
  const float rounded = (r + 8388608.0f) - 8388608.0f;
  return static_cast<unsigned char>(static_cast<int>(rounded));
}

} // namespace phong
