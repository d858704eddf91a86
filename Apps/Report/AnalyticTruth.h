// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file AnalyticTruth.h
 * \brief The analytic ground truth of the error report: the EXACT sphere and torus ray-cast at
 *        every pixel centre through a vtkCamera-equivalent camera, first hit, exact normal, lit
 *        with the one Phong equation (PhongLighting.h) in double. No VTK.
 *
 * Tessellated meshes rendered flat, Gouraud, per-pixel Phong or by VTK's OpenGL are compared
 * pixel by pixel with renderTruth()'s image, so the rays must be exactly VTK's pixel rays and
 * the hits exact to rounding (the torus root finder is the careful part, see the .cxx).
 */
#pragma once

#include "PhongLighting.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace phong
{
namespace truth
{

/// The same camera as a vtkCamera, without VTK.
struct Camera
{
  glm::dvec3 Position{ 0, 0, 1 }, FocalPoint{ 0, 0, 0 }, ViewUp{ 0, 1, 0 };
  double ViewAngle = 30; ///< degrees, vertical (vtkCamera's default, UseHorizontalViewAngle off)
  bool Parallel = false;
  double ParallelScale = 1;  ///< half height in world units when Parallel
  int Width = 0, Height = 0; ///< pixels
};

/// A ray; Direction has unit length.
struct Ray
{
  glm::dvec3 Origin{ 0 }, Direction{ 0, 0, -1 };
};

/// The camera's orthonormal frame and image-plane scales, computed once per image.
struct CameraFrame
{
  explicit CameraFrame(const Camera& camera);
  /// Ray through window point (x, y) in pixels, (0, 0) the bottom-left corner of the image.
  Ray windowRay(double x, double y) const;
  Ray pixelRay(int i, int j) const { return this->windowRay(i + 0.5, j + 0.5); }
  /// Width of one pixel in world units at ray parameter t (perpendicular to the view axis; an
  /// upper bound off-axis): t·2tan(a/2)/H in perspective, 2·ParallelScale/H in parallel.
  double footprint(double t) const;

  glm::dvec3 Position, Right, Up, Forward; ///< (Right, Up, -Forward) is vtkCamera's view frame
  double HalfWidth = 0, HalfHeight = 0;    ///< tan(a/2)·aspect, tan(a/2) (or ParallelScale·…)
  bool Parallel = false;
  int Width = 0, Height = 0;
};

/// Ray through the centre of pixel (i, j): window (i + 0.5, j + 0.5), j = 0 the BOTTOM row
/// (VTK's image order), exactly vtkCamera's projection with aspect = Width/Height and window
/// centre (0, 0). Parallel: the origin moves in the image plane, direction = forward.
Ray pixelRay(const Camera& camera, int i, int j);

struct Hit
{
  double T = 0;           ///< ray parameter (distance along the unit direction)
  glm::dvec3 Point{ 0 };  ///< world hit point, Origin + T·Direction
  glm::dvec3 Normal{ 0 }; ///< exact outward unit normal, world
  int Object = -1;
};

struct Sphere
{
  glm::dvec3 Center{ 0 };
  double Radius = 1;
};

/// Ring radius R (tube circle centre), tube radius r, axis = local z, centred at the local
/// origin; ToWorld is a rigid transform (rotation + translation), local -> world. R > r (a
/// ring torus) is what the root finder is made for.
struct Torus
{
  glm::dmat4 ToWorld{ 1.0 };
  double R = 1, r = 0.25;
};

/// Smallest root T > tMin; false (Hit untouched) when there is none.
bool intersect(const Sphere& sphere, const Ray& ray, double tMin, Hit& hit);
bool intersect(const Torus& torus, const Ray& ray, double tMin, Hit& hit);

struct AnalyticScene
{
  std::vector<Sphere> Spheres;
  std::vector<Torus> Tori;
  /// Nearest hit over all objects, T > 0; Object = index, spheres first, then tori.
  bool firstHit(const Ray& ray, Hit& hit) const;
};

struct TruthImage
{
  int Width = 0, Height = 0;
  std::vector<double> Color;          ///< 3 per pixel, unclamped equation value, background 0
  std::vector<double> Specular;       ///< 1 per pixel: mean over RGB of the specular term alone
  std::vector<unsigned char> Covered; ///< 1 where a ray hits
  std::vector<unsigned char> Contour; ///< 1 on silhouettes and occlusion contours
  std::vector<int> Object;            ///< object index or -1
  std::vector<double> Depth;          ///< ray parameter T, or +inf
  std::vector<glm::dvec3> Normal;     ///< exact outward world normal (0 where not covered)
  std::vector<glm::dvec3> Point;      ///< world hit point (0 where not covered)
  /// Pixel (i, j) is at index j·Width + i, j = 0 the bottom row.
  std::size_t index(int i, int j) const
  {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(this->Width) +
      static_cast<std::size_t>(i);
  }
};

/// Every pixel, rows in parallel (oneTBB). vtkCompatible: phong::shadeVTK, else phong::shade,
/// in double, at the exact hit with the exact normal turned towards the eye (as the project's
/// rasteriser flips back faces). Specular = the same call with Ambient = Diffuse = 0.
TruthImage renderTruth(const AnalyticScene& scene, const Camera& camera,
  const phong::Material<double>& material, const phong::Scene<double>& lights, bool vtkCompatible);

/// renderTruth()'s contour rule alone (see the .cxx): a covered pixel is on a contour if one
/// of its 8 neighbours is uncovered, hits another object, or hits the same object across a
/// depth discontinuity (decided from the hits, with a few sub-pixel rays where in doubt).
void markContours(TruthImage& image, const CameraFrame& frame, const AnalyticScene& scene);

} // namespace truth
} // namespace phong
