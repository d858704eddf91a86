// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongActorDraw.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMapper.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

namespace phong
{
namespace pass
{
namespace
{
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
} // namespace

Transforms::Transforms(const glm::dmat4& model, const MeshCache& mesh, const Frame& frame)
  : Model(model)
  , MVP(frame.ViewProjection * Model)
  , ToClip(MVP * Translation(mesh.Centre))
  , ToLighting(Translation(-frame.Origin) * Model * Translation(mesh.Centre))
  , Normal(glm::transpose(glm::inverse(glm::dmat3(Model))))
{
}

ScalarColors::ScalarColors(vtkMapper* mapper, vtkPolyData* pd)
{
  vtkUnsignedCharArray* colors =
    mapper->GetScalarVisibility() ? mapper->MapScalars(pd, 1.0, this->CellFlag) : nullptr;
  vtkImageData* texture = mapper->GetScalarVisibility() ? mapper->GetColorTextureMap() : nullptr;
  vtkFloatArray* coords = mapper->GetColorCoordinates();
  if (!colors && texture && coords && coords->GetNumberOfTuples() >= pd->GetNumberOfPoints())
  {
    // MapScalars made texture coordinates instead (point scalars, interpolated before mapping).
    vtkDataArray* texels = texture->GetPointData()->GetScalars();
    auto* bytes = vtkUnsignedCharArray::SafeDownCast(texels);
    if (bytes && texture->GetDimensions()[1] == 2)
    {
      this->TexCoords = coords->GetPointer(0);
      this->Texture.Texels = bytes->GetPointer(0);
      this->Source = bytes;
      this->Texture.Width = texture->GetDimensions()[0];
      this->Texture.Components = bytes->GetNumberOfComponents();
      this->CellFlag = 0;
    }
    return;
  }
  if (!colors || colors->GetNumberOfTuples() == 0)
  {
    return;
  }
  this->RGBA = colors->GetPointer(0);
  this->Source = colors;
  this->Stride = colors->GetNumberOfComponents();
  if (this->CellFlag == 2) // field data: one tuple for everything, else a colour per cell
  {
    this->FieldTuple = mapper->GetFieldDataTupleId();
    this->CellFlag = 1;
  }
}

void ActorDraw::Cull(
  const Frame& frame, const vtkPhongSoftwareRenderer::Settings& settings, vtkProperty* property)
{
  const bool hidden =
    settings.SkipHiddenBackFaces && BackFacesHidden(this->Mesh, this->T.Model, this->T.MVP);
  this->Raster.CullBackFaces = settings.CullBackFaces || hidden || property->GetBackfaceCulling();
  this->Raster.CullFrontFaces = property->GetFrontfaceCulling() != 0;
  this->In.SkipBlocks.clear();
  if (hidden && !this->Mesh.Cones.empty()) // (per-corner triangles keep Shared's order)
  {
    this->MarkBackFacingBlocks(frame);
  }
  this->MarkBlocksOutsideTheView();
  this->Raster.SkipBlocks = this->In.SkipBlocks.empty() ? nullptr : this->In.SkipBlocks.data();
  // Shared vertices: the rasteriser projects only the points of the blocks it draws.
  this->Raster.BlockVertices =
    this->Shared && this->Raster.SkipBlocks ? this->Mesh.BlockVertices.data() : nullptr;
}

void ActorDraw::CullLights(vtkDataArray* pointNormals, bool cull)
{
  // The shortcut of VTK's lone headlight lights every point; one light per block changes
  // nothing in any case.
  const phong::Scene<float>& scene = *this->Lighting.Scene;
  this->LightsCulled = (this->Mode == PHONG || this->Mode == ADAPTIVE) && this->Lighting.Lighting &&
    !phong::usesVTKHeadlight(scene) && (scene.NumberOfLights > 0 || this->Lighting.Shapes) &&
    this->In.Lights.Build(this->Mesh.ShadingCones(pointNormals != nullptr), this->Lighting,
      this->T.ToLighting, this->T.Normal, this->Raster.SkipBlocks, cull, this->BackFaces());
}

/// Blocks whose bounds lie wholly beyond one plane of the view frustum draw no pixel: skipped
/// (a margin of 1e-5·|w| keeps blocks touching a plane).
void ActorDraw::MarkBlocksOutsideTheView()
{
  const std::size_t blocks = this->Mesh.BlockMin.size();
  std::vector<std::uint8_t>& skip = this->In.SkipBlocks;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    if (!skip.empty() && skip[b])
    {
      continue;
    }
    int outside = 0x3F; // bit per plane: every corner beyond it so far
    for (int corner = 0; corner < 8 && outside; ++corner)
    {
      const glm::vec3 p((corner & 1 ? this->Mesh.BlockMax : this->Mesh.BlockMin)[b].x,
        (corner & 2 ? this->Mesh.BlockMax : this->Mesh.BlockMin)[b].y,
        (corner & 4 ? this->Mesh.BlockMax : this->Mesh.BlockMin)[b].z);
      const glm::vec4 c = this->T.ToClip * glm::vec4(p, 1.f);
      const float m = 1e-5f * std::abs(c.w);
      outside &= (c.x > c.w + m) | (c.x < -c.w - m) << 1 | (c.y > c.w + m) << 2 |
        (c.y < -c.w - m) << 3 | (c.z > c.w + m) << 4 | (c.z < -c.w - m) << 5;
    }
    if (outside)
    {
      if (skip.empty())
      {
        skip.assign(blocks, 0);
      }
      skip[b] = OutsideTheView;
    }
  }
}

ActorDraw::SkippedBlocks ActorDraw::CountSkippedBlocks() const
{
  const std::size_t nt = this->Mesh.FaceOf.size(), block = std::size_t(1) << Options::BlockShift;
  SkippedBlocks s;
  for (std::size_t b = 0; this->Raster.SkipBlocks && b * block < nt; ++b)
  {
    const std::uint8_t why = this->Raster.SkipBlocks[b];
    s.Triangles += why ? std::min(block, nt - b * block) : 0;
    s.FacingAway += why != 0 && why != OutsideTheView;
    s.OutsideTheView += why == OutsideTheView;
  }
  return s;
}

void ActorDraw::MarkBackFacingBlocks(const Frame& frame)
{
  // In the cones' frame: object space relative to the mesh centre. Exactness at the
  // silhouette does not matter there (the faces are hidden).
  const glm::dmat4 toObject = glm::inverse(this->T.Model);
  const glm::dvec3 eye = frame.Parallel
    ? glm::normalize(glm::dmat3(toObject) * frame.Direction)
    : glm::dvec3(toObject * glm::dvec4(frame.Eye, 1.0)) - this->Mesh.Centre;
  phong::raster::markBackFacingBlocks(this->Mesh.Cones, frame.Parallel, eye, this->In.SkipBlocks);
}

void ActorDraw::MarkNeeded()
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

/// Vertex i of the draw at input point `point`, with object-space normal `n` and colour.
bool ScalarColors::Translucent(vtkPolyData* pd) const
{
  if (this->TexCoords)
  {
    const int c = this->Texture.Components;
    const std::size_t n = static_cast<std::size_t>(2 * this->Texture.Width);
    for (std::size_t i = 0; (c == 2 || c == 4) && i < n; ++i)
    {
      if (this->Texture.Texels[c * i + c - 1] < 255)
      {
        return true;
      }
    }
    return false;
  }
  if (!this->RGBA || (this->Stride != 2 && this->Stride != 4))
  {
    return false;
  }
  const vtkIdType n = this->FieldTuple >= 0 ? 1
    : this->CellFlag == 1                   ? pd->GetNumberOfCells()
                                            : pd->GetNumberOfPoints();
  const unsigned char* a =
    this->RGBA + this->Stride * (this->FieldTuple >= 0 ? this->FieldTuple : 0) + this->Stride - 1;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (a[this->Stride * i] < 255)
    {
      return true;
    }
  }
  return false;
}

static void MakeVertex(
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
  out.Alpha.resize(
    this->AlphaPass && this->Mode != FLAT && this->Colors.Any() ? this->Vertices : 0);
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
          if (!out.Alpha.empty())
          {
            out.Alpha[i] = this->Colors.Alpha(static_cast<vtkIdType>(i));
          }
        }
      });
    return;
  }
  if (this->Shared)
  {
    return;
  }
  // Without point normals VTK's shader takes each triangle's own plane (dFdx × dFdy), not the
  // polygon's: they differ on non-planar polygons (the mesh cache keeps them, built once).
  const Vec3* own = pointNormals ? nullptr : this->Mesh.TriangleNormals().data();
  ParallelFor(nTriangles,
    [&](std::size_t t)
    {
      const std::int32_t face = this->Mesh.FaceOf[t];
      Triangle& tri = this->In.Triangles[t];
      tri.Face = this->FaceIsTriangle() ? static_cast<std::int32_t>(t) : face;
      const std::uint32_t* c = &this->Mesh.Corners[3 * t];
      for (int k = 0; k < 3; ++k)
      {
        const std::size_t point = c[k];
        const Vec3 n = pointNormals ? N[point] : own[t];
        const vtkIdType colorId =
          this->Colors.CellFlag == 1 ? this->Mesh.CellOf[face] : static_cast<vtkIdType>(point);
        const Vec3 color = this->Colors(colorId);
        if (!out.Alpha.empty())
        {
          out.Alpha[3 * t + k] = this->Colors.Alpha(colorId);
        }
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
  this->In.FaceAlpha.resize(this->AlphaPass ? nFaces : 0);
  const bool position = this->Lighting.ReadsPosition();
  ParallelFor(nFaces,
    [&](std::size_t f)
    {
      if (!this->IsNeeded(f))
      {
        return;
      }
      Vec3 color = this->Colors.CellFlag == 1 ? this->Colors(this->Mesh.CellOf[f])
                                              : Vec3(this->Colors.Any() ? 0.f : 1.f);
      float alpha = this->AlphaPass && this->Colors.CellFlag == 1
        ? this->Colors.Alpha(this->Mesh.CellOf[f])
        : 1.f;
      if (this->Colors.CellFlag != 1 && this->Colors.Any())
      {
        // Point colours (and, for the alpha pass, opacities): their mean over the face (one
        // colour per face, like its lighting).
        const long long b = this->Mesh.FaceOffsets[f], e = this->Mesh.FaceOffsets[f + 1];
        alpha = this->AlphaPass ? 0.f : alpha;
        for (long long k = b; k < e; ++k)
        {
          color += this->Colors(this->Mesh.FacePoints[k]) / float(e - b);
          alpha +=
            this->AlphaPass ? this->Colors.Alpha(this->Mesh.FacePoints[k]) / float(e - b) : 0.f;
        }
      }
      if (this->AlphaPass)
      {
        this->In.FaceAlpha[f] = alpha;
        return; // the alpha pass reads no colour
      }
      const double* c = &this->Mesh.Faces.Centroids[3 * f];
      const double* n = &this->Mesh.Faces.Normals[3 * f];
      const glm::vec3 centred(glm::dvec3(c[0], c[1], c[2]) - this->Mesh.Centre);
      const Vec3 p = position ? Vec3(this->T.ToLighting * glm::vec4(centred, 1.f)) : Vec3(0.f);
      // VTK's flat shading takes the cell normals when the data has them.
      const Vec3 normal = phong::safeNormalize(this->T.Normal *
        (this->Mesh.CellNormals.empty() ? Vec3(float(n[0]), float(n[1]), float(n[2]))
                                        : this->Mesh.CellNormals[f]));
      faceColors[2 * f] = this->Lighting.Shade(p, normal, true, color);
      faceColors[2 * f + 1] =
        this->BackFaces() ? this->Lighting.Shade(p, normal, false, color) : Vec3(0.f);
    });
}

PassShader ActorDraw::Shader() const
{
  PassShader shader{ this->Mode, &this->Lighting, this->In.FaceColors.data(), &this->In.Out,
    nullptr, nullptr, this->T.ToLighting, this->T.Normal };
  shader.AlphaOnly = this->AlphaPass;
  shader.AlphaScale = this->AlphaScale;
  shader.FaceAlpha = this->AlphaPass && this->Mode == FLAT ? this->In.FaceAlpha.data() : nullptr;
  if (this->PerPixel())
  {
    shader.Interpolated = this->In.TriangleOK.data();
    shader.Refined = &this->In.Refined;
    shader.AdaptiveTriangles = this->Shared ? this->Mesh.Shared.data() : this->In.Triangles.data();
    shader.Points = this->Lighting.ReadsPosition()
      ? (this->Shared ? this->Mesh.Points.data() : this->In.Out.CornerPoints.data())
      : nullptr;
    shader.Normals = this->Shared ? this->Mesh.Normals.data() : this->In.Out.CornerNormals.data();
    shader.TriangleNormals = this->TriangleNormals;
    shader.Edges = this->EdgesOn ? &this->In.Edges : nullptr;
    if (this->LightsCulled)
    {
      shader.BlockScenes = this->In.Lights.Scenes.data();
      shader.SceneOfBlock = this->In.Lights.SceneOf.data();
      shader.BlockCulled = this->In.Lights.Culled.data();
      shader.BlockPaths = this->In.Lights.Paths.empty() ? nullptr : this->In.Lights.Paths.data();
    }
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

} // namespace pass
} // namespace phong
