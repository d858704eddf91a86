// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongPassShading.h
 * \brief The software pass's shading of one draw: an actor's lighting (ActorLighting), what
 *        its vertex stage produced (VertexOutputs) and the fragment shader (PassShader).
 *
 * Private to PhongShading::Rendering (not installed). Every position here is in the lighting
 * frame: world coordinates minus the frame's origin (the eye), in float. The numbers stay as
 * small as the scene seen from the eye, wherever the scene lies in world space, so positional
 * lights and the local viewer keep float's relative precision far from the origin.
 */
#ifndef vtkPhongPassShading_h
#define vtkPhongPassShading_h

#include "PhongLighting.h"
#include "Rasterizer.h"
#include "vtkPhongAdaptiveRefinement.h"
#include "vtkPhongPassLightShapes.h"
#include "vtkPhongSurfaceEdges.h"

#include <tbb/enumerable_thread_specific.h>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace phong
{
namespace pass
{
using raster::Fragment;
using raster::interpolate;
using Vec3 = phong::Vec3<float>;

/// Shading of one actor as its property and the pass's settings ask.
enum Mode
{
  FLAT = 0,
  GOURAUD = 1,
  PHONG = 2,
  ADAPTIVE =
    3 ///< per face: Gouraud's colours where a bound allows (vtkPhongAdaptiveBound.h), else PHONG
};

/// The lighting of one actor: both sides' materials, the scene, the model switches.
struct ActorLighting
{
  phong::Material<float> Front, Back;
  const phong::Scene<float>* Scene = nullptr; ///< the point lights
  /// The frame's shaped lights, added to the point equation's colour; null when there are none.
  const ShapeLights* Shapes = nullptr;
  bool Lighting = true, VTKCompatible = true, TwoSided = true, ScalarColors = false;

  /// Whether Shade() reads its point (else any point will do).
  bool ReadsPosition() const
  {
    return this->Lighting && phong::readsPosition(this->VTKCompatible, *this->Scene);
  }

  /// Whether a side's material has ks = 0, so that its specular terms are not computed.
  bool SkipsSpecular() const
  {
    return this->Lighting && (this->Front.Specular == 0.f || this->Back.Specular == 0.f);
  }

  /// VTK's one-headlight shortcut applies (its "light complexity 1", VTK's default scene): the
  /// per-pixel loop then uses phong::VTKHeadlight directly, inlined.
  bool HeadlightOnly() const
  {
    return this->Lighting && this->VTKCompatible && !this->ScalarColors &&
      phong::usesVTKHeadlight(*this->Scene);
  }

  /// VTK's headlight for each side, set up once per draw by Prepare() when HeadlightOnly().
  std::optional<phong::VTKHeadlight<float>> FrontHeadlight, BackHeadlight;
  void Prepare()
  {
    this->FrontHeadlight.reset();
    this->BackHeadlight.reset();
    if (this->HeadlightOnly())
    {
      this->FrontHeadlight.emplace(this->Front, *this->Scene);
      this->BackHeadlight.emplace(this->Back, *this->Scene);
    }
  }

  /// Colour of a surface point; `color` (scalar colour) replaces Ca and Cd when ScalarColors.
  Vec3 Shade(const Vec3& p, Vec3 n, bool front, const Vec3& color) const
  {
    return this->Shade(p, n, front, color, *this->Scene);
  }
  /// The same with a subset of the lights (vtkPhongBlockLights.h: those that reach the point)
  /// and the block's paths of the shaped lights (null: decided per evaluation).
  Vec3 Shade(const Vec3& p, Vec3 n, bool front, const Vec3& color, const phong::Scene<float>& scene,
    const ShapePaths* paths = nullptr) const
  {
    if (this->FrontHeadlight) // what Evaluate() computes then, without rebuilding the light
    {
      return front ? (*this->FrontHeadlight)(n) : (*this->BackHeadlight)(this->TwoSided ? -n : n);
    }
    const phong::Material<float>& side = front ? this->Front : this->Back;
    if (!this->ScalarColors)
    {
      return this->Evaluate(side, p, n, front, scene, paths);
    }
    phong::Material<float> m = side;
    m.AmbientColor = m.DiffuseColor = color;
    return this->Evaluate(m, p, n, front, scene, paths);
  }

  /// A surface with edges (vtkPhongSurfaceEdges.h): VTK's mix towards the edge colour by emix,
  /// ambient colour → edge colour, diffuse colour → 0, specular kept (emix 0: Shade()'s bits).
  Vec3 ShadeEdged(const Vec3& p, const Vec3& n, bool front, const Vec3& color,
    const phong::Scene<float>& scene, float emix, const Vec3& edgeColor,
    const ShapePaths* paths = nullptr) const
  {
    phong::Material<float> m = front ? this->Front : this->Back;
    if (this->ScalarColors)
    {
      m.AmbientColor = m.DiffuseColor = color;
    }
    m.AmbientColor = (1.f - emix) * (m.Ambient * m.AmbientColor) + emix * edgeColor;
    m.DiffuseColor = (1.f - emix) * (m.Diffuse * m.DiffuseColor);
    m.Ambient = m.Diffuse = 1.f;
    return this->Evaluate(m, p, n, front, scene, paths);
  }

  Vec3 Evaluate(const phong::Material<float>& m, const Vec3& p, Vec3 n, bool front) const
  {
    return this->Evaluate(m, p, n, front, *this->Scene);
  }
  Vec3 Evaluate(const phong::Material<float>& m, const Vec3& p, Vec3 n, bool front,
    const phong::Scene<float>& scene, const ShapePaths* paths = nullptr) const
  {
    if (!this->Lighting)
    {
      return m.Ambient * m.AmbientColor + m.Diffuse * m.DiffuseColor; // VTK's unlit colour
    }
    if (!front && this->TwoSided)
    {
      n = -n; // gl_FrontFacing == false
    }
    if (!this->Shapes)
    {
      return phong::evaluate(this->VTKCompatible, m, scene, p, n);
    }
    // The point lights (with the block's folded shapes), then the shapes evaluated here.
    const Vec3 c = phong::evaluate(this->VTKCompatible, m, scene, p, n);
    const bool none =
      paths && !paths->Evaluated && this->Shapes->Size() <= ShapeLights::MaxPerBlock;
    return none ? c : c + this->Shapes->Terms(m, p, n, paths);
  }

  /// Light evaluations at a point lit with `scene` and `paths` (a point light, a shape).
  std::size_t LightsEvaluated(const phong::Scene<float>& scene, const ShapePaths* paths) const
  {
    std::size_t shapes = this->Shapes ? this->Shapes->Size() : 0;
    if (paths) // the block's, and those beyond its masks (decided per evaluation)
    {
      shapes = paths->Evaluated + shapes - std::min(shapes, ShapeLights::MaxPerBlock);
    }
    return scene.NumberOfLights + shapes;
  }
};

/// The mapper's colour texture (InterpolateScalarsBeforeMapping, vtkMapper::MapScalarsToTexture):
/// one row of the lookup table's colours and one of its NaN colour, sampled as VTK's
/// vtkOpenGLTexture samples it (RepeatOff, no interpolation): the nearest texel, clamped.
struct ColorTexture
{
  const unsigned char* Texels = nullptr;
  int Width = 0, Components = 4;

  /// Colour at texture coordinates (st.x, st.y) (st.z unused).
  Vec3 operator()(const Vec3& st) const
  {
    const float s = std::isfinite(st.x) ? std::clamp(st.x, 0.f, 1.f) : 0.f;
    const int i = std::min(static_cast<int>(s * float(this->Width)), this->Width - 1);
    const int j = st.y >= 0.5f ? 1 : 0; // row 1: NaN (VTK writes t = 0.49 for numbers, 1 for NaN)
    const unsigned char* c =
      this->Texels + static_cast<std::size_t>(this->Components) * std::size_t(j * this->Width + i);
    return this->Components < 3 ? Vec3(c[0] / 255.f) : Vec3(c[0], c[1], c[2]) / 255.f;
  }
  /// The texel's opacity (1 without alpha), looked up as operator() looks up its colour.
  float Alpha(const Vec3& st) const
  {
    if (this->Components != 2 && this->Components != 4)
    {
      return 1.f;
    }
    const float s = std::isfinite(st.x) ? std::clamp(st.x, 0.f, 1.f) : 0.f;
    const int i = std::min(static_cast<int>(s * float(this->Width)), this->Width - 1);
    const int j = st.y >= 0.5f ? 1 : 0;
    return this->Texels[static_cast<std::size_t>(this->Components) *
               std::size_t(j * this->Width + i) +
             std::size_t(this->Components - 1)] /
      255.f;
  }
};

/// The vertex stage's outputs, one entry per vertex, each filled only when the mode reads it.
struct VertexOutputs
{
  std::vector<glm::vec4>
    Clip; ///< one vertex per corner only (shared: the rasteriser transforms the points)
  /// Phong with one vertex per corner: object-space positions and normals (with shared
  /// vertices the shader reads the mesh's own).
  std::vector<Vec3> CornerPoints, CornerNormals;
  std::vector<Vec3> FrontColors; ///< Gouraud: lit front colour; Phong: scalar colour
  std::vector<Vec3> BackColors;  ///< Gouraud: lit back colour
  std::vector<float> Alpha;      ///< translucent colours' opacity (the alpha pass)
};

/// Fragment shader of one draw: picks the face colour (flat), interpolates the vertex colour
/// (Gouraud) or evaluates the equation on the interpolated position and normal (Phong).
/// Phong interpolates object-space attributes and transforms them per pixel, as VTK's
/// shaders interpolate the unnormalised normalMatrix·normal: the vertex stage then only
/// projects, and vertices of hidden faces cost no lighting work.
struct PassShader
{
  int Mode;
  const ActorLighting* Lighting;
  const Vec3* FaceColors; ///< 2 per face: front, back
  const VertexOutputs* Out;
  const Vec3*
    Points; ///< Phong: positions relative to the mesh centre, null when the lighting reads none
  const Vec3* Normals;    ///< Phong: object-space normals
  glm::mat4 Model;        ///< mesh-centred object space → lighting frame (composed in double)
  glm::mat3 NormalMatrix; ///< its inverse transpose
  /// Scalar colours by texture: FrontColors hold texture coordinates, looked up per pixel.
  const ColorTexture* Texture = nullptr;
  /// Phong without point normals, with shared vertices: one normal per triangle (the fragment's
  /// Face is its triangle), taken as each of its vertices' normal, so the interpolation's bits
  /// are those of corners that all carry it.
  const Vec3* TriangleNormals = nullptr;
  /// PHONG with lights culled per block (vtkPhongBlockLights.h): per block, the scene of its
  /// front and back fragments (a fragment's Face is then its triangle), and per thread the
  /// light evaluations so left out.
  /// The alpha pass of translucent colours: each fragment's colour opacity, in all three
  /// channels (from the faces when flat, else the vertices, or the texture per pixel).
  bool AlphaOnly = false;
  float AlphaScale = 1.f; ///< the actor's opacity, multiplying the colours' (the alpha pass)
  const float* FaceAlpha = nullptr;
  /// A surface with edges: the widened corners' edge equations (a fragment's Face is then its
  /// triangle).
  const SurfaceEdges* Edges = nullptr;
  const phong::Scene<float>* BlockScenes = nullptr;
  const std::uint16_t* SceneOfBlock = nullptr;
  const std::uint32_t* BlockCulled = nullptr; ///< of each block scene: the lights it leaves out
  const ShapePaths* BlockPaths = nullptr;     ///< of each block scene, with shaped lights
  using Counts = tbb::enumerable_thread_specific<std::size_t>;
  Counts* CulledLightEvaluations = nullptr;
  /// Per-pixel light evaluations whose specular term is not computed (the fragment's side has
  /// ks = 0), counted per thread; set only when a side has ks = 0.
  Counts* SkippedSpecular = nullptr;
  /// ADAPTIVE: per triangle (a fragment's Face), its AdaptiveState; the refined triangles'
  /// parts, and the draw's triangles (the order of their vertices is the parts').
  const std::uint8_t* Interpolated = nullptr;
  const AdaptiveRefinement* Refined = nullptr;
  const raster::Triangle* AdaptiveTriangles = nullptr;
  /// ADAPTIVE: fragments drawn interpolated and per pixel, counted per thread (a shared atomic
  /// per batch bounced its cache line between the cores: ~1 ms a frame at 1080p).
  using PixelCounts = tbb::enumerable_thread_specific<std::array<std::size_t, 2>>;
  PixelCounts* AdaptivePixels = nullptr;

  /// ADAPTIVE: the fragment's interpolated colour when its triangle, or its part of it, is
  /// within the tolerance; false when it is shaded per pixel.
  bool AdaptiveColor(const Fragment& f, Vec3& color) const
  {
    const std::size_t t = static_cast<std::size_t>(f.Face);
    const std::uint8_t state = this->Interpolated[t];
    if (state == AdaptiveInterpolated)
    {
      color = this->Interpolate(f);
      return true;
    }
    return state == AdaptiveRefined &&
      this->Refined->Color(t, f, this->AdaptiveTriangles[t], color);
  }

  Vec3 Interpolate(const Fragment& f) const
  {
    return interpolate(f.Front ? this->Out->FrontColors.data() : this->Out->BackColors.data(), f);
  }

  Vec3 WorldPoint(const Fragment& f) const
  {
    return this->Points ? Vec3(this->Model * glm::vec4(interpolate(this->Points, f), 1.f))
                        : Vec3(0.f);
  }
  Vec3 WorldNormal(const Fragment& f) const
  {
    if (this->TriangleNormals)
    {
      const Vec3& n = this->TriangleNormals[static_cast<std::size_t>(f.Face)];
      return phong::safeNormalize(
        this->NormalMatrix * (f.Weight[0] * n + f.Weight[1] * n + f.Weight[2] * n));
    }
    return phong::safeNormalize(this->NormalMatrix * interpolate(this->Normals, f));
  }
  /// Counts the batch's per-pixel light evaluations without a specular term (ks = 0).
  void CountSkippedSpecular(const Fragment* f, int count) const
  {
    std::size_t skipped = 0;
    for (int j = 0; j < count; ++j)
    {
      const phong::Material<float>& side =
        f[j].Front ? this->Lighting->Front : this->Lighting->Back;
      if (side.Specular == 0.f)
      {
        skipped += this->SceneOfBlock
          ? this->Lighting->LightsEvaluated(this->SceneAt(f[j]), this->PathsAt(f[j]))
          : this->Lighting->LightsEvaluated(*this->Lighting->Scene, nullptr);
      }
    }
    if (skipped)
    {
      this->SkippedSpecular->local() += skipped;
    }
  }

  /// A batch: the mode's branch once; VTK's headlight then four fragments at a time.
  void shade(const Fragment* f, int count, Vec3* colors) const
  {
    if (this->Mode == ADAPTIVE && !this->AlphaOnly && !this->Edges)
    {
      // Its per-pixel fragments through PHONG's path, which counts their specular skips.
      this->ShadeAdaptive(f, count, colors);
      return;
    }
    if (this->SkippedSpecular && !this->AlphaOnly) // (set only for lit draws)
    {
      this->CountSkippedSpecular(f, count);
    }
    if (this->AlphaOnly || this->Edges || this->SceneOfBlock)
    {
      // One fragment at a time through operator() (opacities, edges, the block's lights, in
      // that order), counting the light evaluations left out and the shapes' paths.
      std::size_t culled = 0, point = 0, exact = 0;
      for (int j = 0; j < count; ++j)
      {
        colors[j] = (*this)(f[j]);
        if (this->SceneOfBlock && !this->AlphaOnly)
        {
          const std::size_t s = this->SceneIndex(f[j]);
          culled += this->BlockCulled[s];
          point += this->BlockPaths ? this->BlockPaths[s].PointCount : 0;
          exact += this->BlockPaths ? this->BlockPaths[s].ExactCount : 0;
        }
      }
      if (culled)
      {
        this->CulledLightEvaluations->local() += culled;
      }
      if (point + exact)
      {
        this->Lighting->Shapes->Count(point, exact);
      }
      return;
    }
    if (this->Mode != PHONG || !this->Lighting->FrontHeadlight)
    {
      for (int j = 0; j < count; ++j)
      {
        colors[j] = (*this)(f[j]);
      }
      return;
    }
    // Broadcast once a batch: the normal matrix and both sides' headlights, in lanes.
    const Headlight4 light{ phong::VTKHeadlight<phong::Float4>(*this->Lighting->FrontHeadlight),
      phong::VTKHeadlight<phong::Float4>(*this->Lighting->BackHeadlight),
      glm::mat<3, 3, phong::Float4>(this->NormalMatrix) };
    for (int j = 0; j < count; j += 4)
    {
      this->ShadeHeadlight4(f + j, std::min(4, count - j), light, colors + j);
    }
  }

  /// ADAPTIVE's batch: interpolated faces directly, the others gathered and shaded by PHONG's
  /// own path (so their bits are PHONG's).
  void ShadeAdaptive(const Fragment* f, int count, Vec3* colors) const
  {
    constexpr int batch = raster::Rasterizer::ShadeBatch;
    Fragment perPixel[batch];
    int where[batch];
    int n = 0;
    for (int j = 0; j < count; ++j)
    {
      if (!this->AdaptiveColor(f[j], colors[j]))
      {
        perPixel[n] = f[j];
        where[n++] = j;
      }
    }
    if (n > 0)
    {
      PassShader phong = *this;
      phong.Mode = PHONG;
      Vec3 shaded[batch];
      phong.shade(perPixel, n, shaded);
      for (int k = 0; k < n; ++k)
      {
        colors[where[k]] = shaded[k];
      }
    }
    if (this->AdaptivePixels)
    {
      std::array<std::size_t, 2>& counts = this->AdaptivePixels->local();
      counts[0] += static_cast<std::size_t>(count - n);
      counts[1] += static_cast<std::size_t>(n);
    }
  }

  struct Headlight4
  {
    phong::VTKHeadlight<phong::Float4> Front, Back;
    glm::mat<3, 3, phong::Float4> NormalMatrix;
  };

  /// operator() for up to four fragments of VTK's headlight scene, one per Float4 lane: the
  /// same interpolation, normal matrix, normalisation and phong::VTKHeadlight, lane by lane
  /// the operations (so the bits) of the scalar path.
  void ShadeHeadlight4(const Fragment* f, int lanes, const Headlight4& light, Vec3* colors) const
  {
    using phong::Float4;
    using Vec3x4 = phong::Vec3<Float4>;
    // Lanes built in registers from the four fragments; empty lanes repeat the last one.
    const Fragment& f0 = f[0];
    const Fragment& f1 = f[std::min(1, lanes - 1)];
    const Fragment& f2 = f[std::min(2, lanes - 1)];
    const Fragment& f3 = f[std::min(3, lanes - 1)];
    const bool isFront[4] = { f0.Front, f1.Front, f2.Front, f3.Front };
    auto lanesOf = [](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
    {
      return Vec3x4(
        Float4(a.x, b.x, c.x, d.x), Float4(a.y, b.y, c.y, d.y), Float4(a.z, b.z, c.z, d.z));
    };
    auto weight = [&](int v)
    { return Float4(f0.Weight[v], f1.Weight[v], f2.Weight[v], f3.Weight[v]); };
    Vec3x4 sum;
    if (this->TriangleNormals) // each vertex carries its triangle's normal: loaded once
    {
      const Vec3x4 t = lanesOf(this->TriangleNormals[static_cast<std::size_t>(f0.Face)],
        this->TriangleNormals[static_cast<std::size_t>(f1.Face)],
        this->TriangleNormals[static_cast<std::size_t>(f2.Face)],
        this->TriangleNormals[static_cast<std::size_t>(f3.Face)]);
      sum = weight(0) * t + weight(1) * t + weight(2) * t;
    }
    else // weight · object-space normal of each fragment's vertex v
    {
      auto term = [&](int v)
      {
        return weight(v) *
          lanesOf(this->Normals[f0.Index[v]], this->Normals[f1.Index[v]],
            this->Normals[f2.Index[v]], this->Normals[f3.Index[v]]);
      };
      sum = term(0) + term(1) + term(2);
    }
    // interpolate(), then glm's own mat3 · vec3 (WorldNormal()'s operations, in lanes).
    const Vec3x4 n = phong::safeNormalize(light.NormalMatrix * sum);
    const int fronts =
      (isFront[0] | isFront[1] << 1 | isFront[2] << 2 | isFront[3] << 3) & ((1 << lanes) - 1);
    const int all = (1 << lanes) - 1;
    // gl_FrontFacing == false: the flipped normal, the back material.
    auto backColor = [&]() { return light.Back(this->Lighting->TwoSided ? -n : n); };
    Vec3x4 c;
    if (fronts == all)
    {
      c = light.Front(n);
    }
    else if (fronts == 0)
    {
      c = backColor();
    }
    else
    {
      c = phong::select(
        phong::maskOf(isFront[0], isFront[1], isFront[2], isFront[3]), light.Front(n), backColor());
    }
    alignas(16) float rgb[3][4];
    c.x.store(rgb[0]);
    c.y.store(rgb[1]);
    c.z.store(rgb[2]);
    for (int k = 0; k < lanes; ++k)
    {
      colors[k] = Vec3(rgb[0][k], rgb[1][k], rgb[2][k]);
    }
  }

  Vec3 ScalarColor(const Fragment& f) const
  {
    if (!this->Lighting->ScalarColors)
    {
      return Vec3(1.f);
    }
    const Vec3 c = interpolate(this->Out->FrontColors.data(), f);
    return this->Texture ? (*this->Texture)(c) : c;
  }

  float FragmentAlpha(const Fragment& f) const
  {
    if (this->FaceAlpha)
    {
      return this->FaceAlpha[static_cast<std::size_t>(f.Face)];
    }
    if (this->Texture)
    {
      return this->Texture->Alpha(interpolate(this->Out->FrontColors.data(), f));
    }
    return this->Out->Alpha.empty() ? 1.f : interpolate(this->Out->Alpha.data(), f);
  }

  Vec3 EdgedColor(const Fragment& f) const
  {
    return this->Lighting->ShadeEdged(this->WorldPoint(f), this->WorldNormal(f), f.Front,
      this->ScalarColor(f), this->SceneOfBlock ? this->SceneAt(f) : *this->Lighting->Scene,
      this->Edges->Mix(f), this->Edges->Color, this->PathsAt(f));
  }

  /// The block scene of the fragment's block and side (with SceneOfBlock).
  std::size_t SceneIndex(const Fragment& f) const
  {
    const std::size_t block = static_cast<std::size_t>(f.Face) >> raster::Options::BlockShift;
    return this->SceneOfBlock[2 * block + (f.Front ? 0 : 1)];
  }
  const phong::Scene<float>& SceneAt(const Fragment& f) const
  {
    return this->BlockScenes[this->SceneIndex(f)];
  }
  /// The shaped lights' paths for the fragment (null: decided per evaluation).
  const ShapePaths* PathsAt(const Fragment& f) const
  {
    return this->BlockPaths && this->SceneOfBlock ? &this->BlockPaths[this->SceneIndex(f)]
                                                  : nullptr;
  }

  Vec3 operator()(const Fragment& f) const
  {
    if (this->AlphaOnly)
    {
      return Vec3(this->AlphaScale * this->FragmentAlpha(f));
    }
    switch (this->Mode)
    {
      case FLAT:
        return this->FaceColors[2 * static_cast<std::size_t>(f.Face) + (f.Front ? 0 : 1)];
      case GOURAUD:
        return this->Interpolate(f);
      case ADAPTIVE:
      {
        Vec3 interpolated;
        if (this->AdaptiveColor(f, interpolated))
        {
          return interpolated;
        }
      }
        [[fallthrough]];
      default:
        if (this->Edges)
        {
          return this->EdgedColor(f);
        }
        return this->Lighting->Shade(this->WorldPoint(f), this->WorldNormal(f), f.Front,
          this->ScalarColor(f), this->SceneOfBlock ? this->SceneAt(f) : *this->Lighting->Scene,
          this->PathsAt(f));
    }
  }
};

} // namespace pass
} // namespace phong

#endif
