#include "vtkPhongSoftwareRenderer.h"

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

  /// Colour of a surface point; `color` (scalar colour) replaces Ca and Cd when ScalarColors.
  Vec3 Shade(const Vec3& p, Vec3 n, bool front, const Vec3& color) const
  {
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

/// Fragment shader of one draw: picks the face colour (flat), the interpolated colour
/// (Gouraud) or evaluates the equation on the interpolated normal (Phong).
struct PassShader
{
  int Mode;
  const ActorLighting* Lighting;
  const std::vector<Vec3>* FaceColors; // 2 per face: front, back

  /// Gouraud reads the interpolated colours, Phong only for scalar colours.
  bool UsesColor() const
  {
    return this->Mode == vtkPhongSoftwareRenderer::GOURAUD ||
      (this->Mode != vtkPhongSoftwareRenderer::FLAT && this->Lighting->ScalarColors);
  }

  Vec3 operator()(const Varying& v, std::int32_t face, bool front) const
  {
    switch (this->Mode)
    {
      case vtkPhongSoftwareRenderer::FLAT:
        return (*this->FaceColors)[2 * static_cast<std::size_t>(face) + (front ? 0 : 1)];
      case vtkPhongSoftwareRenderer::GOURAUD:
        return front ? v.FrontColor : v.BackColor;
      default:
        return this->Lighting->Shade(v.P, phong::safeNormalize(v.N), front, v.FrontColor);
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
  std::vector<float> Points, Normals; ///< object-space xyz as floats (normals: if the data has them)
  std::vector<Triangle> Shared;       ///< the triangles over shared point ids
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
  std::vector<ClipVertex> Vertices;
  std::vector<Triangle> Triangles;
  std::vector<Vec3> FaceColors;
  std::map<vtkPolyData*, MeshCache> Meshes;

  const MeshCache& Mesh(vtkPolyData* pd)
  {
    MeshCache& c = this->Meshes[pd];
    if (c.MTime == pd->GetMTime() && c.MTime != 0)
    {
      return c;
    }
    c = MeshCache();
    c.MTime = pd->GetMTime();
    vtkPhongFaceSet faces;
    if (!faces.Extract(pd, c.Error))
    {
      return c;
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
    // Floats once per geometry change: the per-frame vertex loop reads raw arrays.
    c.Points.assign(v.Points, v.Points + 3 * v.NumberOfPoints);
    if (vtkDataArray* n = pd->GetPointData()->GetNormals())
    {
      c.Normals.resize(3 * static_cast<std::size_t>(n->GetNumberOfTuples()));
      for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
      {
        double t[3];
        n->GetTuple(i, t);
        std::copy(t, t + 3, &c.Normals[3 * i]);
      }
    }
    return c;
  }

  void DrawActor(vtkActor* actor, vtkPolyData* pd, const glm::dmat4& viewProjection,
    const phong::Scene<float>& scene, bool twoSided, const Settings& settings, Report& report);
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
  const glm::dmat4& viewProjection, const phong::Scene<float>& scene, bool twoSided,
  const Settings& settings, Report& report)
{
  const auto t0 = Clock::now();
  const MeshCache& mesh = this->Mesh(pd);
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
  const unsigned char* rgba = colors ? colors->GetPointer(0) : nullptr;
  const int rgbaStride = colors ? colors->GetNumberOfComponents() : 0;
  auto colorOf = [&](vtkIdType i) {
    return rgba ? Vec3(rgba[rgbaStride * i], rgba[rgbaStride * i + 1], rgba[rgbaStride * i + 2]) / 255.f
                : Vec3(1.f);
  };

  const glm::dmat4 model = ToGlm(actor->GetMatrix());
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(model)));
  const glm::dmat4 mvp = viewProjection * model;
  vtkDataArray* points = pd->GetPoints()->GetData();
  vtkDataArray* pointNormals = mode != FLAT ? pd->GetPointData()->GetNormals() : nullptr;
  // Shared vertices when every attribute is per point; else one vertex per triangle corner.
  const bool shared = pointNormals && (!colors || cellFlag == 0);
  const std::size_t nTriangles = mesh.FaceOf.size();
  const std::size_t nVertices = shared ? static_cast<std::size_t>(pd->GetNumberOfPoints()) : 3 * nTriangles;
  this->Vertices.resize(nVertices);
  this->Triangles.resize(shared ? 0 : nTriangles);
  auto world = [&](vtkIdType i) {
    double p[3];
    points->GetTuple(i, p);
    return glm::dvec3(model * glm::dvec4(p[0], p[1], p[2], 1.0));
  };
  auto worldNormal = [&](const glm::dvec3& n) { return Vec3(glm::normalize(normalMatrix * n)); };
  auto faceNormal = [&](std::size_t f) {
    const double* n = &mesh.Faces.Normals[3 * f];
    return n[0] == 0 && n[1] == 0 && n[2] == 0 ? Vec3(0.f) : worldNormal({ n[0], n[1], n[2] });
  };
  auto makeVertex = [&](ClipVertex& out, vtkIdType point, const Vec3& n, const Vec3& color) {
    double p[3];
    points->GetTuple(point, p);
    out.Clip = glm::vec4(mvp * glm::dvec4(p[0], p[1], p[2], 1.0));
    out.V.P = Vec3(world(point));
    out.V.N = n;
    if (mode == GOURAUD)
    {
      out.V.FrontColor = lighting.Shade(out.V.P, n, true, color);
      out.V.BackColor = lighting.Shade(out.V.P, n, false, color);
    }
    else
    {
      out.V.FrontColor = color; // Phong: the scalar colour, shaded per pixel
    }
  };
  if (shared)
  {
    // The hot path: raw float arrays, float matrices, one pass over the points.
    const glm::mat4 mvpF(mvp), modelF(model);
    const glm::mat3 normalF(normalMatrix);
    const float* P = mesh.Points.data();
    const float* N = mesh.Normals.data();
    ParallelFor(nVertices, [&](std::size_t i) {
      const glm::vec4 p(P[3 * i], P[3 * i + 1], P[3 * i + 2], 1.f);
      ClipVertex& out = this->Vertices[i];
      out.Clip = mvpF * p;
      out.V.P = Vec3(modelF * p);
      out.V.N = phong::safeNormalize(normalF * Vec3(N[3 * i], N[3 * i + 1], N[3 * i + 2]));
      const Vec3 color = colorOf(static_cast<vtkIdType>(i));
      if (mode == GOURAUD)
      {
        out.V.FrontColor = lighting.Shade(out.V.P, out.V.N, true, color);
        out.V.BackColor = lighting.Shade(out.V.P, out.V.N, false, color);
      }
      else
      {
        out.V.FrontColor = color;
      }
    });
  }
  else ParallelFor(nTriangles, [&](std::size_t t) {
    const std::int32_t face = mesh.FaceOf[t];
    Triangle& tri = this->Triangles[t];
    tri.Face = face;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType point = mesh.Corners[3 * t + k];
      Vec3 n = faceNormal(static_cast<std::size_t>(face));
      if (pointNormals)
      {
        double pn[3];
        pointNormals->GetTuple(point, pn);
        n = worldNormal({ pn[0], pn[1], pn[2] });
      }
      const Vec3 color = cellFlag == 1 ? colorOf(mesh.CellOf[face]) : colorOf(point);
      tri.Index[k] = static_cast<std::uint32_t>(3 * t + k);
      makeVertex(this->Vertices[3 * t + k], point, n, color);
    }
  });
  if (mode == FLAT)
  {
    // One evaluation per face at its centroid: the seed's flat shading.
    const std::size_t nFaces = mesh.CellOf.size();
    this->FaceColors.resize(2 * nFaces);
    ParallelFor(nFaces, [&](std::size_t f) {
      const double* c = &mesh.Faces.Centroids[3 * f];
      const Vec3 p(model * glm::dvec4(c[0], c[1], c[2], 1.0));
      Vec3 color = cellFlag == 1 ? colorOf(mesh.CellOf[f]) : Vec3(0.f);
      if (cellFlag != 1)
      {
        // Point colours: their mean over the face (one colour per face, like its lighting).
        const long long b = mesh.FaceOffsets[f], e = mesh.FaceOffsets[f + 1];
        for (long long k = b; k < e; ++k)
        {
          color += colorOf(mesh.FacePoints[k]) / float(e - b);
        }
      }
      this->FaceColors[2 * f] = lighting.Shade(p, faceNormal(f), true, color);
      this->FaceColors[2 * f + 1] = lighting.Shade(p, faceNormal(f), false, color);
    });
  }
  const auto t1 = Clock::now();
  Options options;
  options.CullBackFaces = settings.CullBackFaces ||
    (settings.SkipHiddenBackFaces && BackFacesHidden(mesh, model, mvp));
  const Statistics stats = this->Raster.draw(this->FB, this->Vertices,
    shared ? mesh.Shared : this->Triangles, PassShader{ mode, &lighting, &this->FaceColors }, options);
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
    in.DrawActor(actor, pd, viewProjection, scene, renderer->GetTwoSidedLighting() != 0, settings, report);
  }
  return report;
}
