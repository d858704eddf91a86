// SPDX-License-Identifier: BSD-3-Clause
// The analytic ground truth (Apps/Report/AnalyticTruth.h) against independent evaluations:
// sphere hits and colours in long double by another formula, torus hits against a brute-force
// long-double march, pixel rays against glm's own projection matrices, image structure.
#include "AnalyticTruth.h"
#include "TruthTestUtil.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

using namespace phong::truth;

namespace
{
using namespace truthtest;
const double kInf = std::numeric_limits<double>::infinity();

/// A warm directional key light and a cool attenuated positional fill (or VTK's headlight
/// shortcut with the key light), built from the same literals in double and in long double.
template <typename T>
struct Lighting
{
  using V = phong::Vec3<T>;
  std::vector<phong::Light<T>> Lights = std::vector<phong::Light<T>>(2);
  phong::Scene<T> Scene;
  phong::Material<T> Material;
  Lighting(const glm::dvec3& eye, phong::SpecularModel model, bool headlight = false)
  {
    Lights[0].Direction = glm::normalize(V(-1, -0.5, -1)), Lights[0].Color = V(1.0, 0.9, 0.8);
    Lights[1].Positional = true, Lights[1].Position = V(3, 2, 4);
    Lights[1].Attenuation = V(1, 0.05, 0.01), Lights[1].Color = V(0.3, 0.4, 0.6);
    Scene.Lights = Lights.data(), Scene.NumberOfLights = headlight ? 1 : 2;
    Scene.VTKHeadlightOnly = headlight; // lit along the view axis, Eye.Direction
    Scene.AmbientLight = V(0.9, 0.9, 1.0), Scene.Model = model;
    Scene.Eye.Position = V(eye), Scene.Eye.Direction = glm::normalize(V(eye)); // focus at 0
    Material.Ambient = 0.1, Material.Diffuse = 0.7, Material.Specular = 0.3;
    Material.SpecularPower = 32, Material.DiffuseColor = V(0.8, 0.5, 0.3);
  }
  Lighting(const Lighting&) = delete; // Scene points into Lights
};

/// The sphere's first hit t > 0 by another formula, in long double: the centre projected onto
/// the ray at tca, the half chord √h2 about it.
bool sphereHitLD(const Sphere& s, const Ray& ray, LD& t, LD& h2)
{
  const LVec O = L(ray.Origin), D = L(ray.Direction), c = L(s.Center);
  const LD tca = glm::dot(c - O, D);
  const LVec closest = O + tca * D - c;
  h2 = LD(s.Radius) * s.Radius - glm::dot(closest, closest);
  t = h2 < 0 ? 0 : (tca > std::sqrt(h2) ? tca - std::sqrt(h2) : tca + std::sqrt(h2));
  return h2 >= 0 && t > 0;
}

Camera makeCamera(int w, int h, const glm::dvec3& eye)
{
  Camera c;
  c.Position = eye;
  c.FocalPoint = { 0, 0, 0 };
  c.ViewUp = { 0, 1, 0 };
  c.Width = w, c.Height = h;
  return c;
}

double relDiff(double a, LD b)
{
  return static_cast<double>(std::abs(a - b) / std::max<LD>(1, std::abs(b)));
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Sphere

TEST(AnalyticTruthSphere, HitsLieOnTheSphereAndAreTheFirstRoot)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  double worstOn = 0, worstT = 0;
  for (int k = 0; k < 20000; ++k)
  {
    const Sphere s{ { 100 * u(rng), 100 * u(rng), 100 * u(rng) }, std::pow(10.0, 2 * u(rng)) };
    const bool inside = k % 4 == 0; // from inside: the exit is the first root
    const glm::dvec3 dir = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    const glm::dvec3 target =
      s.Center + 0.999 * s.Radius * glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    const Ray ray{ inside ? target : target - (3 + u(rng)) * s.Radius * dir, dir };
    Hit hit;
    LD t, h2;
    ASSERT_TRUE(intersect(s, ray, 0, hit) && sphereHitLD(s, ray, t, h2)) << k;
    worstOn = std::max(worstOn, std::abs(glm::length(hit.Point - s.Center) / s.Radius - 1));
    worstT = std::max(worstT, static_cast<double>(std::abs(hit.T - t) / t));
  }
  std::printf(
    "sphere: worst | |p-c|/r - 1 | = %.3g, worst relative T error = %.3g\n", worstOn, worstT);
  EXPECT_LE(worstOn, 1e-12);
  EXPECT_LE(worstT, 1e-12);
}

TEST(AnalyticTruthSphere, HairlineMissMissesAndHairlineHitHits)
{
  // Near (distance 5) and far (distance 1e4, where b² − c in double would be off by 1e-8 r²).
  for (const double distance : { 5.0, 1e4 })
  {
    Camera cam = makeCamera(320, 240, { 0, 0, distance });
    cam.ViewAngle = distance > 100 ? 0.02 : 30;
    const Ray ray = pixelRay(cam, 200, 77);
    const glm::dvec3 centre(0.1, -0.05, 0);
    const LVec off = L(ray.Origin) +
      glm::dot(L(centre) - L(ray.Origin), L(ray.Direction)) * L(ray.Direction) - L(centre);
    const LD d = glm::length(off);
    const double margin = distance > 100 ? 1e-10 : 1e-12;
    Hit hit;
    AnalyticScene scene;
    for (const double sign : { -1.0, 1.0 })
    {
      const Sphere s{ centre, static_cast<double>(d * (1 + sign * margin)) };
      EXPECT_EQ(intersect(s, ray, 0, hit), sign > 0) << "distance " << distance << " sign " << sign;
      scene.Spheres = { s };
      const Lighting<double> light(cam.Position, phong::SpecularModel::Phong);
      const TruthImage img = renderTruth(scene, cam, light.Material, light.Scene, true);
      EXPECT_EQ(img.Covered[img.index(200, 77)], sign > 0 ? 1 : 0) << distance;
    }
  }
}

TEST(AnalyticTruthImage, SphereColoursEqualTheClosedForm)
{
  // Every pixel of a sphere image, both equations, Phong and Blinn-Phong, two lights or VTK's
  // headlight shortcut: colour, specular term and depth from the long-double hit.
  const Camera cam = makeCamera(160, 120, { 0.3, 0.2, 5 });
  AnalyticScene scene;
  scene.Spheres = { { { 0.1, -0.1, 0.2 }, 1.1 } };
  const double r = scene.Spheres[0].Radius;
  int checked = 0, skipped = 0;
  double worst = 0, worstDepth = 0;
  for (int variant = 0; variant < 8; ++variant)
  {
    const bool vtk = variant & 1, headlight = variant & 4;
    const auto model = variant & 2 ? phong::SpecularModel::BlinnPhong : phong::SpecularModel::Phong;
    const Lighting<double> light(cam.Position, model, headlight);
    Lighting<LD> exact(cam.Position, model, headlight);
    const TruthImage img = renderTruth(scene, cam, light.Material, light.Scene, vtk);
    const phong::Scene<LD>& s = exact.Scene;
    const phong::Material<LD> m = exact.Material;
    phong::Material<LD> specOnly = m;
    specOnly.Ambient = specOnly.Diffuse = 0;
    for (int j = 0; j < cam.Height; ++j)
    {
      for (int i = 0; i < cam.Width; ++i)
      {
        const std::size_t k = img.index(i, j);
        const Ray ray = pixelRay(cam, i, j);
        LD t = 0, h2 = 0;
        const bool hit = sphereHitLD(scene.Spheres[0], ray, t, h2);
        if (std::abs(h2) < 1e-8 * r * r)
        {
          ++skipped; // within 1e-4 r of the silhouette: the hit itself is ill-conditioned
          continue;
        }
        ASSERT_EQ(img.Covered[k], hit ? 1 : 0) << i << "," << j;
        if (!hit)
        {
          EXPECT_EQ(img.Color[3 * k], 0.0);
          EXPECT_EQ(img.Depth[k], kInf);
          continue;
        }
        const LVec p = L(ray.Origin) + t * L(ray.Direction);
        const LVec n = glm::normalize(p - L(scene.Spheres[0].Center));
        const LVec c = vtk ? phong::shadeVTK(m, s, p, n) : phong::shade(m, s, p, n);
        const LVec sp = vtk ? phong::shadeVTK(specOnly, s, p, n) : phong::shade(specOnly, s, p, n);
        for (int ch = 0; ch < 3; ++ch)
        {
          worst = std::max(worst, relDiff(img.Color[3 * k + ch], c[ch]));
        }
        worst = std::max(worst, relDiff(img.Specular[k], (sp.x + sp.y + sp.z) / 3));
        worstDepth = std::max(worstDepth, relDiff(img.Depth[k], t));
        EXPECT_EQ(img.Object[k], 0);
        ++checked;
      }
    }
  }
  std::printf("sphere colours: %d pixels checked, %d skipped at the silhouette, worst relative "
              "difference %.3g (depth %.3g)\n",
    checked, skipped, worst, worstDepth);
  EXPECT_GT(checked, 8 * 1000);
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(worstDepth, 1e-12);
}

TEST(AnalyticTruthImage, SphereContourIsAThinRingOnTheSilhouette)
{
  const Camera cam = makeCamera(200, 150, { 0, 0, 5 });
  AnalyticScene scene;
  scene.Spheres = { { { 0, 0, 0 }, 1 } };
  const Lighting<double> light(cam.Position, phong::SpecularModel::Phong);
  const TruthImage img = renderTruth(scene, cam, light.Material, light.Scene, true);
  // The silhouette: a circle about the image centre of tan(asin(r/d))/tan(15°)·H/2 pixels.
  const double radiusPx = std::tan(std::asin(0.2)) / std::tan(15 * M_PI / 180) * 75;
  int contour = 0, covered = 0, badPlace = 0;
  for (int j = 0; j < cam.Height; ++j)
  {
    for (int i = 0; i < cam.Width; ++i)
    {
      const std::size_t k = img.index(i, j);
      covered += img.Covered[k];
      const double rad = std::hypot(i + 0.5 - 100, j + 0.5 - 75);
      EXPECT_EQ(img.Covered[k] == 1, img.Object[k] == 0);
      EXPECT_EQ(img.Covered[k] == 1, img.Depth[k] < kInf);
      if (img.Covered[k])
      {
        EXPECT_GE(img.Depth[k], 4.0 - 1e-12);             // nearest point of the sphere is 4 away
        EXPECT_LE(img.Depth[k], std::sqrt(24.0) + 1e-12); // the tangent length
      }
      if (img.Contour[k])
      {
        ++contour;
        EXPECT_TRUE(img.Covered[k]);
        badPlace += rad < radiusPx - 1.5 || rad > radiusPx;
      }
    }
  }
  const double perimeter = 2 * M_PI * radiusPx;
  std::printf("sphere contour: %d pixels on a silhouette of %.1f px (ratio %.2f), %d covered\n",
    contour, perimeter, contour / perimeter, covered);
  EXPECT_EQ(badPlace, 0);              // no interior contour, none away from the silhouette
  EXPECT_GT(contour, 1.0 * perimeter); // closed ring (8-neighbour boundary ≈ 4/π × perimeter)
  EXPECT_LT(contour, 1.6 * perimeter); // one pixel thick
  EXPECT_NEAR(covered, M_PI * radiusPx * radiusPx, 2 * perimeter);
}

// ---------------------------------------------------------------------------------------------
// Torus: occlusion contours

namespace
{
/// Between the centres of neighbouring pixels (i, j) and (i + di, j + dj): the largest 3D step
/// between consecutive hits of 16 rays swept from one centre to the other (through a camera 15
/// times finer, whose pixel centres include the coarse ones), infinite where a ray misses or
/// meets another object. An occlusion contour puts nearly the whole distance into one step.
double sweepJump(const AnalyticScene& scene, const Camera& cam, int i, int j, int di, int dj)
{
  Camera fine = cam;
  fine.Width *= 15, fine.Height *= 15;
  double worst = 0;
  Hit prev;
  for (int k = 0; k <= 15; ++k)
  {
    Hit hit;
    if (!scene.firstHit(pixelRay(fine, 15 * i + 7 + k * di, 15 * j + 7 + k * dj), hit) ||
      (k > 0 && hit.Object != prev.Object))
    {
      return kInf;
    }
    worst = k > 0 ? std::max(worst, glm::length(hit.Point - prev.Point)) : 0;
    prev = hit;
  }
  return worst;
}

struct ContourAudit
{
  int Contours = 0, Interior = 0, ClearJumps = 0, Unmarked = 0, Unfounded = 0, Meeting = 0;
  int MeetingUnmarked = 0;
};

/// Interior contour pixels (all 8 neighbours covered by their object) checked by sweeps. No
/// false negative: a same-object pair whose sweep has a clear jump (> 0.1, i.e. r/4 or more,
/// and at least half the pair's distance in that one step) is marked on both sides. No false
/// positive: an interior contour pixel has a neighbour whose sweep puts a fifth or more of the
/// distance into one step (a continuous sheet spreads it over the 15). In between is the grey
/// zone where an occlusion contour fades into its cusp and the sheet folds steeply.
ContourAudit audit(const AnalyticScene& scene, const Camera& cam, const TruthImage& img)
{
  ContourAudit out;
  for (int j = 1; j + 1 < img.Height; ++j)
  {
    for (int i = 1; i + 1 < img.Width; ++i)
    {
      const std::size_t a = img.index(i, j);
      out.Contours += img.Contour[a];
      bool interior = img.Contour[a] == 1, founded = false;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          const std::size_t b = img.index(i + di, j + dj);
          const bool both = img.Covered[a] && img.Covered[b],
                     same = both && img.Object[b] == img.Object[a];
          interior = interior && same;
          const bool meet = both && !same && b > a; // two objects: a contour on both sides
          out.Meeting += meet;
          out.MeetingUnmarked += meet && !(img.Contour[a] && img.Contour[b]);
          const double dist = glm::length(img.Point[a] - img.Point[b]);
          if (a == b || !same || (!img.Contour[a] && !img.Contour[b] && dist < 0.1))
          {
            continue; // no jump can hide in a pair this close: skip the costly sweep
          }
          const double jump = sweepJump(scene, cam, i, j, di, dj);
          founded = founded || jump >= 0.2 * dist;
          if (jump > 0.1 && jump >= 0.5 * dist && b > a) // each pair once
          {
            ++out.ClearJumps;
            out.Unmarked += !(img.Contour[a] && img.Contour[b]);
          }
        }
      }
      out.Interior += interior;
      out.Unfounded += interior && !founded;
    }
  }
  return out;
}
} // namespace

TEST(AnalyticTruthImage, TorusOcclusionContoursAgreeWithSubPixelSweeps)
{
  // Camera on +z, the torus axis tilted from the view axis: head-on no self-occlusion; at 60°
  // the hole is open and the tube hides its back only near the hole's ends; at 75° the front
  // tube hides the far inner side along the whole hole. Last, a sphere in front of the torus.
  const Camera cam = makeCamera(240, 180, { 0, 0, 6 });
  const Lighting<double> light(cam.Position, phong::SpecularModel::Phong);
  for (const auto& [degrees, r, least] : { std::tuple<double, double, int>{ 0, 0.4, 0 },
         { 60, 0.4, 10 }, { 75, 0.25, 100 }, { -60, 0.4, 0 } }) // the sphere hides the ends
  {
    AnalyticScene scene;
    scene.Tori = { tiltedTorus(1, r, std::abs(degrees), glm::dvec3(0)) };
    if (degrees < 0)
    {
      scene.Spheres = { { { 0, 0, 1.5 }, 0.5 } };
    }
    const TruthImage img = renderTruth(scene, cam, light.Material, light.Scene, true);
    const ContourAudit c = audit(scene, cam, img);
    std::printf("torus at %2.0f deg%s: %d contour pixels, %d interior (occlusion), %d of them "
                "without a real jump; %d pairs with a clear jump, %d of them unmarked\n",
      std::abs(degrees), degrees < 0 ? " + sphere" : "", c.Contours, c.Interior, c.Unfounded,
      c.ClearJumps, c.Unmarked);
    EXPECT_EQ(c.Interior == 0, least == 0) << degrees;
    EXPECT_GE(c.Interior, least) << degrees;
    EXPECT_LT(c.Interior, c.Contours / 2) << degrees; // lines, not areas
    EXPECT_EQ(c.Unmarked, 0) << degrees;
    EXPECT_EQ(c.Unfounded, 0) << degrees;
    EXPECT_EQ(c.Meeting > 10, degrees < 0) << degrees;
    EXPECT_EQ(c.MeetingUnmarked, 0) << degrees;
  }
}
TEST(AnalyticTruthCamera, PixelRaysProjectBackToPixelCentres)
{
  Camera cam;
  cam.Position = { 2.5, -1.5, 7 };
  cam.FocalPoint = { 0.2, 0.4, -0.3 };
  cam.ViewUp = { 0.3, 1, 0.2 }; // not orthogonal to the view direction: re-orthogonalised
  cam.ViewAngle = 35;
  cam.Width = 800, cam.Height = 500;
  const double aspect = 800.0 / 500.0;
  const glm::dmat4 view = glm::lookAt(cam.Position, cam.FocalPoint, cam.ViewUp);
  const glm::dmat4 perspective = glm::perspective(glm::radians(cam.ViewAngle), aspect, 0.1, 100.0);
  const glm::dmat4 ortho = glm::ortho(-2.0 * aspect, 2.0 * aspect, -2.0, 2.0, 0.1, 100.0);
  const glm::dvec3 forward = glm::normalize(cam.FocalPoint - cam.Position);
  double worst = 0, worstLength = 0, worstParallel = 0;
  for (int j : { 0, 1, 137, 250, 498, 499 })
  {
    for (int i : { 0, 1, 399, 400, 612, 799 })
    {
      cam.Parallel = false;
      const Ray ray = pixelRay(cam, i, j);
      worstLength = std::max(worstLength, std::abs(glm::length(ray.Direction) - 1));
      for (const double t : { 1.0, 7.5, 40.0 })
      {
        const glm::dvec4 clip = perspective * view * glm::dvec4(ray.Origin + t * ray.Direction, 1);
        const double wx = (clip.x / clip.w + 1) / 2 * cam.Width,
                     wy = (clip.y / clip.w + 1) / 2 * cam.Height;
        worst = std::max({ worst, std::abs(wx - (i + 0.5)), std::abs(wy - (j + 0.5)) });
        EXPECT_GT(clip.w, 0); // in front of the eye
      }
      cam.Parallel = true, cam.ParallelScale = 2;
      const Ray par = pixelRay(cam, i, j);
      worstParallel = std::max(worstParallel, glm::length(par.Direction - forward));
      for (const double t : { 0.5, 9.0 })
      {
        const glm::dvec4 clip = ortho * view * glm::dvec4(par.Origin + t * par.Direction, 1);
        const double wx = (clip.x + 1) / 2 * cam.Width, wy = (clip.y + 1) / 2 * cam.Height;
        worstParallel =
          std::max({ worstParallel, std::abs(wx - (i + 0.5)), std::abs(wy - (j + 0.5)) });
      }
    }
  }
  std::printf(
    "pixel rays: worst window error %.3g px perspective, %.3g parallel\n", worst, worstParallel);
  EXPECT_LE(worst, 1e-9);
  EXPECT_LE(worstParallel, 1e-9);
  EXPECT_LE(worstLength, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Run time

TEST(AnalyticTruthImage, RendersASphereAndATorusAt800x500AndPrintsItsTime)
{
  Camera cam = makeCamera(800, 500, { 0, 1.5, 7 });
  AnalyticScene scene;
  scene.Spheres = { { { -1.4, 0, 0 }, 0.9 } };
  scene.Tori = { tiltedTorus(1, 0.35, 60, { 1.3, 0, 0 }) };
  const Lighting<double> light(cam.Position, phong::SpecularModel::Phong);
  renderTruth(scene, cam, light.Material, light.Scene, true); // warm up the thread pool
  double best = kInf;
  TruthImage img;
  for (int k = 0; k < 3; ++k)
  {
    const auto start = std::chrono::steady_clock::now();
    img = renderTruth(scene, cam, light.Material, light.Scene, true);
    best = std::min(
      best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  int covered = 0, sphere = 0, torus = 0;
  for (std::size_t k = 0; k < img.Covered.size(); ++k)
  {
    covered += img.Covered[k], sphere += img.Object[k] == 0, torus += img.Object[k] == 1;
  }
  std::printf("renderTruth 800x500, sphere + torus: %.1f ms (best of 3), %d pixels covered\n",
    1e3 * best, covered);
  EXPECT_GT(sphere, 10000);
  EXPECT_GT(torus, 10000); // (the time is printed, not asserted: these machines are shared)
}
