// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSoftwareRenderer.h"

#include "PhongLighting.h"
#include "vtkPhongActorDraw.h"
#include "vtkPhongDrawList.h"
#include "vtkPhongFrameLights.h"
#include "vtkPhongMeshCache.h"
#include "vtkPhongPassShading.h"
#include "vtkPhongPrimitiveDraw.h"
#include "vtkPhongSceneCaches.h"
#include "vtkPhongSurfaceSetup.h"
#include "vtkPhongTranslucency.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <glm/mat4x4.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace
{
using namespace phong::raster;
using namespace phong::pass;
using Clock = std::chrono::steady_clock;

Vec3 ToVec(const double* v)
{
  return { float(v[0]), float(v[1]), float(v[2]) };
}
/// Reasons joined by "; ", each once, in order, with its count (a multiblock can repeat one).
std::string JoinReasons(const std::vector<std::string>& reasons)
{
  std::map<std::string, int> counts;
  for (const std::string& why : reasons)
  {
    ++counts[why];
  }
  std::string joined;
  for (const std::string& why : reasons)
  {
    auto it = counts.find(why);
    if (it == counts.end())
    {
      continue; // already listed
    }
    joined += (joined.empty() ? "" : "; ") + why +
      (it->second > 1 ? " (x" + std::to_string(it->second) + ")" : "");
    counts.erase(it);
  }
  return joined;
}
} // namespace

//------------------------------------------------------------------------------
struct vtkPhongSoftwareRenderer::Internals
{
  Framebuffer FB;
  Rasterizer Raster;
  DrawBuffers Buffers;
  SceneCaches Caches;
  DrawList Draws;
  TranslucentLayers Layers;
  FrameLights Lights;       ///< the frame's point lights and shaped lights
  bool MayOverflow = false; ///< a light or material of this frame can overflow float
  std::size_t CountNaNPixels() const
  {
    std::size_t n = 0;
    for (int y = std::max(this->FB.MinY, 0); y <= this->FB.MaxY; ++y)
    {
      const float* row = &this->FB.Color[3 * (static_cast<std::size_t>(y) * this->FB.Width)];
      for (int x = std::max(this->FB.MinX, 0); x <= this->FB.MaxX; ++x)
      {
        n += std::isnan(row[3 * x]) || std::isnan(row[3 * x + 1]) || std::isnan(row[3 * x + 2]);
      }
    }
    return n;
  }
  Framebuffer* Target = &FB;   ///< what the draws write: FB, or a translucent layer
  const float* Peel = nullptr; ///< the layer's peel depth (translucent draws)
  bool AlphaPass = false;      ///< the draws write their fragments' opacity (translucency)
  float AlphaScale = 1.f;      ///< the alpha pass's actor opacity
  Options RasterOptions() const
  {
    Options o;
    o.PeelDepth = this->Peel;
    return o;
  }
  void DrawTranslucent(const std::vector<const DrawItem*>& items, const Frame& frame,
    const std::vector<bool>& colourAlpha, const phong::Scene<float>& scene, bool twoSided,
    Settings settings, bool sorted, Report& report);
  std::vector<vtkIdType> PointCells; ///< cell of each segment end, drawn as points

  void DrawActor(const DrawItem& item, const Frame& frame, const phong::Scene<float>& scene,
    bool twoSided, const Settings& settings, Report& report);
  bool AdaptiveFallsBack(
    const ActorDraw& draw, std::size_t drawn, const Settings& settings, Report& report);
  void ShadeAndRasterize(ActorDraw& draw, const SurfaceChoice& choice, vtkProperty* property,
    const Settings& settings, Clock::time_point t0, Report& report);
  void DrawPrimitives(const DrawItem& item, const MeshCache& mesh, const Transforms& transforms,
    const ActorLighting& lighting, const ScalarColors& colors, const Frame& frame, Report& report);
  void Rasterize(PrimitiveDraw& draw, const ActorLighting& lighting, Report& report);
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

phong::raster::Framebuffer& vtkPhongSoftwareRenderer::GetFramebuffer()
{
  return this->I->FB;
}

//------------------------------------------------------------------------------
void vtkPhongSoftwareRenderer::Internals::DrawActor(const DrawItem& item, const Frame& frame,
  const phong::Scene<float>& scene, bool twoSided, const Settings& settings, Report& report)
{
  vtkPolyData* pd = item.Data;
  const auto t0 = Clock::now();
  const MeshCache& mesh = this->Caches.Mesh(pd, report.PrepareMs);
  report.SkippedFaces += mesh.NumberOfSkippedFaces;
  if (!mesh.Error.empty())
  {
    report.Skipped.push_back(std::string(item.Actor->GetClassName()) +
      " (its polydata cannot be drawn: " + mesh.Error + ")");
    return;
  }
  vtkProperty* property = item.Property;
  ScalarColors colors(item.Mapper, pd);
  const ActorLighting lighting = LightingOf(property, item.Actor->GetBackfaceProperty(),
    colors.Any(), scene, &this->Lights.Shapes, twoSided, settings.VTKCompatible);
  this->MayOverflow = this->MayOverflow || Overflows(lighting.Front);
  const Transforms transforms(item.Model, mesh, frame);
  // VTK's order: vertex cells, line cells, then the faces (as surface, lines or points).
  this->DrawPrimitives(item, mesh, transforms, lighting, colors, frame, report);
  if (mesh.Corners.empty() || property->GetRepresentation() != VTK_SURFACE)
  {
    report.SetupMs += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    ++report.RenderedActors;
    return; // no faces (or every face touches a non-finite point), or drawn as lines/points
  }
  const SurfaceChoice choice = ChooseSurface(property, pd, colors, settings);
  report.AdaptivePhongTriangles += choice.FromAdaptive ? mesh.FaceOf.size() : 0;
  ActorDraw draw{ this->Buffers, mesh, transforms, lighting, colors, choice.Mode, choice.Shared,
    choice.Shared ? mesh.Points.size() : 3 * mesh.FaceOf.size(), this->RasterOptions() };
  if (choice.Shared && choice.OwnPlanes)
  {
    draw.TriangleNormals = mesh.TriangleNormals().data();
  }
  draw.AdaptivePartPixels = settings.AdaptiveMinPartPixels;
  draw.ViewportWidth = this->Target->Width;
  draw.ViewportHeight = this->Target->Height;
  draw.EdgesOn = choice.Edges;
  draw.AlphaPass = this->AlphaPass;
  draw.AlphaScale = this->AlphaScale;
  draw.Cull(frame, settings, property);
  // Triangles of blocks skipped whole (facing away, outside the view): not even read.
  const ActorDraw::SkippedBlocks blocks = draw.CountSkippedBlocks();
  const std::size_t skipped = blocks.Triangles;
  report.TrianglesInSkippedBlocks += skipped;
  report.BlocksFacingAway += blocks.FacingAway;
  report.BlocksOutsideTheView += blocks.OutsideTheView;
  if (draw.Mode == ADAPTIVE &&
    this->AdaptiveFallsBack(draw, mesh.FaceOf.size() - skipped, settings, report))
  {
    draw.Mode = PHONG;
  }
  if (settings.CullLights || lighting.Shapes) // (after ADAPTIVE's choice: PHONG and ADAPTIVE)
  {
    draw.CullLights(choice.PointNormals, settings.CullLights);
  }
  this->ShadeAndRasterize(draw, choice, property, settings, t0, report);
}

/// ADAPTIVE decides only where it can pay: not with many triangles per pixel, nor where a
/// sample finds too little of the screen area within the tolerance, nor where it predicts that
/// deciding costs more than interpolating saves (then per pixel). The prediction counts work in
/// per-pixel shadings (deterministic: the same scene decides the same way on any machine).
bool vtkPhongSoftwareRenderer::Internals::AdaptiveFallsBack(
  const ActorDraw& draw, std::size_t drawn, const Settings& settings, Report& report)
{
  const double pixels = double(this->Target->Width) * double(this->Target->Height);
  const bool dense = double(drawn) > settings.AdaptiveMaxTrianglesPerPixel * pixels;
  bool sparse = false;
  if (!dense && draw.Shared && settings.AdaptiveMinInterpolatedShare > 0)
  {
    const auto s0 = Clock::now();
    const ActorDraw::AdaptiveSample sample = draw.SampleDecision(settings.AdaptiveTolerance);
    // In per-pixel shadings of the same lights (fitted to BenchAdaptive, two lights, 67 ns a
    // shading): a bound evaluation ≈ 6; an interpolated part ≈ 16 (its three corners lit and
    // its node ≈ 8 at decision time, the descent of its pixels ≈ 8 more); an interpolated whole
    // triangle ≈ half a point lit.
    constexpr double BoundInShadings = 6.0, PartInShadings = 16.0;
    const double cost = double(drawn) *
      (BoundInShadings * sample.BoundsPerTriangle + PartInShadings * sample.PartsPerTriangle +
        0.5 * sample.Share);
    const double saving = sample.Share * std::min(sample.AreaPixels, pixels);
    sparse = sample.Share < settings.AdaptiveMinInterpolatedShare ||
      saving < settings.AdaptiveMinSavingOverCost * cost;
    report.AdaptiveDecisionMs +=
      std::chrono::duration<double, std::milli>(Clock::now() - s0).count();
  }
  report.AdaptivePhongTriangles += dense || sparse ? drawn : 0;
  return dense || sparse;
}

/// The vertex stage the mode reads (ADAPTIVE's decision before or after it), then the draw and
/// its counts.
void vtkPhongSoftwareRenderer::Internals::ShadeAndRasterize(ActorDraw& draw,
  const SurfaceChoice& choice, vtkProperty* property, const Settings& settings,
  Clock::time_point t0, Report& report)
{
  const MeshCache& mesh = draw.Mesh;
  const int mode = draw.Mode;
  auto decide = [&]()
  {
    const auto d0 = Clock::now();
    draw.Decide(settings.AdaptiveTolerance, report);
    report.AdaptiveDecisionMs +=
      std::chrono::duration<double, std::milli>(Clock::now() - d0).count();
  };
  if (mode == ADAPTIVE && draw.Shared)
  {
    decide(); // before lighting: only the points Gouraud's triangles use are lit
  }
  draw.MarkNeeded();
  draw.LightVertices(choice.PointNormals);
  if (mode == FLAT)
  {
    draw.LightFaces();
  }
  if (choice.Edges)
  {
    this->Buffers.Edges.Widen(this->Buffers.Out.Clip, mesh.FaceOf, this->Target->Width,
      this->Target->Height, property->GetLineWidth(), ToVec(property->GetEdgeColor()));
  }
  if (mode == ADAPTIVE && !draw.Shared)
  {
    decide(); // reads the corners LightVertices() wrote
  }
  const auto t1 = Clock::now();
  const Vertices vertices = draw.Shared
    ? Vertices::FromPoints(mesh.Points.data(), draw.Vertices, draw.T.ToClip)
    : Vertices::FromClip(this->Buffers.Out.Clip);
  PassShader shader = draw.Shader();
  shader.Texture = draw.Colors.TexCoords && draw.Colors.PerPixel ? &draw.Colors.Texture : nullptr;
  PassShader::PixelCounts adaptivePixels(std::array<std::size_t, 2>{ 0, 0 });
  PassShader::Counts culledLights(std::size_t(0)), skippedSpecular(std::size_t(0));
  shader.CulledLightEvaluations = &culledLights;
  shader.SkippedSpecular =
    draw.PerPixel() && draw.Lighting.SkipsSpecular() ? &skippedSpecular : nullptr;
  shader.AdaptivePixels = mode == ADAPTIVE ? &adaptivePixels : nullptr;
  const Statistics stats = this->Raster.draw(*this->Target, vertices,
    !draw.Shared ? this->Buffers.Triangles
                 : (draw.FaceIsTriangle() ? mesh.SharedByTriangle() : mesh.Shared),
    shader, draw.Raster);
  for (std::size_t culled : culledLights)
  {
    report.LightEvaluationsCulled += culled;
  }
  report.SpecularTermsSkipped += draw.VertexStageSpecularSkips();
  for (std::size_t skipped : skippedSpecular)
  {
    report.SpecularTermsSkipped += skipped;
  }
  for (const std::array<std::size_t, 2>& counts : adaptivePixels)
  {
    report.AdaptiveGouraudPixels += counts[0];
    report.AdaptivePhongPixels += counts[1];
  }
  if (mode == PHONG && settings.ShadingOverride == ADAPTIVE)
  {
    report.AdaptivePhongPixels += stats.Fragments; // ADAPTIVE fell back to PHONG
  }
  report.SetupMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
  report.RasterMs += std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
  report.Triangles += stats.TrianglesIn;
  report.TrianglesRasterized += stats.TrianglesRasterized;
  report.Fragments += stats.Fragments;
  ++report.RenderedActors;
}

//------------------------------------------------------------------------------
/// Vertex and line cells, and the faces in the wireframe and points representations, lit as
/// vtkOpenGLPolyDataMapper::GetNeedToRebuildShaders decides ("needLighting").
void vtkPhongSoftwareRenderer::Internals::DrawPrimitives(const DrawItem& item,
  const MeshCache& mesh, const Transforms& transforms, const ActorLighting& lighting,
  const ScalarColors& colors, const Frame& frame, Report& report)
{
  vtkProperty* property = item.Property;
  vtkMapper* mapper = item.Mapper;
  const int representation = property->GetRepresentation();
  const bool normals = !mesh.Normals.empty() && property->GetInterpolation() != VTK_FLAT;
  // VTK offsets lines and points towards the eye when it resolves coincident topology by
  // polygon offset, or draws the surface with edges (constant term only: units / 65000).
  const bool offset = vtkMapper::GetResolveCoincidentTopology() == VTK_RESOLVE_POLYGON_OFFSET;
  double factor = 0, lineUnits = 0, pointUnits = 0;
  mapper->GetCoincidentTopologyLineOffsetParameters(factor, lineUnits);
  mapper->GetCoincidentTopologyPointOffsetParameter(pointUnits);
  auto run = [&](PrimitiveDraw::Kind kind, const std::vector<std::uint32_t>& ids,
               const vtkIdType* cells, const std::int32_t* faces, bool faceEdges)
  {
    if (ids.empty())
    {
      return;
    }
    const bool points = kind == PrimitiveDraw::POINTS;
    PrimitiveDraw draw{ mesh, transforms, colors, this->Buffers };
    draw.What = kind;
    draw.Ids = ids.data();
    draw.Count = points ? ids.size() : ids.size() / 2;
    draw.CellIds = cells;
    draw.FaceIds = faces;
    draw.Size = float(points ? property->GetPointSize() : property->GetLineWidth());
    draw.DepthOffset = offset ? float((points ? pointUnits : lineUnits) / 65000.0) : 0.f;
    draw.Width = this->Target->Width;
    draw.Height = this->Target->Height;
    draw.ViewRotation = frame.ViewRotation;
    draw.AlphaPass = this->AlphaPass;
    // Lit: faces drawn as lines always, the rest only with normals (and not flat).
    const bool lit = normals || (faceEdges && !points);
    draw.Normals = !lit                    ? PrimitiveDraw::NO_NORMALS
      : normals                            ? PrimitiveDraw::POINT_NORMALS
      : faces && !mesh.CellNormals.empty() ? PrimitiveDraw::CELL_NORMALS
                                           : PrimitiveDraw::VIEW_FACING;
    ActorLighting own = lighting;
    own.Lighting = lighting.Lighting && lit;
    own.Prepare();
    draw.Build();
    this->Rasterize(draw, own, report);
    (points ? report.Points : report.Segments) += draw.Count;
  };
  const bool asPoints = representation == VTK_POINTS;
  run(PrimitiveDraw::POINTS, mesh.VertexPoints, mesh.VertexCell.data(), nullptr, false);
  if (asPoints)
  {
    // Each end of each segment (cell colours: the segment's cell), as GL_POINTS draws them.
    this->PointCells.resize(mesh.Segments.size());
    for (std::size_t k = 0; k < mesh.Segments.size(); ++k)
    {
      this->PointCells[k] = mesh.SegmentCell[k / 2];
    }
    run(PrimitiveDraw::POINTS, mesh.Segments, this->PointCells.data(), nullptr, false);
  }
  else
  {
    run(PrimitiveDraw::SEGMENTS, mesh.Segments, mesh.SegmentCell.data(), nullptr, false);
  }
  if (mesh.Corners.empty() || representation == VTK_SURFACE)
  {
    return;
  }
  if (asPoints)
  {
    const std::vector<std::uint32_t>& used = mesh.PolygonPoints();
    // (cell colours of points shared by faces: VTK's last face wins; here the first's)
    run(PrimitiveDraw::POINTS, used, nullptr, nullptr, true);
  }
  else
  {
    const std::vector<std::uint32_t>& edges = mesh.PolygonEdges();
    run(PrimitiveDraw::SEGMENTS, edges, nullptr, mesh.EdgeFace.data(), true);
  }
}

void vtkPhongSoftwareRenderer::Internals::Rasterize(
  PrimitiveDraw& draw, const ActorLighting& lighting, Report& report)
{
  if (this->Buffers.Triangles.empty())
  {
    return;
  }
  const auto t0 = Clock::now();
  const VertexOutputs& out = this->Buffers.Out;
  PassShader shader{ PHONG, &lighting, nullptr, &out,
    lighting.ReadsPosition() ? out.CornerPoints.data() : nullptr, out.CornerNormals.data(),
    draw.T.ToLighting, draw.T.Normal };
  shader.Texture = draw.Colors.TexCoords ? &draw.Colors.Texture : nullptr;
  shader.AlphaOnly = this->AlphaPass;
  shader.AlphaScale = this->AlphaScale;
  PassShader::Counts skippedSpecular(std::size_t(0));
  shader.SkippedSpecular = lighting.SkipsSpecular() ? &skippedSpecular : nullptr;
  const Statistics stats = this->Raster.draw(*this->Target, Vertices::FromClip(out.Clip),
    this->Buffers.Triangles, shader, this->RasterOptions());
  report.Fragments += stats.Fragments;
  for (std::size_t skipped : skippedSpecular)
  {
    report.SpecularTermsSkipped += skipped;
  }
  report.RasterMs += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

//------------------------------------------------------------------------------
/// The translucent draws peeled into the layers' sums, order-independently or sorted (the
/// renderer's depth peeling), then blended over the opaque image (vtkPhongTranslucency.h).
/// Back faces show through: none is skipped.
void vtkPhongSoftwareRenderer::Internals::DrawTranslucent(const std::vector<const DrawItem*>& items,
  const Frame& frame, const std::vector<bool>& colourAlpha, const phong::Scene<float>& scene,
  bool twoSided, Settings settings, bool sorted, Report& report)
{
  if (items.empty())
  {
    return;
  }
  constexpr int maxLayers = 64;
  settings.SkipHiddenBackFaces = false;
  std::vector<TranslucentLayers::Item> layered(items.size());
  for (std::size_t k = 0; k < items.size(); ++k)
  {
    layered[k].Opacity = float(std::max(items[k]->Opacity, 0.0));
    // Colours with alpha below 1: each fragment's opacity from a second draw of each layer.
    layered[k].PerFragment = colourAlpha[k];
  }
  const int rendered = report.RenderedActors;
  Report ignored; // (an alpha pass draws the same fragments again: counted once)
  const int layers = this->Layers.DrawAll(this->FB, layered, sorted, maxLayers,
    [&](std::size_t k, Framebuffer& target, const float* peel, bool alpha, float opacity)
    {
      this->Target = &target;
      this->Peel = peel;
      this->AlphaPass = alpha;
      this->AlphaScale = opacity;
      this->DrawActor(*items[k], frame, scene, twoSided, settings, alpha ? ignored : report);
    });
  this->Target = &this->FB;
  this->Peel = nullptr;
  this->AlphaPass = false;
  this->AlphaScale = 1.f;
  report.RenderedActors = rendered + static_cast<int>(items.size());
  report.TranslucentLayers += layers;
  for (std::size_t k : this->Layers.Capped())
  {
    report.Skipped.push_back(std::string(items[k]->Actor->GetClassName()) +
      " (translucent with more than 64 depth layers: the layers beyond are left out)");
  }
}

//------------------------------------------------------------------------------
vtkPhongSoftwareRenderer::Report vtkPhongSoftwareRenderer::Render(
  vtkRenderer* renderer, int width, int height, const Settings& settings)
{
  Report report;
  Internals& in = *this->I;
  in.MayOverflow = false;
  Framebuffer::Planes planes;
  planes.Bytes = settings.Bytes;
  planes.Faces = settings.FaceIds;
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
  frame.ViewRotation = glm::dmat3(ToGlm(camera->GetViewTransformMatrix()));

  const phong::Scene<float> scene = in.Lights.Gather(renderer, frame.Origin, settings);
  in.MayOverflow = in.Lights.MayOverflow;

  in.Caches.BeginFrame(in.Draws);
  in.Draws.Gather(renderer, in.Caches.Frame());
  report.Skipped = in.Draws.Skipped();
  report.ForVTK = in.Draws.ForVTK();
  report.ForVTKReason = JoinReasons(in.Draws.ForVTKReasons());
  // VTK's order: the opaque draws, then the translucent ones over them.
  std::vector<const DrawItem*> translucent;
  std::vector<bool> colourAlpha; ///< of each translucent item: its colours have alpha below 1
  const bool twoSided = renderer->GetTwoSidedLighting() != 0;
  for (const DrawItem& item : in.Draws.Items())
  {
    // Translucent: the actor's (or block's) opacity, or its colours' (VTK then draws the
    // actor in the translucent pass too).
    const bool alpha = in.Caches.TranslucentColors(ScalarColors(item.Mapper, item.Data), item.Data);
    if (item.Opacity < 1.0 || alpha)
    {
      translucent.push_back(&item);
      colourAlpha.push_back(alpha);
      continue;
    }
    in.DrawActor(item, frame, scene, twoSided, settings, report);
  }
  in.DrawTranslucent(translucent, frame, colourAlpha, scene, twoSided, settings,
    renderer->GetUseDepthPeeling() != 0, report);
  report.SkippedProps = static_cast<int>(report.Skipped.size());
  report.SkipReason = JoinReasons(report.Skipped);
  in.FB.finishClear(); // when nothing was drawn, the first draw having done it otherwise
  in.Caches.EndFrame(in.Draws, settings.CacheLimitBytes);
  const phong::pass::CacheStatistics& cache = in.Caches.Statistics();
  report.CachedMeshes = cache.Meshes;
  report.CacheBytes = cache.Bytes;
  report.CacheEntriesPruned = cache.Pruned;
  report.CacheEntriesEvicted = cache.Evicted;
  if (in.MayOverflow)
  {
    report.NaNPixels = in.CountNaNPixels();
  }
  const std::array<std::size_t, 3> shapes = in.Lights.Shapes.Evaluations();
  report.ShapedLights = in.Lights.Shapes.Size();
  report.ShapePointEvaluations = shapes[0];
  report.ShapeExactEvaluations = shapes[1];
  report.ShapeSpecularPointEvaluations = shapes[2];
  report.ShapeErrors = in.Lights.Shapes.Errors();
  report.ShapesIgnore = in.Lights.Shapes.Ignored();
  return report;
}
