#include "vtkPhongSoftwareRenderer.h"

#include "BackFaceCones.h"
#include "PhongLighting.h"
#include "vtkPhongAdaptiveBound.h"
#include "vtkPhongMeshCache.h"
#include "vtkPhongPassShading.h"
#include "vtkPhongScene.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <map>

namespace
{
using namespace phong::raster;
using namespace phong::pass;
using Clock = std::chrono::steady_clock;

glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c); // VTK is row-major, GLM column-major
    }
  }
  return g;
}

glm::dmat4 Translation(const glm::dvec3& t)
{
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

Vec3 ToVec(const double* v)
{
  return { float(v[0]), float(v[1]), float(v[2]) };
}

phong::Material<float> MaterialOf(vtkProperty* p)
{
  phong::Material<float> m;
  m.Ambient = float(p->GetAmbient());
  m.Diffuse = float(p->GetDiffuse());
  m.Specular = float(p->GetSpecular());
  m.SpecularPower = float(p->GetSpecularPower());
  m.AmbientColor = ToVec(p->GetAmbientColor());
  m.DiffuseColor = ToVec(p->GetDiffuseColor());
  m.SpecularColor = ToVec(p->GetSpecularColor());
  return m;
}

/// What every draw of a frame shares: the camera (world coordinates, double) and the lighting
/// frame's origin, the eye: lights, viewer and lit points are all relative to it.
struct Frame
{
  glm::dmat4 ViewProjection{ 1.0 };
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

  Transforms(vtkActor* actor, const MeshCache& mesh, const Frame& frame)
    : Model(ToGlm(actor->GetMatrix()))
    , MVP(frame.ViewProjection * Model)
    , ToClip(MVP * Translation(mesh.Centre))
    , ToLighting(Translation(-frame.Origin) * Model * Translation(mesh.Centre))
    , Normal(glm::transpose(glm::inverse(glm::dmat3(Model))))
  {
  }
};

/// The mapper's scalar colours (point or cell), RGBA bytes, or none.
struct ScalarColors
{
  const unsigned char* RGBA = nullptr;
  int Stride = 0, CellFlag = 0;

  ScalarColors(vtkActor* actor, vtkPolyData* pd)
  {
    vtkMapper* mapper = actor->GetMapper();
    vtkUnsignedCharArray* colors = mapper->GetScalarVisibility()
      ? mapper->MapScalars(pd, actor->GetProperty()->GetOpacity(), this->CellFlag)
      : nullptr;
    if (colors && this->CellFlag <= 1) // field-data colouring: not supported, property colours
    {
      this->RGBA = colors->GetPointer(0);
      this->Stride = colors->GetNumberOfComponents();
    }
  }
  Vec3 operator()(vtkIdType i) const
  {
    if (!this->RGBA)
    {
      return Vec3(1.f);
    }
    const unsigned char* c = this->RGBA + this->Stride * i;
    return Vec3(c[0], c[1], c[2]) / 255.f;
  }
};

/// The per-draw buffers, kept between draws (no reallocation per frame).
struct DrawBuffers
{
  VertexOutputs Out;
  std::vector<Triangle> Triangles;
  std::vector<Vec3> FaceColors;
  std::vector<std::uint8_t> SkipBlocks;
  std::vector<std::uint8_t> Needed; ///< faces (flat) or points (Gouraud) a drawn triangle uses
  std::vector<std::uint8_t> TriangleOK,
    FaceOK; ///< ADAPTIVE: within the tolerance (per triangle, per face)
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
} // namespace

//------------------------------------------------------------------------------
struct vtkPhongSoftwareRenderer::Internals
{
  Framebuffer FB;
  Rasterizer Raster;
  DrawBuffers Buffers;
  std::map<vtkPolyData*, MeshCache> Meshes;

  const MeshCache& Mesh(vtkPolyData* pd, double& prepareMs)
  {
    MeshCache& c = this->Meshes[pd];
    if (c.MTime == pd->GetMTime() && c.MTime != 0)
    {
      return c;
    }
    const auto start = Clock::now();
    c.Build(pd);
    prepareMs += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return c;
  }

  void DrawActor(vtkActor* actor, vtkPolyData* pd, const Frame& frame,
    const phong::Scene<float>& scene, bool twoSided, const Settings& settings, Report& report);
};

namespace
{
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

  /// Back faces the surface hides: culled, and blocks of them facing away not even read.
  void Cull(const Frame& frame, const vtkPhongSoftwareRenderer::Settings& settings)
  {
    const bool hidden =
      settings.SkipHiddenBackFaces && BackFacesHidden(this->Mesh, this->T.Model, this->T.MVP);
    this->Raster.CullBackFaces = settings.CullBackFaces || hidden;
    if (!hidden || this->Mesh.Cones.empty()) // (per-corner triangles keep Shared's order)
    {
      return;
    }
    // In the cones' frame: object space relative to the mesh centre. Exactness at the
    // silhouette does not matter there (the faces are hidden).
    const glm::dmat4 toObject = glm::inverse(this->T.Model);
    const glm::dvec3 eye = frame.Parallel
      ? glm::normalize(glm::dmat3(toObject) * frame.Direction)
      : glm::dvec3(toObject * glm::dvec4(frame.Eye, 1.0)) - this->Mesh.Centre;
    phong::raster::markBackFacingBlocks(this->Mesh.Cones, frame.Parallel, eye, this->In.SkipBlocks);
    this->Raster.SkipBlocks = this->In.SkipBlocks.data();
  }

  /// Flat and Gouraud light faces or points before the draw: with blocks skipped, only those a
  /// triangle outside the skipped blocks uses (a hidden face's colour is never read).
  void MarkNeeded()
  {
    std::vector<std::uint8_t>& needed = this->In.Needed;
    needed.clear();
    if (this->Mode == ADAPTIVE && this->Shared)
    {
      // Decided already: only the points of triangles drawn with Gouraud's colours are lit.
      needed.assign(this->Vertices, 0);
      for (std::size_t t = 0; t < this->Mesh.Shared.size(); ++t)
      {
        if (this->In.TriangleOK[t] == 1)
        {
          const Triangle& tri = this->Mesh.Shared[t];
          needed[tri.Index[0]] = needed[tri.Index[1]] = needed[tri.Index[2]] = 1;
        }
      }
      return;
    }
    if (!this->Raster.SkipBlocks || !this->Shared || this->Mode == PHONG)
    {
      return;
    }
    needed.assign(this->Mode == FLAT ? this->Mesh.CellOf.size() : this->Vertices, 0);
    for (std::size_t t = 0; t < this->Mesh.Shared.size(); ++t)
    {
      if (this->Raster.SkipBlocks[t >> Options::BlockShift])
      {
        t |= (std::size_t(1) << Options::BlockShift) - 1; // to the block's last triangle
        continue;
      }
      const Triangle& tri = this->Mesh.Shared[t];
      if (this->Mode == FLAT)
      {
        needed[static_cast<std::size_t>(tri.Face)] = 1;
      }
      else
      {
        needed[tri.Index[0]] = needed[tri.Index[1]] = needed[tri.Index[2]] = 1;
      }
    }
  }
  bool IsNeeded(std::size_t i) const { return this->In.Needed.empty() || this->In.Needed[i]; }

  bool BackFaces() const { return !this->Raster.CullBackFaces; } // else no back-side lighting
  bool PerVertexColor() const
  {
    return this->Mode == GOURAUD || this->Mode == ADAPTIVE ||
      (this->Mode == PHONG && this->Lighting.ScalarColors);
  }
  bool PerPixel() const { return this->Mode == PHONG || this->Mode == ADAPTIVE; }

  void LightVertices(vtkDataArray* pointNormals);
  void LightFaces();
  void Decide(double tolerance, vtkPhongSoftwareRenderer::Report& report);
  PassShader Shader() const;
};

/// Vertex i of the draw at input point `point`, with object-space normal `n` and colour.
void MakeVertex(
  const ActorDraw& d, std::size_t i, std::size_t point, const Vec3& n, const Vec3& color)
{
  VertexOutputs& out = d.In.Out;
  const glm::vec4 p(d.Mesh.Points[point], 1.f);
  if (!d.Shared)
  {
    out.Clip[i] = d.T.ToClip * p;
  }
  if (d.Mode != GOURAUD && d.Mode != ADAPTIVE)
  {
    if (d.PerVertexColor())
    {
      out.FrontColors[i] = color; // the scalar colour, lit per pixel
    }
    return; // flat and Phong light per face or per pixel
  }
  const Vec3 world = d.Lighting.ReadsPosition() ? Vec3(d.T.ToLighting * p) : Vec3(0.f);
  const Vec3 normal = phong::safeNormalize(d.T.Normal * n);
  out.FrontColors[i] = d.Lighting.Shade(world, normal, true, color);
  out.BackColors[i] = d.BackFaces() ? d.Lighting.Shade(world, normal, false, color) : Vec3(0.f);
}

/// The vertex stage: only what the mode reads. Clip positions per corner (shared vertices:
/// the rasteriser transforms the points), object-space points and normals per corner for
/// Phong without shared vertices, colours for Gouraud and for Phong's scalar colours.
void ActorDraw::LightVertices(vtkDataArray* pointNormals)
{
  const std::size_t nTriangles = this->Mesh.FaceOf.size();
  const bool perPixel = this->PerPixel();
  VertexOutputs& out = this->In.Out;
  out.Clip.resize(this->Shared ? 0 : this->Vertices);
  out.CornerPoints.resize(perPixel && !this->Shared ? this->Vertices : 0);
  out.CornerNormals.resize(perPixel && !this->Shared ? this->Vertices : 0);
  out.FrontColors.resize(this->PerVertexColor() ? this->Vertices : 0);
  out.BackColors.resize(this->Mode == GOURAUD || this->Mode == ADAPTIVE ? this->Vertices : 0);
  this->In.Triangles.resize(this->Shared ? 0 : nTriangles);
  const Vec3* P = this->Mesh.Points.data();
  const Vec3* N = this->Mesh.Normals.data();
  if (this->Shared && this->PerVertexColor()) // colours per point (lit for Gouraud); nothing else
  {
    ParallelFor(this->Vertices,
      [&](std::size_t i)
      {
        if (this->IsNeeded(i))
        {
          MakeVertex(*this, i, i,
            this->Mode == GOURAUD || this->Mode == ADAPTIVE ? N[i] : Vec3(0.f),
            this->Colors(static_cast<vtkIdType>(i)));
        }
      });
    return;
  }
  if (this->Shared)
  {
    return;
  }
  ParallelFor(nTriangles,
    [&](std::size_t t)
    {
      const std::int32_t face = this->Mesh.FaceOf[t];
      Triangle& tri = this->In.Triangles[t];
      tri.Face = face;
      const double* fn = &this->Mesh.Faces.Normals[3 * static_cast<std::size_t>(face)];
      for (int k = 0; k < 3; ++k)
      {
        const std::size_t point = this->Mesh.Corners[3 * t + k];
        const Vec3 n = pointNormals ? N[point] : Vec3(float(fn[0]), float(fn[1]), float(fn[2]));
        const Vec3 color = this->Colors(
          this->Colors.CellFlag == 1 ? this->Mesh.CellOf[face] : static_cast<vtkIdType>(point));
        tri.Index[k] = static_cast<std::uint32_t>(3 * t + k);
        MakeVertex(*this, 3 * t + k, point, n, color);
        if (perPixel)
        {
          out.CornerPoints[3 * t + k] = P[point];
          out.CornerNormals[3 * t + k] = n;
        }
      }
    });
}

/// Flat: one evaluation per face at its centroid (relative to the mesh centre, in double
/// before float); the back side's only when back faces can be seen.
void ActorDraw::LightFaces()
{
  const std::size_t nFaces = this->Mesh.CellOf.size();
  std::vector<Vec3>& faceColors = this->In.FaceColors;
  faceColors.resize(2 * nFaces);
  const bool position = this->Lighting.ReadsPosition();
  ParallelFor(nFaces,
    [&](std::size_t f)
    {
      if (!this->IsNeeded(f))
      {
        return;
      }
      const double* c = &this->Mesh.Faces.Centroids[3 * f];
      const double* n = &this->Mesh.Faces.Normals[3 * f];
      const glm::vec3 centred(glm::dvec3(c[0], c[1], c[2]) - this->Mesh.Centre);
      const Vec3 p = position ? Vec3(this->T.ToLighting * glm::vec4(centred, 1.f)) : Vec3(0.f);
      const Vec3 normal =
        phong::safeNormalize(this->T.Normal * Vec3(float(n[0]), float(n[1]), float(n[2])));
      Vec3 color = this->Colors.CellFlag == 1 ? this->Colors(this->Mesh.CellOf[f])
                                              : Vec3(this->Colors.RGBA ? 0.f : 1.f);
      if (this->Colors.CellFlag != 1 && this->Colors.RGBA)
      {
        // Point colours: their mean over the face (one colour per face, like its lighting).
        const long long b = this->Mesh.FaceOffsets[f], e = this->Mesh.FaceOffsets[f + 1];
        for (long long k = b; k < e; ++k)
        {
          color += this->Colors(this->Mesh.FacePoints[k]) / float(e - b);
        }
      }
      faceColors[2 * f] = this->Lighting.Shade(p, normal, true, color);
      faceColors[2 * f + 1] =
        this->BackFaces() ? this->Lighting.Shade(p, normal, false, color) : Vec3(0.f);
    });
}

/// ADAPTIVE: which faces Gouraud's colours may draw. A triangle qualifies when the bound of
/// vtkPhongAdaptiveBound.h for each side that can be seen is within the tolerance; a face when
/// all its triangles do. Triangles of skipped blocks are not examined (never drawn).
void ActorDraw::Decide(double tolerance, vtkPhongSoftwareRenderer::Report& report)
{
  const std::vector<Triangle>& triangles = this->Shared ? this->Mesh.Shared : this->In.Triangles;
  const std::size_t nt = triangles.size();
  std::vector<std::uint8_t>& ok = this->In.TriangleOK;
  ok.assign(nt, 0);
  const Vec3* P = this->Shared ? this->Mesh.Points.data() : this->In.Out.CornerPoints.data();
  const Vec3* N = this->Shared ? this->Mesh.Normals.data() : this->In.Out.CornerNormals.data();
  const glm::dmat4 toLighting(this->T.ToLighting);
  const glm::dmat3 normalMatrix(this->T.Normal);
  adaptive::Evaluator bound{ this->Lighting.Scene, this->Lighting.VTKCompatible, tolerance };
  const bool back = this->BackFaces();
  const bool lit = this->Lighting.Lighting;
  ParallelFor(nt,
    [&](std::size_t t)
    {
      if (this->Raster.SkipBlocks && this->Raster.SkipBlocks[t >> Options::BlockShift])
      {
        ok[t] = 2; // not drawn
        return;
      }
      if (!lit)
      {
        ok[t] = 1; // the unlit colour is constant
        return;
      }
      const Triangle& tri = triangles[t];
      glm::dvec3 p[3], m[3];
      for (int k = 0; k < 3; ++k)
      {
        p[k] = glm::dvec3(toLighting * glm::dvec4(glm::dvec3(P[tri.Index[k]]), 1.0));
        m[k] = normalMatrix * glm::dvec3(N[tri.Index[k]]);
      }
      adaptive::Patch patch;
      if (!adaptive::makePatch(p, m, patch))
      {
        return;
      }
      double error = bound(this->Lighting.Front, patch);
      if (back && error <= tolerance)
      {
        if (this->Lighting.TwoSided)
        {
          patch.N = patch.N.flipped();
        }
        error = std::max(error, bound(this->Lighting.Back, patch));
      }
      ok[t] = error <= tolerance ? 1 : 0;
    });
  std::vector<std::uint8_t>& face = this->In.FaceOK;
  face.assign(this->Mesh.CellOf.size(), 1);
  for (std::size_t t = 0; t < nt; ++t)
  {
    if (ok[t] == 2)
    {
      continue;
    }
    if (ok[t] == 1)
    {
      ++report.AdaptiveGouraudTriangles;
    }
    else
    {
      ++report.AdaptivePhongTriangles;
      face[static_cast<std::size_t>(triangles[t].Face)] = 0;
    }
  }
}

PassShader ActorDraw::Shader() const
{
  PassShader shader{ this->Mode, &this->Lighting, this->In.FaceColors.data(), &this->In.Out,
    nullptr, nullptr, this->T.ToLighting, this->T.Normal };
  if (this->PerPixel())
  {
    shader.Interpolated = this->In.FaceOK.data();
    shader.Points = this->Lighting.ReadsPosition()
      ? (this->Shared ? this->Mesh.Points.data() : this->In.Out.CornerPoints.data())
      : nullptr;
    shader.Normals = this->Shared ? this->Mesh.Normals.data() : this->In.Out.CornerNormals.data();
  }
  return shader;
}

/// The shading an actor gets. VTK's OpenGL2 lights "Gouraud" properties per fragment: with
/// VTKCompatible (and no override) they are drawn per pixel, as VTK draws them.
int ShadingOf(vtkProperty* property, const vtkPhongSoftwareRenderer::Settings& settings)
{
  if (settings.ShadingOverride >= 0)
  {
    return std::min(settings.ShadingOverride, static_cast<int>(ADAPTIVE));
  }
  const int mode = property->GetInterpolation();
  if (mode == VTK_GOURAUD && settings.VTKCompatible)
  {
    return PHONG;
  }
  return std::min(mode, static_cast<int>(PHONG)); // PBR and beyond: per pixel
}
} // namespace

vtkPhongSoftwareRenderer::vtkPhongSoftwareRenderer()
  : I(new Internals)
{
}

vtkPhongSoftwareRenderer::~vtkPhongSoftwareRenderer() = default;

const phong::raster::Framebuffer& vtkPhongSoftwareRenderer::GetFramebuffer() const
{
  return this->I->FB;
}

//------------------------------------------------------------------------------
void vtkPhongSoftwareRenderer::Internals::DrawActor(vtkActor* actor, vtkPolyData* pd,
  const Frame& frame, const phong::Scene<float>& scene, bool twoSided, const Settings& settings,
  Report& report)
{
  const auto t0 = Clock::now();
  const MeshCache& mesh = this->Mesh(pd, report.PrepareMs);
  report.SkippedFaces += mesh.NumberOfSkippedFaces;
  if (!mesh.Error.empty() || (mesh.Corners.empty() && mesh.NumberOfSkippedFaces == 0))
  {
    ++report.SkippedProps;
    if (report.SkipReason.empty())
    {
      report.SkipReason = "an actor's polydata cannot be drawn: " + mesh.Error;
    }
    return;
  }
  if (mesh.Corners.empty())
  {
    return; // every face touches a non-finite point
  }
  vtkProperty* property = actor->GetProperty();
  ActorLighting lighting;
  lighting.Front = MaterialOf(property);
  lighting.Back =
    actor->GetBackfaceProperty() ? MaterialOf(actor->GetBackfaceProperty()) : lighting.Front;
  lighting.Scene = &scene;
  lighting.Lighting = property->GetLighting();
  lighting.VTKCompatible = settings.VTKCompatible;
  lighting.TwoSided = twoSided;
  const ScalarColors colors(actor, pd);
  lighting.ScalarColors = colors.RGBA != nullptr;
  lighting.Prepare();

  int mode = ShadingOf(property, settings);
  if (mode == ADAPTIVE && (colors.RGBA || !(settings.AdaptiveTolerance > 0)))
  {
    // Scalar colours (Phong interpolates them and lights per pixel) and a zero tolerance:
    // per pixel everywhere, PHONG's image bit for bit.
    mode = PHONG;
    report.AdaptivePhongTriangles += mesh.FaceOf.size();
  }
  vtkDataArray* pointNormals = mode != FLAT ? pd->GetPointData()->GetNormals() : nullptr;
  // Shared vertices when every attribute is per point (flat shading reads none: its colours are
  // per face); else one vertex per triangle corner.
  const bool shared = mode == FLAT || (pointNormals && (!colors.RGBA || colors.CellFlag == 0));
  const Transforms transforms(actor, mesh, frame);
  ActorDraw draw{ this->Buffers, mesh, transforms, lighting, colors, mode, shared,
    shared ? mesh.Points.size() : 3 * mesh.FaceOf.size(), Options() };
  draw.Cull(frame, settings);
  if (mode == ADAPTIVE)
  {
    // Decide only where it can pay: many triangles per pixel → per pixel, no decision.
    std::size_t drawn = 0;
    const std::size_t nt = mesh.FaceOf.size();
    for (std::size_t b = 0; b << Options::BlockShift < nt; ++b)
    {
      if (!(draw.Raster.SkipBlocks && draw.Raster.SkipBlocks[b]))
      {
        drawn += std::min<std::size_t>(
          std::size_t(1) << Options::BlockShift, nt - (b << Options::BlockShift));
      }
    }
    if (double(drawn) >
      settings.AdaptiveMaxTrianglesPerPixel * double(this->FB.Width) * double(this->FB.Height))
    {
      mode = draw.Mode = PHONG;
      report.AdaptivePhongTriangles += drawn;
    }
  }
  auto decide = [&]()
  {
    const auto d0 = Clock::now();
    draw.Decide(settings.AdaptiveTolerance, report);
    report.AdaptiveDecisionMs +=
      std::chrono::duration<double, std::milli>(Clock::now() - d0).count();
  };
  if (mode == ADAPTIVE && shared)
  {
    decide(); // before lighting: only the points Gouraud's triangles use are lit
  }
  draw.MarkNeeded();
  draw.LightVertices(pointNormals);
  if (mode == FLAT)
  {
    draw.LightFaces();
  }
  if (mode == ADAPTIVE && !shared)
  {
    decide(); // reads the corners LightVertices() wrote
  }
  const auto t1 = Clock::now();
  const Vertices vertices = shared
    ? Vertices::FromPoints(mesh.Points.data(), draw.Vertices, transforms.ToClip)
    : Vertices::FromClip(this->Buffers.Out.Clip);
  PassShader shader = draw.Shader();
  std::atomic<std::size_t> gouraudPixels{ 0 }, phongPixels{ 0 };
  if (mode == ADAPTIVE)
  {
    shader.GouraudPixels = &gouraudPixels;
    shader.PhongPixels = &phongPixels;
  }
  const Statistics stats = this->Raster.draw(
    this->FB, vertices, shared ? mesh.Shared : this->Buffers.Triangles, shader, draw.Raster);
  report.AdaptiveGouraudPixels += gouraudPixels.load();
  report.AdaptivePhongPixels += phongPixels.load();
  if (mode == PHONG && settings.ShadingOverride == ADAPTIVE)
  {
    report.AdaptivePhongPixels += stats.Fragments; // ADAPTIVE fell back to PHONG
  }
  report.SetupMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
  report.RasterMs += std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
  report.Triangles += stats.TrianglesIn;
  report.Fragments += stats.Fragments;
  ++report.RenderedActors;
}

//------------------------------------------------------------------------------
vtkPhongSoftwareRenderer::Report vtkPhongSoftwareRenderer::Render(
  vtkRenderer* renderer, int width, int height, const Settings& settings)
{
  Report report;
  Internals& in = *this->I;
  Framebuffer::Planes planes;
  planes.Bytes = settings.Bytes;
  in.FB.resize(width, height, planes);
  in.FB.clear(ToVec(renderer->GetBackground()));
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = height > 0 ? double(width) / double(height) : 1.0;
  Frame frame;
  frame.ViewProjection = ToGlm(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  frame.Parallel = camera->GetParallelProjection() != 0;
  frame.Eye =
    glm::dvec3(camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2]);
  frame.Origin = frame.Eye;
  const double* dop = camera->GetDirectionOfProjection();
  frame.Direction = glm::dvec3(dop[0], dop[1], dop[2]);

  // Lights once per frame, as vtkRenderer places them, relative to the frame's origin (in
  // double, before float): a light 1e9 away or a scene 1e8 from the world origin keep float's
  // relative precision.
  std::vector<vtkLight*> on;
  vtkCollectionSimpleIterator lit;
  renderer->GetLights()->InitTraversal(lit);
  while (vtkLight* light = renderer->GetLights()->GetNextLight(lit))
  {
    if (light->GetSwitch())
    {
      on.push_back(light);
    }
  }
  std::vector<phong::Light<float>> lights;
  for (vtkLight* light : on)
  {
    const phong::Light<double> l = vtkPhongScene::ConvertLight(light, camera);
    phong::Light<float> f;
    f.Positional = l.Positional;
    f.Position = Vec3(l.Position - frame.Origin);
    f.Direction = Vec3(l.Direction);
    f.Color = Vec3(l.Color);
    f.Attenuation = Vec3(l.Attenuation);
    f.ConeAngle = float(l.ConeAngle);
    f.Exponent = float(l.Exponent);
    lights.push_back(f);
  }
  phong::Scene<float> scene;
  scene.Lights = lights.data();
  scene.NumberOfLights = lights.size();
  scene.AmbientLight = ToVec(renderer->GetAmbient());
  const phong::Viewer<double> eye = vtkPhongScene::ConvertCamera(camera, true);
  scene.Eye.Local = true;
  scene.Eye.Position = Vec3(eye.Position - frame.Origin);
  scene.Eye.Direction = Vec3(eye.Direction);
  scene.Model =
    settings.BlinnPhong ? phong::SpecularModel::BlinnPhong : phong::SpecularModel::Phong;
  scene.VTKHeadlightOnly =
    settings.VTKCompatible && vtkPhongScene::IsHeadlightOnly(on.data(), int(on.size()));

  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    if (!prop->GetVisibility())
    {
      continue;
    }
    auto* actor = vtkActor::SafeDownCast(prop);
    vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
    if (!actor || !mapper)
    {
      if (prop->IsA("vtkProp3D"))
      {
        ++report.SkippedProps;
        if (report.SkipReason.empty())
        {
          report.SkipReason =
            std::string("a ") + prop->GetClassName() + " is not a vtkActor with a mapper";
        }
      }
      continue; // 2D props are the overlay pass's
    }
    mapper->Update();
    auto* pd = vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0));
    if (!pd || !pd->GetPoints())
    {
      ++report.SkippedProps;
      if (report.SkipReason.empty())
      {
        vtkDataObject* input = mapper->GetInputDataObject(0, 0);
        report.SkipReason = std::string("a ") + (input ? input->GetClassName() : "missing") +
          " mapper input is not vtkPolyData (composite data is not supported)";
      }
      continue;
    }
    in.DrawActor(actor, pd, frame, scene, renderer->GetTwoSidedLighting() != 0, settings, report);
  }
  in.FB.finishClear(); // when nothing was drawn, the first draw having done it otherwise
  return report;
}
