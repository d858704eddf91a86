// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongActorDraw.h
 * \brief One draw of the software pass: its matrices, scalar colours, buffers and vertex stage.
 *
 * Private to PhongShading::Rendering (not installed). vtkPhongSoftwareRenderer gathers the
 * draws (vtkPhongDrawList.h) and runs, for each, ActorDraw's steps in order: Cull(),
 * MarkNeeded(), Decide() (ADAPTIVE), LightVertices() / LightFaces(), then the rasteriser with
 * Shader().
 */
#ifndef vtkPhongActorDraw_h
#define vtkPhongActorDraw_h

#include "BackFaceCones.h"
#include "Rasterizer.h"
#include "vtkPhongAdaptiveRefinement.h"
#include "vtkPhongBlockLights.h"
#include "vtkPhongMeshCache.h"
#include "vtkPhongPassShading.h"
#include "vtkPhongSoftwareRenderer.h"
#include "vtkPhongSurfaceEdges.h"

#include "vtkType.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <vector>

class vtkDataArray;
class vtkMapper;
class vtkPolyData;
class vtkProperty;

namespace phong
{
namespace pass
{
using raster::Options;
using raster::Triangle;

/// What every draw of a frame shares: the camera (world coordinates, double) and the lighting
/// frame's origin, the eye: lights, viewer and lit points are all relative to it.
struct Frame
{
  glm::dmat4 ViewProjection{ 1.0 };
  glm::dmat3 ViewRotation{ 1.0 }; ///< world → view directions (the view matrix's rotation)
  glm::dvec3 Origin{ 0.0 };
  bool Parallel = false;
  glm::dvec3 Eye{ 0.0 };       ///< world position of the eye
  glm::dvec3 Direction{ 0.0 }; ///< of projection: from the eye into the scene
};

/// One draw's matrices. Composed in double with the mesh centre folded in, then rounded: the
/// float points are small (relative to the centre), so are the results.
struct Transforms
{
  glm::dmat4 Model{ 1.0 }, MVP{ 1.0 }; ///< object → world and → clip (absolute, double)
  glm::mat4 ToClip{ 1.f };             ///< centred object → clip
  glm::mat4 ToLighting{ 1.f };         ///< centred object → lighting frame
  glm::mat3 Normal{ 1.f };             ///< object → world normals (inverse transpose)

  Transforms(const glm::dmat4& model, const MeshCache& mesh, const Frame& frame);
};

/// The mapper's scalar colours (vtkMapper::MapScalars): RGBA bytes per point or cell, one
/// colour for all (field data at FieldDataTupleId), or texture coordinates per point into the
/// mapper's colour texture (InterpolateScalarsBeforeMapping); or none.
struct ScalarColors
{
  const unsigned char* RGBA = nullptr;
  int Stride = 0, CellFlag = 0;
  vtkIdType FieldTuple = -1;        ///< field data: every cell takes this tuple's colour
  const float* TexCoords = nullptr; ///< 2 per point: (s, t) into Texture
  ColorTexture Texture;
  /// The mapper's array the colours (or texels) point into, for caching what is derived from it.
  vtkDataArray* Source = nullptr;
  /// With a texture: operator() gives the coordinates (s, t, 0) for the shader to look up per
  /// pixel (as VTK does), else the texel at the vertex.
  bool PerPixel = true;

  /// Maps as vtkOpenGLPolyDataMapper does (MapScalars(1.0)): the colours' own alpha, which the
  /// actor's opacity then multiplies.
  ScalarColors(vtkMapper* mapper, vtkPolyData* pd);
  bool Any() const { return this->RGBA || this->TexCoords; }
  /// Some colour of `pd`'s has alpha below 1 (VTK would then draw the actor translucent).
  bool Translucent(vtkPolyData* pd) const;
  Vec3 operator()(vtkIdType i) const
  {
    if (this->TexCoords)
    {
      const Vec3 st(this->TexCoords[2 * i], this->TexCoords[2 * i + 1], 0.f);
      return this->PerPixel ? st : this->Texture(st);
    }
    if (!this->RGBA)
    {
      return Vec3(1.f);
    }
    const unsigned char* c =
      this->RGBA + this->Stride * (this->FieldTuple >= 0 ? this->FieldTuple : i);
    return this->Stride < 3 ? Vec3(c[0] / 255.f) : Vec3(c[0], c[1], c[2]) / 255.f;
  } /// The colour's opacity (1 without alpha); with a texture, of the texel at the vertex (the
  /// shader looks it up per pixel instead).
  float Alpha(vtkIdType i) const
  {
    if (this->TexCoords)
    {
      return this->Texture.Alpha(Vec3(this->TexCoords[2 * i], this->TexCoords[2 * i + 1], 0.f));
    }
    if (!this->RGBA || (this->Stride != 2 && this->Stride != 4))
    {
      return 1.f;
    }
    const vtkIdType t = this->FieldTuple >= 0 ? this->FieldTuple : i;
    return this->RGBA[this->Stride * t + this->Stride - 1] / 255.f;
  }
};

/// The per-draw buffers, kept between draws (no reallocation per frame).
struct DrawBuffers
{
  VertexOutputs Out;
  std::vector<Triangle> Triangles;
  std::vector<Vec3> FaceColors;
  std::vector<std::uint8_t> SkipBlocks;
  std::vector<std::uint8_t> Needed;     ///< faces (flat) or points (Gouraud) a drawn triangle uses
  std::vector<std::uint8_t> TriangleOK; ///< ADAPTIVE: per triangle, an AdaptiveState
  AdaptiveRefinement Refined;           ///< ADAPTIVE: the refined triangles' parts
  BlockLights Lights;                   ///< PHONG: the lights of each block's fragments
  SurfaceEdges Edges;                   ///< EdgeVisibility: the widened triangles' edges
  std::vector<float> FaceAlpha;         ///< translucent colours, flat: each face's opacity
};

template <typename F>
void ParallelFor(std::size_t n, F&& f)
{
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
      {
        f(i);
      }
    });
}
/// One actor's draw, in the order it happens: Cull(), MarkNeeded(), LightVertices() or
/// LightFaces() (whichever the mode reads), then the rasteriser with Shader().
struct ActorDraw
{
  DrawBuffers& In;
  const MeshCache& Mesh;
  const Transforms& T;
  const ActorLighting& Lighting;
  const ScalarColors& Colors;
  int Mode;
  bool Shared;          ///< one vertex per point (every attribute per point), else per corner
  std::size_t Vertices; ///< of the draw
  Options Raster;
  /// Phong with shared vertices and no point normals: the mesh's per-triangle normals (the
  /// draw's triangles are then Mesh.SharedByTriangle(): a fragment's Face is its triangle).
  const Vec3* TriangleNormals = nullptr;
  /// PHONG with lights per block (In.Lights): some left out, or shaped lights' paths decided.
  bool LightsCulled = false;
  /// The draw's triangles carry their own index as face id (Mesh.SharedByTriangle(), or the
  /// corners' triangles): per-triangle normals and per-block lights are looked up by it.
  /// EdgeVisibility: drawn per corner, widened (In.Edges).
  bool EdgesOn = false;
  /// Translucent colours: this draw writes each fragment's colour opacity (Out.Alpha, or
  /// In.FaceAlpha when flat), not its colour.
  bool AlphaPass = false;
  float AlphaScale = 1.f; ///< the alpha pass: the actor's opacity
  /// ADAPTIVE: parts of triangles covering at least this many pixels are decided on their own
  /// (0: whole triangles only), in a viewport of this size.
  double AdaptivePartPixels = 0;
  int ViewportWidth = 0, ViewportHeight = 0;
  bool FaceIsTriangle() const
  {
    return this->TriangleNormals || this->LightsCulled || this->EdgesOn ||
      this->Mode == ADAPTIVE; // ADAPTIVE decides per triangle
  }
  /// Leaves out of each block the lights that cannot reach it (`cull`: CullLights) and decides
  /// the shaped lights' paths per block (call after Cull()).
  void CullLights(vtkDataArray* pointNormals, bool cull);

  /// Back faces the surface hides (and the property's culling): culled, and blocks of them
  /// facing away not even read.
  void Cull(
    const Frame& frame, const vtkPhongSoftwareRenderer::Settings& settings, vtkProperty* property);
  /// Flat and Gouraud light faces or points before the draw: with blocks skipped, only those a
  /// triangle outside the skipped blocks uses (a hidden face's colour is never read).
  void MarkNeeded();
  void MarkBackFacingBlocks(const Frame& frame);
  /// The blocks Cull() skips whole (not even read): SkipBlocks holds 1 for a block facing away
  /// from the eye, OutsideTheView for one beyond a plane of the view frustum.
  static constexpr std::uint8_t OutsideTheView = 2;
  struct SkippedBlocks
  {
    std::size_t FacingAway = 0, OutsideTheView = 0, Triangles = 0;
  };
  SkippedBlocks CountSkippedBlocks() const;
  void MarkBlocksOutsideTheView();
  bool IsNeeded(std::size_t i) const { return this->In.Needed.empty() || this->In.Needed[i]; }

  bool BackFaces() const { return !this->Raster.CullBackFaces; } // else no back-side lighting
  bool PerVertexColor() const
  {
    return this->Mode == GOURAUD || this->Mode == ADAPTIVE ||
      (this->Mode == PHONG && this->Lighting.ScalarColors);
  }
  bool PerPixel() const { return this->Mode == PHONG || this->Mode == ADAPTIVE; }
  /// Light evaluations of the vertex stage (Gouraud's points or corners, flat's faces; both
  /// sides unless back faces are culled) whose specular term is not computed (ks = 0).
  std::size_t VertexStageSpecularSkips() const
  {
    if (!this->Lighting.SkipsSpecular() || this->Mode == PHONG ||
      (this->Mode == FLAT && this->AlphaPass))
    {
      return 0;
    }
    const std::size_t lights = this->Lighting.LightsEvaluated(*this->Lighting.Scene, nullptr);
    const std::size_t perElement = (this->Lighting.Front.Specular == 0.f ? lights : 0) +
      (this->BackFaces() && this->Lighting.Back.Specular == 0.f ? lights : 0);
    const std::vector<std::uint8_t>& needed = this->In.Needed;
    const std::size_t elements = !needed.empty() && (this->Mode == FLAT || this->Shared)
      ? static_cast<std::size_t>(std::count(needed.begin(), needed.end(), 1))
      : (this->Mode == FLAT ? this->Mesh.CellOf.size() : this->Vertices);
    return elements * perElement;
  }

  void LightVertices(vtkDataArray* pointNormals);
  void LightFaces();
  void Decide(double tolerance, vtkPhongSoftwareRenderer::Report& report);
  /// ADAPTIVE's sample (vtkPhongAdaptiveDecision.cxx): the share of the drawn area that would
  /// be interpolated, that area (pixels, hidden parts included), and per drawn triangle the
  /// bound evaluations and the interpolated parts (three lit corners each) a decision takes.
  struct AdaptiveSample
  {
    double Share = 0, AreaPixels = 0, BoundsPerTriangle = 0, PartsPerTriangle = 0;
  };
  AdaptiveSample SampleDecision(double tolerance) const;
  PassShader Shader() const;
};

/// Ambient, diffuse, specular: the property's coefficients and colours.
phong::Material<float> MaterialOf(vtkProperty* p);
/// The shading an actor gets (VTKCompatible: VTK's per-fragment "Gouraud").
int ShadingOf(vtkProperty* property, const vtkPhongSoftwareRenderer::Settings& settings);

} // namespace pass
} // namespace phong

#endif
