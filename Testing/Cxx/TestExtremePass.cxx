// SPDX-License-Identifier: BSD-3-Clause
// Extreme cases of the float software renderer against the double core: planar triangles lit by
// a positional light, textbook Phong per pixel; each covered pixel against the double equation
// at the exact ray-plane point of its centre, coverage against exact barycentrics (ExtremeTable.h).
// Coverage is also checked against the triangles of the pass's own float vertices (its float
// vertex path replicated here), and those vertices against the exact ones within a bound from
// float rounding: where that bound exceeds the 1/64 px band, coverage against the exact vertices
// is not determined in float, and the table says by how much it may differ.
#include "ExtremeTable.h"
#include "PassFloatVertices.h"
#include "PhongLighting.h"
#include "Rasterizer.h"
#include "vtkPhongSoftwareRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <glm/mat4x4.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <tuple>

namespace
{
using namespace extreme;
using glm::dvec3;
using glm::dvec4;

/// Triangles in the plane z = offset.z (counter-clockwise seen from above), a camera above it.
struct Scene
{
  std::string Name;
  int W = 160, H = 120;
  dvec3 Offset{ 0.0 };
  std::vector<dvec3> Points; ///< relative to Offset, 3 per triangle
  dvec3 Eye{ 0.2, -2.0, 1.5 }, Focal{ 0.0 }, Light{ 0.5, 0.3, 1.0 };
  double Near = 0.5, Far = 10;
};

glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

struct Result
{
  double Bound = 0, Measured = 0;
  long long Covered = 0, Mismatches = 0, OverBound = 0, PassOnly = 0, CoverageCompared = 0;
  long long FloatMismatches = -1; ///< against the pass's float vertices; −1: some are clipped
  long long FloatCompared = 0;
  double VertexError = 0, VertexBound = 0;             ///< px, over the vertices drawn unclipped
  double WorstW = 0, WorstErrorW = 0, WorstOffset = 0; ///< that vertex, when its bound is ∞
  bool Finite = true;
};

/// Shading in double at p (the case's exact inputs) and its first-order float bound.
phong::Vec3<double> Shade(const Scene& s, const dvec3& p)
{
  phong::Material<double> m;
  m.Ambient = 0.1, m.Diffuse = 0.7, m.Specular = 0.5, m.SpecularPower = 32;
  phong::Light<double> light;
  light.Positional = true;
  light.Position = s.Offset + s.Light;
  light.ConeAngle = 180;
  phong::Scene<double> scene;
  scene.Lights = &light;
  scene.NumberOfLights = 1;
  scene.Eye.Position = s.Offset + s.Eye;
  return phong::shade(m, scene, p, dvec3(0, 0, 1));
}

/// Which edges lie on the mesh's boundary (used by one triangle only; edge e of a triangle is
/// the one opposite its vertex e). Coverage is that of the triangles' union, so only boundary
/// edges make a pixel ambiguous: a tiling's inner edges (slivers, a million tiny triangles) may
/// pass as close to a pixel centre as they like.
std::vector<std::array<bool, 3>> BoundaryEdges(const std::vector<dvec3>& points)
{
  struct Key
  {
    std::array<double, 6> P;
    std::size_t T;
    int E;
  };
  std::vector<Key> keys;
  keys.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); k += 3)
  {
    for (int e = 0; e < 3; ++e)
    {
      dvec3 a = points[k + (e + 1) % 3], b = points[k + (e + 2) % 3];
      if (std::tie(b.x, b.y, b.z) < std::tie(a.x, a.y, a.z))
      {
        std::swap(a, b);
      }
      keys.push_back({ { a.x, a.y, a.z, b.x, b.y, b.z }, k / 3, e });
    }
  }
  std::sort(keys.begin(), keys.end(), [](const Key& l, const Key& r) { return l.P < r.P; });
  std::vector<std::array<bool, 3>> boundary(points.size() / 3, { true, true, true });
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
  {
    if (keys[i].P == keys[i + 1].P)
    {
      boundary[keys[i].T][keys[i].E] = boundary[keys[i + 1].T][keys[i + 1].E] = false;
    }
  }
  return boundary;
}

/// A point's barycentric weights may fall this far below 0 and still count as inside: away from
/// the boundary a tiling covers every point, and double rounding must not open its inner edges.
const double InnerTolerance = 1e-9;

/// What the pixel loop needs of a scene and its camera.
struct View
{
  const Scene& S;
  glm::dmat4 VP, Inv;
  dvec3 Lo, Hi; ///< bounds of the points, relative to the offset
  std::vector<std::array<bool, 3>> Boundary;

  glm::dvec2 ToPixel(const dvec3& p) const { return Window(VP * dvec4(p, 1.0), S.W, S.H); }
};

/// Coverage of the exact triangles at q (a pixel centre's hit on the plane, relative to the
/// offset): inside their union, ambiguous within 1/64 px of a boundary edge, and the extent of
/// the triangles holding it (for the shading bound).
struct ExactSample
{
  bool Inside = false, Ambiguous = false;
  double Extent = 0;
};

ExactSample ExactAt(const View& v, const dvec3& q, const dvec3& hit, double margin)
{
  ExactSample out;
  const std::vector<dvec3>& pts = v.S.Points;
  for (std::size_t k = 0; k < pts.size(); k += 3)
  {
    const dvec3 &v0 = pts[k], &v1 = pts[k + 1], &v2 = pts[k + 2];
    if (q.x < std::min({ v0.x, v1.x, v2.x }) - margin ||
      q.x > std::max({ v0.x, v1.x, v2.x }) + margin ||
      q.y < std::min({ v0.y, v1.y, v2.y }) - margin ||
      q.y > std::max({ v0.y, v1.y, v2.y }) + margin)
    {
      continue;
    }
    bool in = true;
    for (int e = 0; e < 3; ++e)
    {
      const dvec3 &p0 = pts[k + (e + 1) % 3], &p1 = pts[k + (e + 2) % 3], &pe = pts[k + e];
      const glm::dvec2 edge(p1 - p0), nrm(-edge.y, edge.x);
      const double lambda = glm::dot(nrm, glm::dvec2(q - p0)) / glm::dot(nrm, glm::dvec2(pe - p0));
      in = in && lambda >= -InnerTolerance;
      if (!v.Boundary[k / 3][e])
      {
        continue;
      }
      // Distance to this edge in pixels (first order), for the snapping band.
      const dvec3 step =
        1e-6 * glm::length(q - p0 + dvec3(1e-300)) * dvec3(glm::normalize(nrm), 0.0);
      const double perWorld =
        glm::length(v.ToPixel(hit + step) - v.ToPixel(hit)) / glm::length(step);
      const double dist = std::fabs(glm::dot(glm::normalize(nrm), glm::dvec2(q - p0))) * perWorld;
      out.Ambiguous = out.Ambiguous || !(dist > 1.0 / 64);
    }
    if (in)
    {
      out.Inside = true;
      for (int e = 0; e < 3; ++e)
      {
        out.Extent = std::max(out.Extent, glm::length(pts[k + e] - q));
      }
    }
  }
  return out;
}

/// Coverage of the triangles of the pass's float vertices at a pixel centre: exact edge
/// functions and depth (affine in window space, as the rasteriser interpolates it), 1/64 px
/// from a boundary edge excluded.
void FloatAt(const View& v, const std::vector<FloatTriangle>& ft, const glm::dvec2& lo,
  const glm::dvec2& hi, const glm::dvec2& centre, bool& inside, bool& ambiguous)
{
  inside = ambiguous = false;
  if (glm::any(glm::lessThan(centre, lo)) || glm::any(glm::greaterThan(centre, hi)))
  {
    return;
  }
  for (std::size_t k = 0; k < ft.size(); ++k)
  {
    const FloatTriangle& t = ft[k];
    if (glm::any(glm::lessThan(centre, t.Lo)) || glm::any(glm::greaterThan(centre, t.Hi)) ||
      t.Area == 0)
    {
      continue;
    }
    double e[3];
    bool in = true;
    for (int j = 0; j < 3; ++j)
    {
      const glm::dvec2 &a = t.S[(j + 1) % 3], &b = t.S[(j + 2) % 3];
      e[j] = (b.x - a.x) * (centre.y - a.y) - (b.y - a.y) * (centre.x - a.x);
      ambiguous = ambiguous || (v.Boundary[k][j] && !(std::fabs(e[j]) > glm::length(b - a) / 64));
      in = in && e[j] / t.Area >= -InnerTolerance;
    }
    if (in)
    {
      const double z = (e[0] * t.Z[0] + e[1] * t.Z[1] + e[2] * t.Z[2]) / t.Area;
      ambiguous = ambiguous || std::fabs(z - 1) < 1e-6 || std::fabs(z) < 1e-6;
      inside = inside || (z > 0 && z < 1);
    }
  }
}

/// Renders the scene through the pass's software renderer (textbook Phong per pixel); returns
/// the camera's composite projection.
glm::dmat4 Render(const Scene& s, vtkPhongSoftwareRenderer& software)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  for (std::size_t i = 0; i < s.Points.size(); ++i)
  {
    const dvec3 p = s.Offset + s.Points[i];
    points->InsertNextPoint(p.x, p.y, p.z);
  }
  for (vtkIdType t = 0; 3 * t < static_cast<vtkIdType>(s.Points.size()); ++t)
  {
    const vtkIdType ids[3] = { 3 * t, 3 * t + 1, 3 * t + 2 };
    cells->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(points);
  pd->SetPolys(cells);
  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.1);
  actor->GetProperty()->SetDiffuse(0.7);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(32);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOn();
  light->SetConeAngle(180);
  const dvec3 lp = s.Offset + s.Light;
  light->SetPosition(lp.x, lp.y, lp.z);
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  const dvec3 eye = s.Offset + s.Eye, focal = s.Offset + s.Focal;
  camera->SetPosition(eye.x, eye.y, eye.z);
  camera->SetFocalPoint(focal.x, focal.y, focal.z);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(s.Near, s.Far);
  vtkPhongSoftwareRenderer::Settings settings;
  settings.VTKCompatible = false;
  settings.ShadingOverride = vtkPhongSoftwareRenderer::PHONG;
  software.Render(renderer, s.W, s.H, settings);
  return ToGlm(camera->GetCompositeProjectionTransformMatrix(double(s.W) / s.H, -1, 1));
}

/// The pass's float vertices: their error against the exact ones (into r), and their triangles
/// in window space when every vertex is drawn unclipped (else none, and r.FloatMismatches −1).
std::vector<FloatTriangle> FloatTriangles(const View& v, Result& r)
{
  const Scene& s = v.S;
  const std::vector<FloatVertex> fv = FloatVertices(s.Points, s.Offset, v.VP);
  bool allUnclipped = true;
  for (const FloatVertex& f : fv)
  {
    allUnclipped = allUnclipped && Unclipped(f.Clip, s.W, s.H);
    if (!Unclipped(f.Exact, s.W, s.H) || !Unclipped(f.Clip, s.W, s.H))
    {
      continue; // through the clipper: its vertices are not these
    }
    const double bound = WindowBound(f.Clip, f.Error, s.W, s.H);
    if (bound > r.VertexBound)
    {
      r.VertexBound = bound;
      r.WorstW = f.Exact.w, r.WorstErrorW = f.Error.w, r.WorstOffset = f.Offset;
    }
    r.VertexError =
      std::max(r.VertexError, glm::length(Window(f.Clip, s.W, s.H) - Window(f.Exact, s.W, s.H)));
  }
  r.FloatMismatches = allUnclipped ? 0 : -1;
  std::vector<FloatTriangle> ft;
  for (std::size_t k = 0; allUnclipped && k < fv.size(); k += 3)
  {
    FloatTriangle t;
    for (int j = 0; j < 3; ++j)
    {
      const dvec4& c = fv[k + j].Clip;
      t.S[j] = Window(c, s.W, s.H);
      t.Z[j] = c.z / c.w * 0.5 + 0.5;
    }
    t.Area =
      (t.S[1].x - t.S[0].x) * (t.S[2].y - t.S[0].y) - (t.S[1].y - t.S[0].y) * (t.S[2].x - t.S[0].x);
    t.Lo = glm::min(glm::min(t.S[0], t.S[1]), t.S[2]) - 1.0;
    t.Hi = glm::max(glm::max(t.S[0], t.S[1]), t.S[2]) + 1.0;
    ft.push_back(t);
  }
  return ft;
}

/// Compares one covered pixel's HDR colour with the double core at the exact point. Bound:
/// float shading of the exact point (16·u_f·(1 + |I|)), plus the shading change over the
/// position error: 1/256 px of snapping and the float weights over the triangle's extent.
void CompareShading(
  const View& v, const float* color, const dvec3& hit, double along, double extent, Result& r)
{
  const Scene& s = v.S;
  const phong::Vec3<double> ref = Shade(s, hit);
  const double footprint =
    along / glm::length(v.ToPixel(hit + dvec3(along, 0, 0)) - v.ToPixel(hit)); // world units per px
  const double dp = footprint / 128 + 64 * uf * (extent + glm::length(hit - (s.Offset + s.Eye)));
  double slope = 0;
  for (const dvec3& axis : { dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(-1, 0, 0), dvec3(0, -1, 0) })
  {
    const phong::Vec3<double> moved = Shade(s, hit + 2 * dp * axis); // both sides, ≥ first order
    slope = std::max({ slope, std::fabs(moved.x - ref.x), std::fabs(moved.y - ref.y),
      std::fabs(moved.z - ref.z) });
  }
  const double scale = std::max(1.0, ref.x);
  const double bound = (2 * slope + 64 * uf * (1 + ref.x)) / scale;
  double err = 0;
  for (int c = 0; c < 3; ++c)
  {
    r.Finite = r.Finite && std::isfinite(color[c]);
    err = std::max(err, std::fabs(double(color[c]) - ref[c]) / scale);
  }
  ++r.Covered;
  r.Measured = std::max(r.Measured, err);
  r.Bound = std::max(r.Bound, bound);
  r.OverBound += err > bound;
}

Result RenderAndCompare(const Scene& s)
{
  vtkPhongSoftwareRenderer software;
  View v{ s, Render(s, software), {}, dvec3(std::numeric_limits<double>::max()),
    dvec3(-std::numeric_limits<double>::max()), BoundaryEdges(s.Points) };
  v.Inv = glm::inverse(v.VP);
  for (const dvec3& p : s.Points)
  {
    v.Lo = glm::min(v.Lo, p), v.Hi = glm::max(v.Hi, p);
  }
  const phong::raster::Framebuffer& fb = software.GetFramebuffer();
  Result r;
  const std::vector<FloatTriangle> ft = FloatTriangles(v, r);
  glm::dvec2 ftLo(std::numeric_limits<double>::max()), ftHi(-std::numeric_limits<double>::max());
  for (const FloatTriangle& t : ft)
  {
    ftLo = glm::min(ftLo, t.Lo), ftHi = glm::max(ftHi, t.Hi);
  }
  const long long stride =
    std::max<long long>(1, static_cast<long long>(s.W) * s.H / 200000); // sampled
  for (long long i = 0; i < static_cast<long long>(s.W) * s.H; i += stride)
  {
    const int x = static_cast<int>(i % s.W), y = static_cast<int>(i / s.W);
    // The ray through the pixel centre, and its hit on the plane z = Offset.z.
    const dvec4 a = v.Inv * dvec4((x + 0.5) / s.W * 2 - 1, (y + 0.5) / s.H * 2 - 1, -1, 1);
    const dvec4 b = v.Inv * dvec4((x + 0.5) / s.W * 2 - 1, (y + 0.5) / s.H * 2 - 1, 1, 1);
    const dvec3 o = dvec3(a) / a.w, d = dvec3(b) / b.w - o;
    const double t = (s.Offset.z - o.z) / d.z;
    const dvec3 hit = o + t * d, q = hit - s.Offset;
    const bool inDepth = t > 1e-9 && t < 1 - 1e-9;
    const double margin = 1e-3 * t * glm::length(d) + 1e-12; // ≫ 1/64 px here: no edge nearby
    const bool nearAny = inDepth && q.x > v.Lo.x - margin && q.y > v.Lo.y - margin &&
      q.x < v.Hi.x + margin && q.y < v.Hi.y + margin;
    ExactSample exact = nearAny ? ExactAt(v, q, hit, margin) : ExactSample();
    exact.Ambiguous = exact.Ambiguous || !(std::fabs(t) > 1e-9 && std::fabs(1 - t) > 1e-9);
    const bool covered = fb.Depth[i] < 1.f;
    bool floatInside = false, floatAmbiguous = false;
    if (r.FloatMismatches >= 0)
    {
      FloatAt(v, ft, ftLo, ftHi, glm::dvec2(x + 0.5, y + 0.5), floatInside, floatAmbiguous);
      if (!floatAmbiguous)
      {
        r.FloatMismatches += covered != floatInside;
        ++r.FloatCompared;
      }
    }
    if (exact.Ambiguous)
    {
      continue;
    }
    ++r.CoverageCompared;
    r.Mismatches += covered != (exact.Inside && inDepth);
    r.PassOnly += covered && !(exact.Inside && inDepth);
    if (covered && exact.Inside)
    {
      CompareShading(v, &fb.Color[3 * i], hit, 1e-6 * t * glm::length(d), exact.Extent, r);
    }
  }
  return r;
}

/// A square of two triangles, side 2·half, centred at the origin of the plane.
std::vector<dvec3> Square(double half)
{
  return { { -half, -half, 0 }, { half, -half, 0 }, { half, half, 0 }, { -half, -half, 0 },
    { half, half, 0 }, { -half, half, 0 } };
}
} // namespace

TEST(ExtremePass, FloatRendererAgainstTheDoubleCore)
{
  std::vector<Scene> scenes;
  Scene base;
  base.Name = "ground square (reference scene)";
  base.Points = Square(1.0);
  scenes.push_back(base);
  Scene nearPlane = base; // reaches behind the eye: clipped at the near plane
  nearPlane.Name = "triangle crossing the near plane and behind the eye";
  nearPlane.Points = { { -3, -6, 0 }, { 3, -6, 0 }, { 0, 3, 0 } };
  nearPlane.Eye = dvec3(0.1, -2.0, 0.4);
  nearPlane.Near = 0.05;
  scenes.push_back(nearPlane);
  // One vertex 3e7 away: within the guard band (it projects 107 px above the screen) and the
  // far plane, so nothing is clipped. The draw's origin, the mesh centre, is 1.5e7 from the
  // near vertices, and their clip coordinates in float are differences of terms of 1e7:
  // uncertain by more than their w, so their coverage is not determined in float (the note).
  Scene far = base;
  far.Name = "wedge to a vertex 3e7 away (far plane 1e9)";
  far.Points = { { -1, -1, 0 }, { 1, -1, 0 }, { 0, 3e7, 0 } };
  far.Far = 1e9;
  scenes.push_back(far);
  // Slivers of aspect 1e9 inside a tiling of the square: a vertex 4e-9 off each side of the
  // diagonal splits each half into three, one of them a sliver along the diagonal. Pixel
  // centres on the diagonal fall in or beside the slivers, whose weights have areas of 1e-9.
  Scene sliver = base;
  sliver.Name = "sliver triangles, aspect 1e9, tiling a square";
  sliver.Points.clear();
  const dvec3 c00(-1, -1, 0), c10(1, -1, 0), c11(1, 1, 0), c01(-1, 1, 0);
  for (const auto& half :
    { std::array<dvec3, 3>{ c00, c11, c01 }, std::array<dvec3, 3>{ c11, c00, c10 } })
  {
    const dvec3 m = half[0] == c00 ? dvec3(-0.3, -0.3 + 4e-9, 0) : dvec3(0.4, 0.4 - 4e-9, 0);
    sliver.Points.insert(
      sliver.Points.end(), { half[0], half[1], m, half[1], half[2], m, half[2], half[0], m });
  }
  scenes.push_back(sliver);
  // 1M triangles (a 1000×500 grid of cell pairs) tiling a 0.006-unit square around the view's
  // centre, which an odd window puts on a pixel centre: that pixel is covered (0.16 px inside
  // the square), its neighbours are not, whichever of the tiny triangles holds the centre.
  Scene million = base;
  million.Name = "1M triangles in one pixel";
  million.W = 161, million.H = 121;
  million.Points.clear();
  million.Points.reserve(3000000);
  const double side = 0.006;
  for (int j = 0; j < 500; ++j)
  {
    for (int i = 0; i < 1000; ++i)
    {
      const double x0 = side * (i / 1000.0 - 0.5), x1 = side * ((i + 1) / 1000.0 - 0.5),
                   y0 = side * (j / 500.0 - 0.5), y1 = side * ((j + 1) / 500.0 - 0.5);
      million.Points.insert(million.Points.end(),
        { { x0, y0, 0 }, { x1, y0, 0 }, { x1, y1, 0 }, { x0, y0, 0 }, { x1, y1, 0 },
          { x0, y1, 0 } });
    }
  }
  scenes.push_back(million);
  Scene tiny = base; // the one pixel centre is off the square's diagonal (0.35 units)
  tiny.Name = "1×1 window";
  tiny.W = tiny.H = 1;
  tiny.Focal = dvec3(0.3, -0.2, 0);
  scenes.push_back(tiny);
  Scene huge = base;
  huge.Name = "7680×4320 window (200K pixels sampled)";
  huge.W = 7680, huge.H = 4320;
  scenes.push_back(huge);
  for (double offset : { 1e4, 1e6, 1e8 })
  {
    Scene moved = base;
    moved.Name = "ground square at offset " + extreme::Number(offset);
    moved.Offset = dvec3(offset, -offset, offset);
    scenes.push_back(moved);
  }
  for (const Scene& s : scenes)
  {
    const Result r = RenderAndCompare(s);
    std::printf("[%s] pass-only %lld, covered %lld, mismatches %lld (%lld against the float "
                "vertices), over bound %lld, bound %.3g, measured %.3g, vertices %.3g px off "
                "(bound %.3g px)\n",
      s.Name.c_str(), r.PassOnly, r.Covered, r.Mismatches, r.FloatMismatches, r.OverBound, r.Bound,
      r.Measured, r.VertexError, r.VertexBound);
    // Coverage against the exact vertices is determined in float where the vertices' window
    // positions are, to within the 1/64 px band.
    const bool determined = r.VertexBound < 1.0 / 64;
    std::string note = std::to_string(r.Covered) + " px shaded and compared, " +
      std::to_string(r.Mismatches) + " coverage mismatches in " +
      std::to_string(r.CoverageCompared) + " px";
    if (r.FloatMismatches >= 0)
    {
      note += " (" + std::to_string(r.FloatMismatches) + " of " + std::to_string(r.FloatCompared) +
        " px against the pass's float vertices)";
    }
    if (!determined)
    {
      char text[320];
      std::snprintf(text, sizeof text,
        ": coverage is not determined in float there, a vertex %.2g from the draw's origin (the "
        "mesh centre) has |Δw| ≤ %.2g against w = %.2g (window bound %s px); they are %.0f px "
        "off",
        r.WorstOffset, r.WorstErrorW, r.WorstW, extreme::Number(r.VertexBound).c_str(),
        r.VertexError);
      note += text;
    }
    extreme::Check("pass (float) vs core (double)", s.Name, r.Bound, r.Measured, r.Finite, note);
    EXPECT_LE(r.VertexError, r.VertexBound) << s.Name;
    EXPECT_LE(r.FloatMismatches, 0) << s.Name;
    if (determined)
    {
      EXPECT_EQ(r.Mismatches, 0) << s.Name;
    }
    EXPECT_EQ(r.OverBound, 0) << s.Name;
    EXPECT_GT(r.Covered, 0) << s.Name << ": no pixel compared";
  }
}
