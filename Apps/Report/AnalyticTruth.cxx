// SPDX-License-Identifier: BSD-3-Clause
// The analytic ground truth: exact sphere and torus ray-cast through a vtkCamera-equivalent
// camera and lit with the one Phong equation. See AnalyticTruth.h.
#include "AnalyticTruth.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

namespace phong
{
namespace truth
{
namespace
{
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = 3.14159265358979323846;

/// Both roots t0 <= t1 of |oc + t·d|² = radius² (|d| = 1), in the stable form: the
/// discriminant from the closest-approach offset (no b² − c cancellation), one root as
/// q = −(b + sign(b)√disc) and the other as c/q (no −b + √disc cancellation).
bool sphereRoots(const glm::dvec3& oc, const glm::dvec3& d, double radius, double& t0, double& t1)
{
  const double b = glm::dot(oc, d);
  const glm::dvec3 perp = oc - b * d;
  const double r2 = radius * radius;
  const double disc = r2 - glm::dot(perp, perp);
  if (!(disc >= 0))
  {
    return false; // also rejects NaN
  }
  const double c = glm::dot(oc, oc) - r2;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  if (q == 0)
  {
    t0 = t1 = 0; // b = 0 and disc = 0: tangent at the origin itself
    return true;
  }
  t0 = c / q;
  t1 = q;
  if (t0 > t1)
  {
    std::swap(t0, t1);
  }
  return true;
}

/// A root of fn in the bracket [a, b] (fn(a) and fn(b) on opposite sides of 0, fa = fn(a)):
/// Newton's step where it stays inside the shrinking bracket and converges fast enough,
/// bisection otherwise (rtsafe), to full double precision.
template <typename F, typename DF>
double refineRoot(const F& fn, const DF& dfn, double a, double b, double fa)
{
  const bool lowA = fa <= 0;
  double x = 0.5 * (a + b);
  double dx = b - a, dxOld = dx;
  for (int it = 0; it < 200; ++it)
  {
    const double fx = fn(x);
    if (fx == 0)
    {
      return x;
    }
    ((fx <= 0) == lowA ? a : b) = x;
    const double dfx = dfn(x);
    double next = x - fx / dfx;
    if (!(next > a && next < b) || std::abs(2 * (next - x)) > std::abs(dxOld))
    {
      next = 0.5 * (a + b); // Newton left the bracket or is crawling: bisect
    }
    dxOld = dx;
    dx = next - x;
    const double scale = std::max(std::abs(a), std::abs(b));
    if (std::abs(dx) <= kEps * scale || b - a <= 2 * kEps * scale)
    {
      return next;
    }
    x = next;
  }
  return x;
}

/// The torus along a local ray p(s) = o + s·d, |d| = 1. f and its derivatives are evaluated
/// directly from p(s), not from the expanded quartic's coefficients (which cancel badly near
/// the surface): f = F1·F2 with F1 = (ρ−R)² + z² − r² (the sign, since F2 = (ρ+R)² + z² − r²
/// ≥ R² − r² > 0) and f' = 4A(p·d) − 8R²(x dx + y dy), f'' = 8(p·d)² + 4A − 8R²(dx² + dy²),
/// A = |p|² + R² − r².
struct TorusAlongRay
{
  glm::dvec3 O, D;
  double R, r;
  double PointError; ///< absolute error of p(s): rounding of the ray and of its transform

  glm::dvec3 point(double s) const { return this->O + s * this->D; }
  double f(double s, double* error = nullptr) const
  {
    const glm::dvec3 p = this->point(s);
    const double rho = std::sqrt(p.x * p.x + p.y * p.y);
    const double u = rho - this->R, v = rho + this->R, z2 = p.z * p.z, r2 = this->r * this->r;
    const double F1 = u * u + z2 - r2, F2 = v * v + z2 - r2;
    if (error)
    {
      // |∇F1| = 2·dist(p, core circle), |∇F2| ≤ 2(ρ + R + |z|); a few ulp of the terms on top.
      const double e1 = 2 * std::sqrt(u * u + z2) * this->PointError + 4 * kEps * (u * u + z2 + r2);
      const double e2 = 2 * (v + std::abs(p.z)) * this->PointError + 4 * kEps * (v * v + z2 + r2);
      *error = 4 * (e1 * std::abs(F2) + e2 * std::abs(F1));
    }
    return F1 * F2;
  }
  double d1(double s) const
  {
    const glm::dvec3 p = this->point(s);
    const double A = glm::dot(p, p) + this->R * this->R - this->r * this->r;
    return 4 * A * glm::dot(p, this->D) -
      8 * this->R * this->R * (p.x * this->D.x + p.y * this->D.y);
  }
  double d2(double s) const
  {
    const glm::dvec3 p = this->point(s);
    const double A = glm::dot(p, p) + this->R * this->R - this->r * this->r;
    const double pd = glm::dot(p, this->D);
    return 8 * pd * pd + 4 * A -
      8 * this->R * this->R * (this->D.x * this->D.x + this->D.y * this->D.y);
  }
};

/// The critical points of f in (0, L), ascending: the roots of the cubic f' with a sign
/// change. f'' is a quadratic whose roots split [0, L] into pieces where f' is monotonic, so
/// each piece holds at most one root of f', bracketed by a sign change. (A root of f' without
/// a sign change is no extremum, and f stays monotonic across it.)
int criticalPoints(const TorusAlongRay& tr, double L, double crit[3])
{
  // f''(s) = 12(s + g)² − 4g² + 4e − 8R²a2 = 0 at s = −g ± √D2, with D2 = (g² − e + 2R²a2)/3
  // and g² − |O|² written as −|O⊥|² (the offset of O perpendicular to D) to avoid cancelling.
  const double g = glm::dot(tr.O, tr.D);
  const glm::dvec3 perp = tr.O - g * tr.D;
  const double a2 = tr.D.x * tr.D.x + tr.D.y * tr.D.y;
  const double D2 = (2 * tr.R * tr.R * a2 - glm::dot(perp, perp) - tr.R * tr.R + tr.r * tr.r) / 3;
  double bounds[4];
  int nb = 0;
  bounds[nb++] = 0;
  if (D2 > 0)
  {
    const double h = std::sqrt(D2);
    for (const double s : { -g - h, -g + h })
    {
      if (s > 0 && s < L)
      {
        bounds[nb++] = s;
      }
    }
  }
  bounds[nb++] = L;
  const auto d1 = [&](double s) { return tr.d1(s); };
  const auto d2 = [&](double s) { return tr.d2(s); };
  int nc = 0;
  double da = tr.d1(bounds[0]);
  for (int k = 0; k + 1 < nb; ++k)
  {
    const double db = tr.d1(bounds[k + 1]);
    if ((da <= 0) != (db <= 0))
    {
      const double c = refineRoot(d1, d2, bounds[k], bounds[k + 1], da);
      if (c > 0 && c < L)
      {
        crit[nc++] = c;
      }
    }
    da = db;
  }
  return nc;
}

/// The smallest root of f in [0, L]: the critical points cut [0, L] into monotonic pieces,
/// each with at most one root; the first piece with a sign change is refined, and a critical
/// point where |f| is within its rounding error of 0 is a tangent (grazing) hit. `entry` >= 0:
/// s = 0 is the padded bounding-sphere entry, known to be outside, and the sphere is entered
/// at s = entry; f(0) within rounding of 0 is then a hit there: on the outer equator the torus
/// touches its bounding sphere, a ray skimming it enters both at once, and f(0)'s rounded sign
/// would otherwise call the entry inside.
bool firstTorusRoot(const TorusAlongRay& tr, double L, double entry, double& root)
{
  double crit[3];
  const int nc = criticalPoints(tr, L, crit);
  const auto f = [&](double s) { return tr.f(s); };
  const auto d1 = [&](double s) { return tr.d1(s); };
  double error0 = 0, a = 0, fa = tr.f(0, &error0);
  if (entry >= 0 && fa <= error0)
  {
    root = entry;
    return true;
  }
  for (int k = 0; k <= nc; ++k)
  {
    const double b = k < nc ? crit[k] : L;
    double error = 0;
    const double fb = tr.f(b, &error);
    if ((fa <= 0) != (fb <= 0))
    {
      root = refineRoot(f, d1, a, b, fa);
      return true;
    }
    if (k < nc && std::abs(fb) <= error)
    {
      root = b;
      return true;
    }
    a = b;
    fa = fb;
  }
  return false;
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Camera

CameraFrame::CameraFrame(const Camera& camera)
  : Position(camera.Position)
  , Parallel(camera.Parallel)
  , Width(camera.Width)
  , Height(camera.Height)
{
  // vtkPerspectiveTransform::SetupCamera: sideways = normalize(up × n), orthoUp = n × sideways
  // with n = −forward; the view up is re-orthogonalised exactly as OrthogonalizeViewUp does.
  this->Forward = glm::normalize(camera.FocalPoint - camera.Position);
  this->Right = glm::normalize(glm::cross(this->Forward, camera.ViewUp));
  this->Up = glm::cross(this->Right, this->Forward);
  const double aspect = static_cast<double>(camera.Width) / static_cast<double>(camera.Height);
  this->HalfHeight =
    camera.Parallel ? camera.ParallelScale : std::tan(camera.ViewAngle * kPi / 360);
  this->HalfWidth = this->HalfHeight * aspect;
}

Ray CameraFrame::windowRay(double wx, double wy) const
{
  // NDC of the window point, window centre (0, 0), y = 0 the bottom of the image.
  const double x = 2 * wx / this->Width - 1;
  const double y = 2 * wy / this->Height - 1;
  const glm::dvec3 offset = (x * this->HalfWidth) * this->Right + (y * this->HalfHeight) * this->Up;
  if (this->Parallel)
  {
    return Ray{ this->Position + offset, this->Forward };
  }
  return Ray{ this->Position, glm::normalize(this->Forward + offset) };
}

double CameraFrame::footprint(double t) const
{
  const double unit = 2 * this->HalfHeight / this->Height;
  return this->Parallel ? unit : unit * t;
}

Ray pixelRay(const Camera& camera, int i, int j)
{
  return CameraFrame(camera).pixelRay(i, j);
}

// ---------------------------------------------------------------------------------------------
// Intersections

bool intersect(const Sphere& sphere, const Ray& ray, double tMin, Hit& hit)
{
  double t0, t1;
  if (!sphereRoots(ray.Origin - sphere.Center, ray.Direction, sphere.Radius, t0, t1))
  {
    return false;
  }
  const double t = t0 > tMin ? t0 : t1;
  if (!(t > tMin))
  {
    return false;
  }
  hit.T = t;
  hit.Point = ray.Origin + t * ray.Direction;
  hit.Normal = glm::normalize(hit.Point - sphere.Center);
  return true;
}

bool intersect(const Torus& torus, const Ray& ray, double tMin, Hit& hit)
{
  // Into local coordinates with the inverse of the rigid ToWorld (the transposed rotation).
  const glm::dmat3 rotation(torus.ToWorld);
  const glm::dvec3 shift(torus.ToWorld[3]);
  const glm::dmat3 toLocal = glm::transpose(rotation);
  const glm::dvec3 o = toLocal * (ray.Origin - shift);
  const glm::dvec3 d = glm::normalize(toLocal * ray.Direction);

  // Clip to the bounding sphere, padded by the rounding of its roots so that the entry point
  // is surely outside, and restart from there: s stays within 2(R + r), well conditioned.
  const double bound = torus.R + torus.r;
  double t0, t1;
  if (!sphereRoots(o, d, bound, t0, t1))
  {
    return false;
  }
  const double pad = 8 * kEps * (glm::length(o) + bound);
  const double lo = std::max(t0 - pad, tMin), hi = t1 + pad;
  if (!(hi > lo))
  {
    return false;
  }
  const double pointError =
    4 * kEps * (glm::length(ray.Origin) + glm::length(shift) + glm::length(o) + bound);
  const TorusAlongRay tr{ o + lo * d, d, torus.R, torus.r, pointError };
  double s;
  if (!firstTorusRoot(tr, hi - lo, lo > tMin ? t0 - lo : -1.0, s) || !(lo + s > tMin))
  {
    return false;
  }
  // Exact normal: from the nearest point of the core circle to p.
  const glm::dvec3 p = tr.point(s);
  const double rho = std::sqrt(p.x * p.x + p.y * p.y);
  const glm::dvec3 n =
    rho > 0 ? p - (torus.R / rho) * glm::dvec3(p.x, p.y, 0) : glm::dvec3(0, 0, p.z);
  hit.T = lo + s;
  hit.Point = ray.Origin + hit.T * ray.Direction;
  hit.Normal = glm::normalize(rotation * glm::normalize(n));
  return true;
}

bool AnalyticScene::firstHit(const Ray& ray, Hit& hit) const
{
  bool found = false;
  Hit candidate;
  const auto keep = [&](int object)
  {
    if (!found || candidate.T < hit.T)
    {
      hit = candidate;
      hit.Object = object;
      found = true;
    }
  };
  for (std::size_t k = 0; k < this->Spheres.size(); ++k)
  {
    if (intersect(this->Spheres[k], ray, 0.0, candidate))
    {
      keep(static_cast<int>(k));
    }
  }
  for (std::size_t k = 0; k < this->Tori.size(); ++k)
  {
    if (intersect(this->Tori[k], ray, 0.0, candidate))
    {
      keep(static_cast<int>(this->Spheres.size() + k));
    }
  }
  return found;
}

// ---------------------------------------------------------------------------------------------
// The image

namespace
{
// Occlusion contours. On one smooth sheet, hits of neighbouring pixel rays are about a pixel
// footprint apart across the view (footprint(T) × 1 or √2), stretched by 1/|N·V| where the
// surface is tilted away. Across an occlusion contour (the front of the tube hiding its back)
// they are a depth gap apart. Three cases by the distance d of the two hits:
//  - d <= max(2, 1.5 / c) footprints, c = max(|N·V| of the two, 1/16): one sheet (a gap this
//    small is at most a pixel or so of the occluded sheet anyway).
//  - d > 4 footprints / c: a discontinuity. The larger |N·V| is used
//    because at an occlusion the occluder is grazing (|N·V| -> 0 would excuse any gap) while the
//    occluded sheet is not; on one sheet the two differ little (by about √3 from the first to
//    the second pixel off a silhouette, where |N·V| grows like the square root of the
//    distance), which the factor 4 absorbs.
//  - in between, where both sheets can be grazing (near the cusps where an occlusion contour
//    ends): bisect the window segment between the two pixel centres with real rays, each time
//    keeping the half whose hits are further apart. On one sheet the distance halves with the
//    segment (after 6 halvings ~1/64 of d, a few times that where |N·V| varies fast); a jump
//    stays whole in one half however fine the split. More than d/4 left is a discontinuity.

/// Distance threshold case 3: whether the sheet between window points a and b splits apart.
bool splitsApart(const AnalyticScene& scene, const CameraFrame& frame, glm::dvec2 wa, glm::dvec3 pa,
  glm::dvec2 wb, glm::dvec3 pb, int object)
{
  const double d0 = glm::length(pa - pb);
  for (int level = 0; level < 6; ++level)
  {
    const glm::dvec2 wm = 0.5 * (wa + wb);
    Hit mid;
    if (!scene.firstHit(frame.windowRay(wm.x, wm.y), mid) || mid.Object != object)
    {
      return true; // background or another object in between
    }
    if (glm::length(mid.Point - pa) > glm::length(mid.Point - pb))
    {
      wb = wm, pb = mid.Point;
    }
    else
    {
      wa = wm, pa = mid.Point;
    }
  }
  return glm::length(pa - pb) > d0 / 4;
}

/// Whether covered pixel a = (i, j) and its neighbour b = (i + di, j + dj) meet on a contour.
bool contourBetween(const TruthImage& image, const CameraFrame& frame, const AnalyticScene& scene,
  int i, int j, int di, int dj)
{
  const std::size_t a = image.index(i, j), b = image.index(i + di, j + dj);
  if (!image.Covered[b] || image.Object[b] != image.Object[a])
  {
    return true;
  }
  const double d = glm::length(image.Point[a] - image.Point[b]);
  const double step = frame.footprint(std::max(image.Depth[a], image.Depth[b])) *
    ((di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
  if (d <= 2 * step)
  {
    return false;
  }
  const glm::dvec2 wa(i + 0.5, j + 0.5), wb(i + di + 0.5, j + dj + 0.5);
  const double cosine =
    std::max({ std::abs(glm::dot(image.Normal[a], frame.windowRay(wa.x, wa.y).Direction)),
      std::abs(glm::dot(image.Normal[b], frame.windowRay(wb.x, wb.y).Direction)), 1.0 / 16 });
  const double sheet = step / cosine; // the distance on one sheet tilted by the larger cosine
  if (d <= 1.5 * sheet)
  {
    return false;
  }
  return d > 4 * sheet ||
    splitsApart(scene, frame, wa, image.Point[a], wb, image.Point[b], image.Object[a]);
}

/// One pixel: first hit, the equation with the normal turned to the eye, the specular term.
void shadePixel(TruthImage& image, const AnalyticScene& scene, const CameraFrame& frame,
  const Material<double>& material, const Material<double>& specularOnly,
  const Scene<double>& lights, bool vtkCompatible, int i, int j)
{
  const std::size_t k = image.index(i, j);
  const Ray ray = frame.pixelRay(i, j);
  Hit hit;
  if (!scene.firstHit(ray, hit))
  {
    return; // the defaults: background
  }
  const glm::dvec3 n = glm::dot(hit.Normal, ray.Direction) > 0 ? -hit.Normal : hit.Normal;
  const glm::dvec3 color = evaluate(vtkCompatible, material, lights, hit.Point, n);
  const glm::dvec3 specular = evaluate(vtkCompatible, specularOnly, lights, hit.Point, n);
  image.Color[3 * k] = color.x;
  image.Color[3 * k + 1] = color.y;
  image.Color[3 * k + 2] = color.z;
  image.Specular[k] = (specular.x + specular.y + specular.z) / 3;
  image.Covered[k] = 1;
  image.Object[k] = hit.Object;
  image.Depth[k] = hit.T;
  image.Normal[k] = hit.Normal;
  image.Point[k] = hit.Point;
}
} // namespace

void markContours(TruthImage& image, const CameraFrame& frame, const AnalyticScene& scene)
{
  // Each pair once, from its lower-index pixel: bit k of links[a] says a meets its k-th forward
  // neighbour on a contour; a second pass gathers the bits on both pixels (no shared writes).
  static const int forward[4][2] = { { 1, 0 }, { -1, 1 }, { 0, 1 }, { 1, 1 } };
  const int W = image.Width, H = image.Height;
  std::vector<unsigned char> links(image.Covered.size(), 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, H),
    [&](const tbb::blocked_range<int>& rows)
    {
      for (int j = rows.begin(); j != rows.end(); ++j)
      {
        for (int i = 0; i < W; ++i)
        {
          const std::size_t a = image.index(i, j);
          for (int k = 0; k < 4; ++k)
          {
            const int ni = i + forward[k][0], nj = j + forward[k][1];
            const bool inside = ni >= 0 && ni < W && nj < H; // the image border is no silhouette
            const std::size_t b = inside ? image.index(ni, nj) : a;
            if (inside && (image.Covered[a] || image.Covered[b]) &&
              (!image.Covered[a] ||
                contourBetween(image, frame, scene, i, j, forward[k][0], forward[k][1])))
            {
              links[a] |= static_cast<unsigned char>(1 << k);
            }
          }
        }
      }
    });
  image.Contour.assign(image.Covered.size(), 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, H),
    [&](const tbb::blocked_range<int>& rows)
    {
      for (int j = rows.begin(); j != rows.end(); ++j)
      {
        for (int i = 0; i < W; ++i)
        {
          const std::size_t a = image.index(i, j);
          bool on = links[a] != 0;
          for (int k = 0; k < 4 && !on; ++k) // the pairs where a is the forward neighbour
          {
            const int pi = i - forward[k][0], pj = j - forward[k][1];
            on = pi >= 0 && pi < W && pj >= 0 && (links[image.index(pi, pj)] >> k & 1);
          }
          image.Contour[a] = image.Covered[a] && on ? 1 : 0;
        }
      }
    });
}

TruthImage renderTruth(const AnalyticScene& scene, const Camera& camera,
  const Material<double>& material, const Scene<double>& lights, bool vtkCompatible)
{
  TruthImage image;
  image.Width = std::max(camera.Width, 0);
  image.Height = std::max(camera.Height, 0);
  const std::size_t n =
    static_cast<std::size_t>(image.Width) * static_cast<std::size_t>(image.Height);
  image.Color.assign(3 * n, 0.0);
  image.Specular.assign(n, 0.0);
  image.Covered.assign(n, 0);
  image.Object.assign(n, -1);
  image.Depth.assign(n, std::numeric_limits<double>::infinity());
  image.Normal.assign(n, glm::dvec3(0));
  image.Point.assign(n, glm::dvec3(0));
  if (n == 0)
  {
    image.Contour.clear();
    return image;
  }
  const CameraFrame frame(camera);
  // Both equations gate specular on the light's N·L, not on kd: ka = kd = 0 leaves it alone.
  Material<double> specularOnly = material;
  specularOnly.Ambient = specularOnly.Diffuse = 0;
  tbb::parallel_for(tbb::blocked_range<int>(0, image.Height),
    [&](const tbb::blocked_range<int>& rows)
    {
      for (int j = rows.begin(); j != rows.end(); ++j)
      {
        for (int i = 0; i < image.Width; ++i)
        {
          shadePixel(image, scene, frame, material, specularOnly, lights, vtkCompatible, i, j);
        }
      }
    });
  markContours(image, frame, scene);
  return image;
}

} // namespace truth
} // namespace phong
