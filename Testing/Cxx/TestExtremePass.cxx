// Extreme cases of the float software renderer against the double core: planar triangles lit by
// a positional light, textbook Phong per pixel; each covered pixel against the double equation
// at the exact ray-plane point of its centre, coverage against exact barycentrics (ExtremeTable.h).
// Coverage is also checked against the triangles of the pass's own float vertices (its float
// vertex path replicated here), and those vertices against the exact ones within a bound from
// float rounding: where that bound exceeds the 1/64 px band, coverage against the exact vertices
// is not determined in float, and the table says by how much it may differ.
#include "ExtremeTable.h"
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
#include <limits>

namespace
{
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
  long long Covered = 0, Mismatches = 0, OverBound = 0, PassOnly = 0;
  long long FloatMismatches = -1; ///< against the pass's float vertices; −1: some are clipped
  long long FloatCompared = 0;
  double VertexError = 0, VertexBound = 0;             ///< px, over the vertices drawn unclipped
  double WorstW = 0, WorstErrorW = 0, WorstOffset = 0; ///< that vertex, when its bound is ∞
  bool Finite = true;
};

const double uf = std::numeric_limits<float>::epsilon() / 2;

/// A vertex as the pass computes it, replicated: points relative to the middle of their bounds
/// (vtkPhongMeshCache) rounded to float, the matrix clip ← centred point composed in double and
/// rounded to float (vtkPhongSoftwareRenderer's Transforms), clip = M·p in float as
/// Rendering/Core does it (glm: (m0·x + m1·y) + (m2·z + m3)). Error: a bound on |clip − vp·P|
/// per coordinate. Each term M_ij·p_j carries at most five roundings of u_f (the point, the
/// matrix entry, the product, the two sums; fewer for m3), so the error is within
/// γ_5·Σ_j |M_ij|·|p_j| (p_3 = 1) of the exact M, p; of the rounded ones summed here, γ_7.
struct FloatVertex
{
  dvec4 Clip, Exact, Error;
  double Offset = 0; ///< distance from the draw's origin (the mesh centre)
};

std::vector<FloatVertex> FloatVertices(const Scene& s, const glm::dmat4& vp)
{
  dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const dvec3& p : s.Points)
  {
    lo = glm::min(lo, s.Offset + p), hi = glm::max(hi, s.Offset + p);
  }
  const dvec3 centre = (lo + hi) * 0.5;
  glm::dmat4 translation(1.0);
  translation[3] = dvec4(centre, 1.0);
  const glm::mat4 toClip(vp * translation);
  const double gamma = 7 * uf / (1 - 7 * uf);
  std::vector<FloatVertex> out;
  for (const dvec3& p : s.Points)
  {
    const glm::vec3 pf(s.Offset + p - centre);
    FloatVertex v;
    v.Clip = dvec4(toClip * glm::vec4(pf, 1.f));
    v.Exact = vp * dvec4(s.Offset + p, 1.0);
    v.Offset = glm::length(s.Offset + p - centre);
    for (int i = 0; i < 4; ++i)
    {
      v.Error[i] = gamma *
        (std::fabs(toClip[0][i]) * std::fabs(pf.x) + std::fabs(toClip[1][i]) * std::fabs(pf.y) +
          std::fabs(toClip[2][i]) * std::fabs(pf.z) + std::fabs(toClip[3][i]));
    }
    out.push_back(v);
  }
  return out;
}

/// Window position (px) of a clip-space point in front of the eye.
glm::dvec2 Window(const dvec4& c, int w, int h)
{
  return { (c.x / c.w * 0.5 + 0.5) * w, (c.y / c.w * 0.5 + 0.5) * h };
}

/// Whether the rasteriser draws the vertex as it is (in front of the near plane, inside the
/// guard band: Rendering/Core's vertexFlags()), not through the clipper.
bool Unclipped(const dvec4& c, int w, int h)
{
  const double gx = 1 + 2.0 * phong::raster::Rasterizer::GuardBandPixels / w,
               gy = 1 + 2.0 * phong::raster::Rasterizer::GuardBandPixels / h;
  return c.w > 0 && c.z >= -c.w && std::fabs(c.x) <= gx * c.w && std::fabs(c.y) <= gy * c.w;
}

/// Bound (px) on the window position of a vertex with clip error e: over the box x ± e.x,
/// w ± e.w, x/w stays within (e.x·w + |x|·e.w) / (w·(w − e.w)) of x/w, and is unbounded once
/// w − e.w ≤ 0 (the vertex may be behind the eye); plus the float projection's own roundings
/// (1/w, the product, +½, ·W: 4 u_f of the window coordinate) and 1/512 px of snapping.
double WindowBound(const dvec4& c, const dvec4& e, int w, int h)
{
  if (!(c.w - e.w > 0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double dx = (e.x * c.w + std::fabs(c.x) * e.w) / (c.w * (c.w - e.w)) * 0.5 * w,
               dy = (e.y * c.w + std::fabs(c.y) * e.w) / (c.w * (c.w - e.w)) * 0.5 * h;
  const glm::dvec2 p = Window(c, w, h);
  return std::hypot(
    dx + 4 * uf * std::fabs(p.x) + 1.0 / 512, dy + 4 * uf * std::fabs(p.y) + 1.0 / 512);
}

/// The triangles of the pass's float vertices in window space (double from then on), when every
/// vertex is drawn unclipped.
struct FloatTriangle
{
  glm::dvec2 S[3];
  double Z[3], Area;
  glm::dvec2 Lo, Hi;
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

Result RenderAndCompare(const Scene& s)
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
  vtkPhongSoftwareRenderer software;
  vtkPhongSoftwareRenderer::Settings settings;
  settings.VTKCompatible = false;
  settings.ShadingOverride = vtkPhongSoftwareRenderer::PHONG;
  software.Render(renderer, s.W, s.H, settings);
  const phong::raster::Framebuffer& fb = software.GetFramebuffer();
  const glm::dmat4 vp =
    ToGlm(camera->GetCompositeProjectionTransformMatrix(double(s.W) / s.H, -1, 1));
  const glm::dmat4 inv = glm::inverse(vp);
  auto toPixel = [&](const dvec3& p)
  {
    const dvec4 c = vp * dvec4(p, 1.0);
    return glm::dvec2((c.x / c.w * 0.5 + 0.5) * s.W, (c.y / c.w * 0.5 + 0.5) * s.H);
  };
  dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const dvec3& p : s.Points)
  {
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  Result r;
  // The pass's float vertices: their error against the exact ones, and their triangles.
  const std::vector<FloatVertex> fv = FloatVertices(s, vp);
  bool allUnclipped = true;
  for (const FloatVertex& v : fv)
  {
    allUnclipped = allUnclipped && Unclipped(v.Clip, s.W, s.H);
    if (!Unclipped(v.Exact, s.W, s.H) || !Unclipped(v.Clip, s.W, s.H))
    {
      continue; // through the clipper: its vertices are not these
    }
    const double bound = WindowBound(v.Clip, v.Error, s.W, s.H);
    if (bound > r.VertexBound)
    {
      r.VertexBound = bound;
      r.WorstW = v.Exact.w, r.WorstErrorW = v.Error.w, r.WorstOffset = v.Offset;
    }
    r.VertexError =
      std::max(r.VertexError, glm::length(Window(v.Clip, s.W, s.H) - Window(v.Exact, s.W, s.H)));
  }
  std::vector<FloatTriangle> ft;
  glm::dvec2 ftLo(std::numeric_limits<double>::max()), ftHi(-std::numeric_limits<double>::max());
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
    ftLo = glm::min(ftLo, t.Lo), ftHi = glm::max(ftHi, t.Hi);
    ft.push_back(t);
  }
  r.FloatMismatches = allUnclipped ? 0 : -1;
  const long long stride =
    std::max<long long>(1, static_cast<long long>(s.W) * s.H / 200000); // sampled
  for (long long i = 0; i < static_cast<long long>(s.W) * s.H; i += stride)
  {
    const int x = static_cast<int>(i % s.W), y = static_cast<int>(i / s.W);
    // The ray through the pixel centre, and its hit on the plane z = Offset.z.
    const dvec4 a = inv * dvec4((x + 0.5) / s.W * 2 - 1, (y + 0.5) / s.H * 2 - 1, -1, 1);
    const dvec4 b = inv * dvec4((x + 0.5) / s.W * 2 - 1, (y + 0.5) / s.H * 2 - 1, 1, 1);
    const dvec3 o = dvec3(a) / a.w, d = dvec3(b) / b.w - o;
    const double t = (s.Offset.z - o.z) / d.z;
    const dvec3 hit = o + t * d;
    const bool inDepth = t > 1e-9 && t < 1 - 1e-9;
    bool inside = false, ambiguous = !(std::fabs(t) > 1e-9 && std::fabs(1 - t) > 1e-9);
    double extent = 0;
    const dvec3 q = hit - s.Offset;
    const double margin = 1e-3 * t * glm::length(d) + 1e-12; // ≫ 1/64 px here: no edge nearby
    const bool nearAny =
      q.x > lo.x - margin && q.y > lo.y - margin && q.x < hi.x + margin && q.y < hi.y + margin;
    for (std::size_t k = 0; inDepth && nearAny && k < s.Points.size(); k += 3)
    {
      const dvec3 &v0 = s.Points[k], &v1 = s.Points[k + 1], &v2 = s.Points[k + 2];
      if (q.x < std::min({ v0.x, v1.x, v2.x }) - margin ||
        q.x > std::max({ v0.x, v1.x, v2.x }) + margin ||
        q.y < std::min({ v0.y, v1.y, v2.y }) - margin ||
        q.y > std::max({ v0.y, v1.y, v2.y }) + margin)
      {
        continue;
      }
      double lambda[3];
      bool in = true;
      for (int e = 0; e < 3; ++e)
      {
        const dvec3 &p0 = s.Points[k + (e + 1) % 3], &p1 = s.Points[k + (e + 2) % 3],
                    &pe = s.Points[k + e];
        const glm::dvec2 edge(p1 - p0), nrm(-edge.y, edge.x);
        lambda[e] = glm::dot(nrm, glm::dvec2(q - p0)) / glm::dot(nrm, glm::dvec2(pe - p0));
        in = in && lambda[e] >= 0;
        // Distance to this edge in pixels (first order), for the snapping band.
        const dvec3 step =
          1e-6 * glm::length(q - p0 + dvec3(1e-300)) * dvec3(glm::normalize(nrm), 0.0);
        const double perWorld = glm::length(toPixel(hit + step) - toPixel(hit)) / glm::length(step);
        const double dist = std::fabs(glm::dot(glm::normalize(nrm), glm::dvec2(q - p0))) * perWorld;
        ambiguous = ambiguous || !(dist > 1.0 / 64);
      }
      if (in)
      {
        inside = true;
        for (int e = 0; e < 3; ++e)
        {
          extent = std::max(extent, glm::length(s.Points[k + e] - (hit - s.Offset)));
        }
      }
    }
    const bool covered = fb.Depth[i] < 1.f;
    // Against the triangles of the float vertices: exact edge functions and depth (affine in
    // window space, as the rasteriser interpolates it), 1/64 px from an edge excluded.
    const glm::dvec2 centre(x + 0.5, y + 0.5);
    bool floatInside = false, floatAmbiguous = false;
    for (std::size_t k = 0; allUnclipped && k < ft.size(); ++k)
    {
      const FloatTriangle& t = ft[k];
      if (glm::any(glm::lessThan(centre, ftLo)) || glm::any(glm::greaterThan(centre, ftHi)))
      {
        break;
      }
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
        floatAmbiguous = floatAmbiguous || !(std::fabs(e[j]) > glm::length(b - a) / 64);
        in = in && (t.Area > 0 ? e[j] >= 0 : e[j] <= 0);
      }
      if (in)
      {
        const double z = (e[0] * t.Z[0] + e[1] * t.Z[1] + e[2] * t.Z[2]) / t.Area;
        floatAmbiguous = floatAmbiguous || std::fabs(z - 1) < 1e-6 || std::fabs(z) < 1e-6;
        floatInside = floatInside || (z > 0 && z < 1);
      }
    }
    if (allUnclipped && !floatAmbiguous)
    {
      r.FloatMismatches += covered != floatInside;
      ++r.FloatCompared;
    }
    if (ambiguous)
    {
      continue;
    }
    r.Mismatches += covered != (inside && inDepth);
    r.PassOnly += covered && !(inside && inDepth);
    if (!covered || !inside)
    {
      continue;
    }
    ++r.Covered;
    // Bound: float shading of the exact point (16·u_f·(1 + |I|)), plus the shading change over
    // the position error: 1/256 px of snapping and the float weights over the triangle's extent.
    const phong::Vec3<double> ref = Shade(s, hit);
    const double footprint = 1.0 /
      glm::length(toPixel(hit + dvec3(1e-6 * t * glm::length(d), 0, 0)) - toPixel(hit)) * 1e-6 * t *
      glm::length(d);
    const double dp = footprint / 128 + 64 * uf * (extent + glm::length(hit - eye));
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
      const float v = fb.Color[3 * i + c];
      r.Finite = r.Finite && std::isfinite(v);
      err = std::max(err, std::fabs(double(v) - ref[c]) / scale);
    }
    r.Measured = std::max(r.Measured, err);
    r.Bound = std::max(r.Bound, bound);
    r.OverBound += err > bound;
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
  Scene sliver = base; // aspect 1e9
  sliver.Name = "sliver triangles, aspect 1e9";
  sliver.Points = { { -1, 0, 0 }, { 1, 0, 0 }, { 0, 2e-9, 0 }, { -1, 0.3, 0 }, { 1, 0.3, 0 },
    { 1, 0.3 + 2e-9, 0 } };
  scenes.push_back(sliver);
  Scene million = base; // 1M triangles in about one pixel (a fan of tiny slivers)
  million.Name = "1M triangles in one pixel";
  million.Points.clear();
  for (int k = 0; k < 1000000; ++k)
  {
    const double a0 = 2 * 3.14159265358979 * k / 1e6, a1 = 2 * 3.14159265358979 * (k + 1) / 1e6,
                 rad = 0.004;
    million.Points.insert(million.Points.end(),
      { { 0, 0, 0 }, { rad * std::cos(a0), rad * std::sin(a0), 0 },
        { rad * std::cos(a1), rad * std::sin(a1), 0 } });
  }
  scenes.push_back(million);
  Scene tiny = base;
  tiny.Name = "1×1 window";
  tiny.W = tiny.H = 1;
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
    std::string note = std::to_string(r.Covered) + " px compared, " + std::to_string(r.Mismatches) +
      " coverage mismatches";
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
  }
}
