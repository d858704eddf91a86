#include "vtkPhongSoftwareRenderer.h"

#include "BackFaceCones.h"
#include "MeshNormals.h"
#include "PhongLighting.h"
#include "vtkPhongFaceSet.h"
#include "vtkPhongScene.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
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
#include <optional>

namespace
{
using namespace phong::raster;
using Vec3 = phong::Vec3<float>;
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

/// The lighting of one actor: both sides' materials, the scene, the model switches.
struct ActorLighting
{
  phong::Material<float> Front, Back;
  const phong::Scene<float>* Scene = nullptr;
  bool Lighting = true, VTKCompatible = true, TwoSided = true, ScalarColors = false;

  /// Whether Shade() reads its point (else any point will do).
  bool ReadsPosition() const
  {
    return this->Lighting && phong::readsPosition(this->VTKCompatible, *this->Scene);
  }

  /// VTK's one-headlight shortcut applies (its "light complexity 1", VTK's default scene): the
  /// per-pixel loop then uses phong::VTKHeadlight directly, inlined.
  bool HeadlightOnly() const
  {
    return this->Lighting && this->VTKCompatible && !this->ScalarColors && phong::usesVTKHeadlight(*this->Scene);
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
    if (this->FrontHeadlight) // what Evaluate() computes then, without rebuilding the light
    {
      return front ? (*this->FrontHeadlight)(n) : (*this->BackHeadlight)(this->TwoSided ? -n : n);
    }
    const phong::Material<float>& side = front ? this->Front : this->Back;
    if (!this->ScalarColors)
    {
      return this->Evaluate(side, p, n, front);
    }
    phong::Material<float> m = side;
    m.AmbientColor = m.DiffuseColor = color;
    return this->Evaluate(m, p, n, front);
  }

  Vec3 Evaluate(const phong::Material<float>& m, const Vec3& p, Vec3 n, bool front) const
  {
    if (!this->Lighting)
    {
      return m.Ambient * m.AmbientColor + m.Diffuse * m.DiffuseColor; // VTK's unlit colour
    }
    if (!front && this->TwoSided)
    {
      n = -n; // gl_FrontFacing == false
    }
    return phong::evaluate(this->VTKCompatible, m, *this->Scene, p, n);
  }
};

/// The vertex stage's outputs, one entry per vertex, each filled only when the mode reads it.
struct VertexOutputs
{
  std::vector<glm::vec4> Clip; ///< one vertex per corner only (shared: the rasteriser transforms the points)
  /// Phong with one vertex per corner: object-space positions and normals (with shared
  /// vertices the shader reads the mesh's own).
  std::vector<Vec3> CornerPoints, CornerNormals;
  std::vector<Vec3> FrontColors; ///< Gouraud: lit front colour; Phong: scalar colour
  std::vector<Vec3> BackColors;  ///< Gouraud: lit back colour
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
  const Vec3* FaceColors;  ///< 2 per face: front, back
  const VertexOutputs* Out;
  const Vec3* Points;      ///< Phong: object-space positions, null when the lighting reads none
  const Vec3* Normals;     ///< Phong: object-space normals
  glm::mat4 Model;         ///< object → world
  glm::mat3 NormalMatrix;  ///< its inverse transpose

  Vec3 WorldPoint(const Fragment& f) const
  {
    return this->Points ? Vec3(this->Model * glm::vec4(interpolate(this->Points, f), 1.f)) : Vec3(0.f);
  }
  Vec3 WorldNormal(const Fragment& f) const
  {
    return phong::safeNormalize(this->NormalMatrix * interpolate(this->Normals, f));
  }

  /// A batch: the mode's branch once; VTK's headlight then four fragments at a time.
  void shade(const Fragment* f, int count, Vec3* colors) const
  {
    if (this->Mode != vtkPhongSoftwareRenderer::PHONG || !this->Lighting->FrontHeadlight)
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
    auto term = [&](int v) { // weight · object-space normal of each fragment's vertex v
      const Vec3 &a = this->Normals[f0.Index[v]], &b = this->Normals[f1.Index[v]],
                 &c = this->Normals[f2.Index[v]], &d = this->Normals[f3.Index[v]];
      return Float4(f0.Weight[v], f1.Weight[v], f2.Weight[v], f3.Weight[v]) *
        Vec3x4(Float4(a.x, b.x, c.x, d.x), Float4(a.y, b.y, c.y, d.y), Float4(a.z, b.z, c.z, d.z));
    };
    // interpolate(), then glm's own mat3 · vec3 (WorldNormal()'s operations, in lanes).
    const Vec3x4 n = phong::safeNormalize(light.NormalMatrix * (term(0) + term(1) + term(2)));
    const int fronts = (isFront[0] | isFront[1] << 1 | isFront[2] << 2 | isFront[3] << 3) & ((1 << lanes) - 1);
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
      c = phong::select(phong::maskOf(isFront[0], isFront[1], isFront[2], isFront[3]),
        light.Front(n), backColor());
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

  Vec3 operator()(const Fragment& f) const
  {
    switch (this->Mode)
    {
      case vtkPhongSoftwareRenderer::FLAT:
        return this->FaceColors[2 * static_cast<std::size_t>(f.Face) + (f.Front ? 0 : 1)];
      case vtkPhongSoftwareRenderer::GOURAUD:
        return interpolate(f.Front ? this->Out->FrontColors.data() : this->Out->BackColors.data(), f);
      default:
        return this->Lighting->Shade(this->WorldPoint(f), this->WorldNormal(f), f.Front,
          this->Lighting->ScalarColors ? interpolate(this->Out->FrontColors.data(), f) : Vec3(1.f));
    }
  }
};

/// Triangulated geometry of one polydata, kept while its MTime does not change.
struct MeshCache
{
  vtkMTimeType MTime = 0;
  std::vector<std::uint32_t> Corners; ///< 3 input point ids per triangle
  std::vector<std::int32_t> FaceOf;   ///< face (vtkPhongFaceSet order) of each triangle
  std::vector<vtkIdType> CellOf;      ///< input cell id of each face (for cell colours)
  std::vector<long long> FaceOffsets, FacePoints; ///< the faces' point ids (CSR)
  phong::FaceGeometry Faces;          ///< object-space face normals and centroids
  std::vector<Vec3> Points, Normals;  ///< object space, as floats (normals: if the data has them)
  std::vector<Triangle> Shared;       ///< the triangles over shared point ids
  std::vector<phong::raster::NormalCone> Cones; ///< of Shared's blocks, when ClosedOutward
  bool ClosedOutward = false;         ///< closed, consistently outward (see isClosedAndOutward)
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  std::string Error;
};

/// Back faces of a closed, outward surface are hidden when the whole surface lies beyond the
/// near plane (the eye is outside it and nothing is cut open) and the actor does not mirror it.
bool BackFacesHidden(const MeshCache& mesh, const glm::dmat4& model, const glm::dmat4& mvp)
{
  if (!mesh.ClosedOutward || glm::determinant(glm::dmat3(model)) <= 0.0)
  {
    return false;
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 p(mesh.Bounds[corner & 1], mesh.Bounds[2 + ((corner >> 1) & 1)],
      mesh.Bounds[4 + ((corner >> 2) & 1)], 1.0);
    const glm::dvec4 c = mvp * p;
    if (!(c.w > 0.0) || !(c.z > -c.w))
    {
      return false;
    }
  }
  return true;
}

/// The camera as back-face culling needs it, in world coordinates.
struct View
{
  bool Parallel = false;
  glm::dvec3 Position{ 0.0 };  ///< the eye
  glm::dvec3 Direction{ 0.0 }; ///< of projection: from the eye into the scene
};

template <typename F>
void ParallelFor(std::size_t n, F&& f)
{
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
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
  VertexOutputs Out;
  std::vector<Triangle> Triangles;
  std::vector<Vec3> FaceColors;
  std::map<vtkPolyData*, MeshCache> Meshes;

  const MeshCache& Mesh(vtkPolyData* pd, double& prepareMs)
  {
    MeshCache& c = this->Meshes[pd];
    if (c.MTime == pd->GetMTime() && c.MTime != 0)
    {
      return c;
    }
    const auto start = Clock::now();
    this->Rebuild(pd, c);
    prepareMs += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return c;
  }

  static void Rebuild(vtkPolyData* pd, MeshCache& c)
  {
    c = MeshCache();
    c.MTime = pd->GetMTime();
    vtkPhongFaceSet faces;
    if (!faces.Extract(pd, c.Error))
    {
      return;
    }
    const phong::PolygonMeshView& v = faces.View();
    phong::computeFaceGeometry(v, true, c.Faces);
    c.FaceOffsets.assign(v.Offsets, v.Offsets + v.NumberOfFaces + 1);
    c.FacePoints.assign(v.Connectivity, v.Connectivity + v.Offsets[v.NumberOfFaces]);
    for (std::size_t f = 0; f < v.NumberOfFaces; ++f)
    {
      const long long b = v.Offsets[f], n = v.Offsets[f + 1] - b;
      for (long long k = 1; k + 1 < n; ++k) // fan, as VTK's OpenGL mapper does for polygons
      {
        c.Corners.insert(c.Corners.end(), { std::uint32_t(v.Connectivity[b]),
          std::uint32_t(v.Connectivity[b + k]), std::uint32_t(v.Connectivity[b + k + 1]) });
        c.FaceOf.push_back(static_cast<std::int32_t>(f));
      }
      c.CellOf.push_back(faces.InputCell(static_cast<vtkIdType>(f)));
    }
    c.ClosedOutward = phong::isClosedAndOutward(v);
    pd->GetBounds(c.Bounds);
    c.Shared.resize(c.FaceOf.size());
    for (std::size_t t = 0; t < c.FaceOf.size(); ++t)
    {
      c.Shared[t] = { { c.Corners[3 * t], c.Corners[3 * t + 1], c.Corners[3 * t + 2] }, c.FaceOf[t] };
    }
    // Floats once per geometry change: the per-frame loops read raw arrays.
    c.Points.resize(static_cast<std::size_t>(v.NumberOfPoints));
    for (std::size_t i = 0; i < c.Points.size(); ++i)
    {
      c.Points[i] = Vec3(float(v.Points[3 * i]), float(v.Points[3 * i + 1]), float(v.Points[3 * i + 2]));
    }
    if (vtkDataArray* n = pd->GetPointData()->GetNormals())
    {
      c.Normals.resize(static_cast<std::size_t>(n->GetNumberOfTuples()));
      for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
      {
        double t[3];
        n->GetTuple(i, t);
        c.Normals[i] = Vec3(float(t[0]), float(t[1]), float(t[2]));
      }
    }
    if (c.ClosedOutward)
    {
      c.Cones = phong::raster::buildNormalCones(c.Points.data(), c.Shared);
    }
  }

  void DrawActor(vtkActor* actor, vtkPolyData* pd, const glm::dmat4& viewProjection, const View& view,
    const phong::Scene<float>& scene, bool twoSided, const Settings& settings, Report& report);
  std::vector<std::uint8_t> SkipBlocks;
  std::vector<std::uint8_t> Needed; ///< faces (flat) or points (Gouraud) a drawn triangle uses
};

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
  const glm::dmat4& viewProjection, const View& view, const phong::Scene<float>& scene, bool twoSided,
  const Settings& settings, Report& report)
{
  const auto t0 = Clock::now();
  const MeshCache& mesh = this->Mesh(pd, report.PrepareMs);
  if (!mesh.Error.empty() || mesh.Corners.empty())
  {
    ++report.SkippedProps;
    if (report.SkipReason.empty())
    {
      report.SkipReason = "an actor's polydata cannot be drawn: " + mesh.Error;
    }
    return;
  }
  vtkProperty* property = actor->GetProperty();
  ActorLighting lighting;
  lighting.Front = MaterialOf(property);
  lighting.Back = actor->GetBackfaceProperty() ? MaterialOf(actor->GetBackfaceProperty()) : lighting.Front;
  lighting.Scene = &scene;
  lighting.Lighting = property->GetLighting();
  lighting.VTKCompatible = settings.VTKCompatible;
  lighting.TwoSided = twoSided;
  int mode = settings.ShadingOverride >= 0 ? settings.ShadingOverride : property->GetInterpolation();
  mode = std::min(mode, static_cast<int>(PHONG)); // PBR and beyond: per pixel

  // Scalar colours as the mapper maps them (point or cell), RGBA bytes.
  vtkMapper* mapper = actor->GetMapper();
  int cellFlag = 0;
  vtkUnsignedCharArray* colors =
    mapper->GetScalarVisibility() ? mapper->MapScalars(pd, property->GetOpacity(), cellFlag) : nullptr;
  if (colors && cellFlag > 1)
  {
    colors = nullptr; // field-data colouring: not supported, property colours instead
  }
  lighting.ScalarColors = colors != nullptr;
  lighting.Prepare();
  const unsigned char* rgba = colors ? colors->GetPointer(0) : nullptr;
  const int rgbaStride = colors ? colors->GetNumberOfComponents() : 0;
  auto colorOf = [&](vtkIdType i) {
    return rgba ? Vec3(rgba[rgbaStride * i], rgba[rgbaStride * i + 1], rgba[rgbaStride * i + 2]) / 255.f
                : Vec3(1.f);
  };

  const glm::dmat4 model = ToGlm(actor->GetMatrix());
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(model)));
  const glm::dmat4 mvp = viewProjection * model;
  vtkDataArray* pointNormals = mode != FLAT ? pd->GetPointData()->GetNormals() : nullptr;
  // Shared vertices when every attribute is per point (flat shading reads none: its colours are
  // per face); else one vertex per triangle corner.
  const bool shared = mode == FLAT || (pointNormals && (!colors || cellFlag == 0));
  const std::size_t nTriangles = mesh.FaceOf.size();
  const std::size_t nVertices = shared ? static_cast<std::size_t>(pd->GetNumberOfPoints()) : 3 * nTriangles;
  Options options;
  const bool hidden = settings.SkipHiddenBackFaces && BackFacesHidden(mesh, model, mvp);
  options.CullBackFaces = settings.CullBackFaces || hidden;
  if (hidden && !mesh.Cones.empty()) // (per-corner triangles keep Shared's order)
  {
    // Whole blocks facing away are not even read (their faces are hidden: exactness at the
    // silhouette does not matter). In object space, where the cones are.
    const glm::dmat4 toObject = glm::inverse(model);
    const glm::dvec3 eye = view.Parallel ? glm::normalize(glm::dmat3(toObject) * view.Direction)
                                         : glm::dvec3(toObject * glm::dvec4(view.Position, 1.0));
    phong::raster::markBackFacingBlocks(mesh.Cones, view.Parallel, eye, this->SkipBlocks);
    options.SkipBlocks = this->SkipBlocks.data();
  }
  const bool backFaces = !options.CullBackFaces; // else no back-side lighting is needed
  // Flat and Gouraud light faces or points before the draw: with blocks skipped, only those a
  // triangle outside the skipped blocks uses (a hidden face's colour is never read).
  std::vector<std::uint8_t>& needed = this->Needed;
  needed.clear();
  if (options.SkipBlocks && shared && (mode == FLAT || mode == GOURAUD))
  {
    needed.assign(mode == FLAT ? mesh.CellOf.size() : nVertices, 0);
    for (std::size_t t = 0; t < nTriangles; ++t)
    {
      if (options.SkipBlocks[t >> Options::BlockShift])
      {
        t |= (std::size_t(1) << Options::BlockShift) - 1; // to the block's last triangle
        continue;
      }
      const Triangle& tri = mesh.Shared[t];
      if (mode == FLAT)
      {
        needed[static_cast<std::size_t>(tri.Face)] = 1;
      }
      else
      {
        needed[tri.Index[0]] = needed[tri.Index[1]] = needed[tri.Index[2]] = 1;
      }
    }
  }
  auto isNeeded = [&](std::size_t i) { return needed.empty() || needed[i]; };
  // Only what the mode reads: object-space points and normals per corner for Phong without
  // shared vertices, colours for Gouraud and for Phong's scalar colours.
  const bool perPixel = mode == PHONG, perVertexColor = mode == GOURAUD || (perPixel && lighting.ScalarColors);
  VertexOutputs& out = this->Out;
  out.Clip.resize(shared ? 0 : nVertices); // shared vertices: the rasteriser transforms the points
  out.CornerPoints.resize(perPixel && !shared ? nVertices : 0);
  out.CornerNormals.resize(perPixel && !shared ? nVertices : 0);
  out.FrontColors.resize(perVertexColor ? nVertices : 0);
  out.BackColors.resize(mode == GOURAUD ? nVertices : 0);
  this->Triangles.resize(shared ? 0 : nTriangles);
  const glm::mat4 mvpF(mvp), modelF(model);
  const glm::mat3 normalF(normalMatrix);
  const Vec3* P = mesh.Points.data();
  const Vec3* N = mesh.Normals.data();
  const bool position = lighting.ReadsPosition();
  // Vertex i of the draw at input point `point`, with object-space normal `n` and colour.
  auto makeVertex = [&](std::size_t i, std::size_t point, const Vec3& n, const Vec3& color) {
    const glm::vec4 p(P[point], 1.f);
    if (!shared)
    {
      out.Clip[i] = mvpF * p;
    }
    if (perVertexColor && mode != GOURAUD)
    {
      out.FrontColors[i] = color; // the scalar colour, lit per pixel
    }
    if (mode != GOURAUD)
    {
      return; // flat and Phong light per face or per pixel
    }
    const Vec3 world = position ? Vec3(modelF * p) : Vec3(0.f), normal = phong::safeNormalize(normalF * n);
    out.FrontColors[i] = lighting.Shade(world, normal, true, color);
    out.BackColors[i] = backFaces ? lighting.Shade(world, normal, false, color) : Vec3(0.f);
  };
  if (shared && perVertexColor) // colours per point (lit for Gouraud); nothing else per vertex
  {
    ParallelFor(nVertices, [&](std::size_t i) {
      if (isNeeded(i))
      {
        makeVertex(i, i, mode == GOURAUD ? N[i] : Vec3(0.f), colorOf(static_cast<vtkIdType>(i)));
      }
    });
  }
  else if (!shared) ParallelFor(nTriangles, [&](std::size_t t) {
    const std::int32_t face = mesh.FaceOf[t];
    Triangle& tri = this->Triangles[t];
    tri.Face = face;
    const double* fn = &mesh.Faces.Normals[3 * static_cast<std::size_t>(face)];
    for (int k = 0; k < 3; ++k)
    {
      const std::size_t point = mesh.Corners[3 * t + k];
      const Vec3 n = pointNormals ? N[point] : Vec3(float(fn[0]), float(fn[1]), float(fn[2]));
      const Vec3 color = cellFlag == 1 ? colorOf(mesh.CellOf[face]) : colorOf(static_cast<vtkIdType>(point));
      tri.Index[k] = static_cast<std::uint32_t>(3 * t + k);
      makeVertex(3 * t + k, point, n, color);
      if (perPixel)
      {
        out.CornerPoints[3 * t + k] = P[point];
        out.CornerNormals[3 * t + k] = n;
      }
    }
  });
  if (mode == FLAT)
  {
    // One evaluation per face at its centroid: the seed's flat shading; the back side's only
    // when back faces can be seen.
    const std::size_t nFaces = mesh.CellOf.size();
    this->FaceColors.resize(2 * nFaces);
    ParallelFor(nFaces, [&](std::size_t f) {
      if (!isNeeded(f))
      {
        return;
      }
      const double* c = &mesh.Faces.Centroids[3 * f];
      const double* n = &mesh.Faces.Normals[3 * f];
      const Vec3 p = position ? Vec3(modelF * glm::vec4(float(c[0]), float(c[1]), float(c[2]), 1.f)) : Vec3(0.f);
      const Vec3 normal = phong::safeNormalize(normalF * Vec3(float(n[0]), float(n[1]), float(n[2])));
      Vec3 color = cellFlag == 1 ? colorOf(mesh.CellOf[f]) : Vec3(rgba ? 0.f : 1.f);
      if (cellFlag != 1 && rgba)
      {
        // Point colours: their mean over the face (one colour per face, like its lighting).
        const long long b = mesh.FaceOffsets[f], e = mesh.FaceOffsets[f + 1];
        for (long long k = b; k < e; ++k)
        {
          color += colorOf(mesh.FacePoints[k]) / float(e - b);
        }
      }
      this->FaceColors[2 * f] = lighting.Shade(p, normal, true, color);
      this->FaceColors[2 * f + 1] = backFaces ? lighting.Shade(p, normal, false, color) : Vec3(0.f);
    });
  }
  const auto t1 = Clock::now();
  PassShader shader{ mode, &lighting, this->FaceColors.data(), &out, nullptr, nullptr, modelF, normalF };
  if (perPixel)
  {
    shader.Points = lighting.ReadsPosition() ? (shared ? P : out.CornerPoints.data()) : nullptr;
    shader.Normals = shared ? N : out.CornerNormals.data();
  }
  const Vertices vertices = shared ? Vertices::FromPoints(P, nVertices, mvpF) : Vertices::FromClip(out.Clip);
  const Statistics stats = this->Raster.draw(this->FB, vertices, shared ? mesh.Shared : this->Triangles, shader, options);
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
  const glm::dmat4 viewProjection = ToGlm(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  View view;
  view.Parallel = camera->GetParallelProjection() != 0;
  view.Position = glm::dvec3(camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2]);
  const double* dop = camera->GetDirectionOfProjection();
  view.Direction = glm::dvec3(dop[0], dop[1], dop[2]);

  // Lights once per frame, in world coordinates, as vtkRenderer places them.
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
    f.Position = Vec3(l.Position);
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
  scene.Eye.Position = Vec3(eye.Position);
  scene.Eye.Direction = Vec3(eye.Direction);
  scene.Model = settings.BlinnPhong ? phong::SpecularModel::BlinnPhong : phong::SpecularModel::Phong;
  scene.VTKHeadlightOnly = settings.VTKCompatible && vtkPhongScene::IsHeadlightOnly(on.data(), int(on.size()));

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
          report.SkipReason = std::string("a ") + prop->GetClassName() + " is not a vtkActor with a mapper";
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
    in.DrawActor(actor, pd, viewProjection, view, scene, renderer->GetTwoSidedLighting() != 0, settings, report);
  }
  in.FB.finishClear(); // when nothing was drawn, the first draw having done it otherwise
  return report;
}
