// SPDX-License-Identifier: BSD-3-Clause
// ADAPTIVE's decision for one draw (ActorDraw::Decide, ActorDraw::InterpolatedShare): per
// triangle the bound of vtkPhongAdaptiveBound.h, and below the triangle the parts of
// vtkPhongAdaptiveRefinement.h. docs/adaptive-shading.md has the derivation and the costs.
#include "vtkPhongActorDraw.h"
#include "vtkPhongAdaptiveBound.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

namespace phong
{
namespace pass
{
namespace
{
using glm::dvec3;
using Refinement = AdaptiveRefinement;
/// The whole triangle as a part: its corners' barycentric coordinates.
const dvec3 Whole[3] = { dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1) };

/// What ADAPTIVE's bound reads of a draw: its triangles, their points and normals, and the
/// maps to the lighting frame in double (converted once, not per triangle).
struct DecisionInputs
{
  const std::vector<Triangle>& Triangles;
  const Vec3* P;
  const Vec3* N;
  glm::dmat4 ToLighting, ToClip;
  glm::dmat3 NormalMatrix;

  explicit DecisionInputs(const ActorDraw& d)
    : Triangles(d.Shared ? d.Mesh.Shared : d.In.Triangles)
    , P(d.Shared ? d.Mesh.Points.data() : d.In.Out.CornerPoints.data())
    , N(d.Shared ? d.Mesh.Normals.data() : d.In.Out.CornerNormals.data())
    , ToLighting(d.T.ToLighting)
    , ToClip(d.T.ToClip)
    , NormalMatrix(d.T.Normal)
  {
  }
};

/// One triangle's decision: the bound over it or over a part of it (its corners as barycentric
/// points b of the triangle), the parts' projected areas, and the tree of parts.
struct TriangleDecision
{
  const ActorDraw& D;
  const DecisionInputs& In;
  const adaptive::Evaluator& Bound;
  double Tolerance;
  double PixelsPerNDC2 = 0;          ///< pixels per unit of NDC area (W·H/4)
  double MinPartPixels = 0;          ///< ≤ 0: whole triangles only
  const PassShader* Phong = nullptr; ///< the leaves' corner colours (null: decide only)
  dvec3 P[3], N[3];
  Triangle Tri{};
  std::size_t Index = 0;
  mutable std::size_t Bounds = 0; ///< bound evaluations so far (the sample's work count)

  void Load(std::size_t t)
  {
    this->Index = t;
    this->Tri = this->In.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      this->P[k] = dvec3(this->In.P[this->Tri.Index[k]]);
      this->N[k] = dvec3(this->In.N[this->Tri.Index[k]]);
    }
  }

  /// The bound of a side (0 front, 1 back) over the triangle's block's lights: those that
  /// provably add nothing to the block (CullLights, vtkPhongBlockLights.h) are left out.
  adaptive::Evaluator SideBound(int side) const
  {
    adaptive::Evaluator e = this->Bound;
    if (this->D.LightsCulled)
    {
      const BlockLights& lights = this->D.In.Lights;
      e.Scene =
        &lights
           .Scenes[lights.SceneOf[2 * (this->Index >> Options::BlockShift) + std::size_t(side)]];
    }
    return e;
  }

  /// Whether a shaped light reaches a side of the triangle's block: ADAPTIVE's bound does not
  /// cover shapes (nor the vertex colours their per-point paths give), so such triangles are
  /// drawn per pixel (PHONG's path, with the block's paths of the shapes).
  bool ShapesReach(int side) const
  {
    if (!this->D.Lighting.Shapes)
    {
      return false;
    }
    const BlockLights& lights = this->D.In.Lights;
    return !this->D.LightsCulled || lights.Paths.empty() ||
      this->D.Lighting.Shapes->Size() > ShapeLights::MaxPerBlock ||
      lights.Paths[lights.SceneOf[2 * (this->Index >> Options::BlockShift) + std::size_t(side)]]
        .Reaches();
  }

  /// The bound within the tolerance on each side that can be seen.
  bool Within(const dvec3 b[3]) const
  {
    if (this->ShapesReach(0) || (this->D.BackFaces() && this->ShapesReach(1)))
    {
      return false;
    }
    dvec3 p[3], m[3];
    for (int k = 0; k < 3; ++k)
    {
      const dvec3 x = b[k].x * this->P[0] + b[k].y * this->P[1] + b[k].z * this->P[2];
      p[k] = dvec3(this->In.ToLighting * glm::dvec4(x, 1.0));
      m[k] =
        this->In.NormalMatrix * (b[k].x * this->N[0] + b[k].y * this->N[1] + b[k].z * this->N[2]);
    }
    adaptive::Patch patch;
    if (!adaptive::makePatch(p, m, patch))
    {
      return false;
    }
    ++this->Bounds;
    double error = this->SideBound(0)(this->D.Lighting.Front, patch);
    if (this->D.BackFaces() && error <= this->Tolerance)
    {
      if (this->D.Lighting.TwoSided)
      {
        patch.N = patch.N.flipped();
      }
      error = std::max(error, this->SideBound(1)(this->D.Lighting.Back, patch));
    }
    return error <= this->Tolerance;
  }

  /// Where the part b projects: its signed area in pixels (counter-clockwise, i.e.
  /// front-facing, positive; NaN when a corner is not in front of the eye), and whether it lies
  /// wholly beyond one edge of the viewport (then it draws nothing).
  double ScreenArea(const dvec3 b[3], bool* outside = nullptr) const
  {
    glm::dvec2 s[3];
    for (int k = 0; k < 3; ++k)
    {
      const dvec3 x = b[k].x * this->P[0] + b[k].y * this->P[1] + b[k].z * this->P[2];
      const glm::dvec4 c = this->In.ToClip * glm::dvec4(x, 1.0);
      if (!(c.w > 0.0))
      {
        return std::nan("");
      }
      s[k] = glm::dvec2(c) / c.w;
    }
    if (outside)
    {
      *outside = (s[0].x < -1 && s[1].x < -1 && s[2].x < -1) ||
        (s[0].x > 1 && s[1].x > 1 && s[2].x > 1) || (s[0].y < -1 && s[1].y < -1 && s[2].y < -1) ||
        (s[0].y > 1 && s[1].y > 1 && s[2].y > 1);
    }
    return 0.5 * this->PixelsPerNDC2 *
      ((s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[1].y - s[0].y) * (s[2].x - s[0].x));
  }

  /// Whether a part covering `pixels` (NaN: unknown) is split: while its children would cover
  /// at least MinPartPixels each.
  bool Splits(double pixels) const
  {
    return this->MinPartPixels > 0 && pixels / 4 >= this->MinPartPixels;
  }

  /// A leaf's corner colours: Phong's own per-pixel function at the part's corners.
  void LeafColors(const dvec3 b[3], Refinement::Arena& a) const
  {
    for (int side = 0; side < (this->D.BackFaces() ? 2 : 1); ++side)
    {
      for (int k = 0; k < 3; ++k)
      {
        raster::Fragment f{ { this->Tri.Index[0], this->Tri.Index[1], this->Tri.Index[2] },
          { float(b[k].x), float(b[k].y), float(b[k].z) }, static_cast<std::int32_t>(this->Index),
          side == 0 };
        a.Colors.push_back((*this->Phong)(f));
      }
    }
  }

  /// The node splitting the part b: its four children decided, the rejected ones split further
  /// while their children cover at least MinPartPixels each (of the viewport). `within` gets the
  /// share of the part interpolated. A node with no interpolated part below it is not kept.
  std::uint32_t Split(const dvec3 b[3], Refinement::Arena& a, double& within) const
  {
    const std::size_t node = a.Entries.size() / 4, colors = a.Colors.size();
    a.Entries.resize(a.Entries.size() + 4);
    double share = 0;
    for (int c = 0; c < 4; ++c)
    {
      dvec3 child[3];
      Refinement::Child(b, c, child);
      std::uint32_t entry = Refinement::Entry(Refinement::PerPixel, 0);
      bool outside = false;
      const double area =
        std::min(std::abs(this->ScreenArea(child, &outside)), 4 * this->PixelsPerNDC2);
      if (outside)
      {
        // beyond the viewport: never drawn, not decided
      }
      else if (this->Within(child))
      {
        entry = Refinement::Entry(Refinement::Leaf, a.Colors.size());
        share += 0.25;
        if (this->Phong)
        {
          this->LeafColors(child, a);
        }
      }
      else if (this->Splits(area))
      {
        double below = 0;
        entry = this->Split(child, a, below);
        share += 0.25 * below;
      }
      a.Entries[4 * node + std::size_t(c)] = entry;
    }
    within = share;
    if (share == 0)
    {
      a.Entries.resize(4 * node);
      a.Colors.resize(colors);
      return Refinement::Entry(Refinement::PerPixel, 0);
    }
    return Refinement::Entry(Refinement::Node, node);
  }

  /// The triangle's state; a refined one's root (in arena a) in *root. `within`: the share of
  /// the triangle interpolated.
  AdaptiveState Decide(Refinement::Arena& a, std::uint32_t* root, double& within) const
  {
    within = 0;
    if (!this->D.Lighting.Lighting)
    {
      within = 1;
      return AdaptiveInterpolated; // the unlit colour is constant
    }
    const double area = this->ScreenArea(Whole);
    if ((this->D.Raster.CullBackFaces && area <= 0) || (this->D.Raster.CullFrontFaces && area >= 0))
    {
      return AdaptiveNotDrawn;
    }
    if (this->Within(Whole))
    {
      within = 1;
      return AdaptiveInterpolated;
    }
    if (!this->Splits(std::min(std::abs(area), 4 * this->PixelsPerNDC2))) // (NaN: no)
    {
      return AdaptivePerPixel;
    }
    const std::uint32_t entry = this->Split(Whole, a, within);
    if (entry >> Refinement::KindShift != Refinement::Node)
    {
      return AdaptivePerPixel;
    }
    *root = entry & Refinement::IndexMask;
    return AdaptiveRefined;
  }
};

double PixelsPerNDC2(const ActorDraw& d)
{
  return 0.25 * double(d.ViewportWidth) * double(d.ViewportHeight);
}
} // namespace

/// ADAPTIVE, before deciding: a sample of at most ~1K of the drawn blocks' triangles (every 8th
/// or sparser), each weighted by its projected area (back faces only when they are drawn), for
/// the share of the screen area that would be interpolated, parts included, and the work a
/// decision takes: bound evaluations and interpolated parts per triangle. Occlusion is not
/// known here: hidden triangles count too.
ActorDraw::AdaptiveSample ActorDraw::SampleDecision(double tolerance) const
{
  const DecisionInputs in(*this);
  const std::vector<Triangle>& triangles = in.Triangles;
  adaptive::Evaluator bound{ this->Lighting.Scene, this->Lighting.VTKCompatible, tolerance };
  TriangleDecision decision{ *this, in, bound, tolerance, PixelsPerNDC2(*this),
    this->AdaptivePartPixels };
  Refinement::Arena scratch;
  double within = 0, all = 0;
  std::size_t candidates = 0, leaves = 0;
  const std::size_t stride = std::max<std::size_t>(8, triangles.size() / 256); // ≤ ~256 samples
  for (std::size_t t = 0; t < triangles.size(); t += stride)
  {
    if (this->Raster.SkipBlocks && this->Raster.SkipBlocks[t >> Options::BlockShift])
    {
      continue;
    }
    ++candidates;
    decision.Load(t);
    const double signedArea = decision.ScreenArea(Whole);
    const double area = this->Raster.CullBackFaces ? signedArea : std::fabs(signedArea);
    if (!(area > 0) || !std::isfinite(area))
    {
      continue;
    }
    all += area;
    std::uint32_t root = 0;
    double share = 0;
    scratch.Entries.clear();
    if (decision.Decide(scratch, &root, share) == AdaptiveRefined)
    {
      for (std::uint32_t entry : scratch.Entries)
      {
        leaves += entry >> Refinement::KindShift == Refinement::Leaf;
      }
    }
    within += share * area;
  }
  AdaptiveSample out;
  out.Share = all > 0 ? within / all : 0.0;
  out.AreaPixels = all * double(stride);
  out.BoundsPerTriangle = candidates ? double(decision.Bounds) / double(candidates) : 0.0;
  out.PartsPerTriangle = candidates ? double(leaves) / double(candidates) : 0.0;
  return out;
}

/// ADAPTIVE: per triangle of the drawn blocks, whether Gouraud's colours may draw it, or parts
/// of it (AdaptiveState in In.TriangleOK; refined triangles' trees in In.Refined).
void ActorDraw::Decide(double tolerance, vtkPhongSoftwareRenderer::Report& report)
{
  const DecisionInputs in(*this);
  const std::size_t nt = in.Triangles.size();
  std::vector<std::uint8_t>& state = this->In.TriangleOK;
  state.assign(nt, AdaptiveNotDrawn);
  Refinement& refined = this->In.Refined;
  refined.Sides = this->BackFaces() ? 2 : 1;
  refined.Arenas.resize(std::size_t(std::max(1, tbb::this_task_arena::max_concurrency())));
  for (Refinement::Arena& a : refined.Arenas)
  {
    a.Entries.clear();
    a.Colors.clear();
  }
  refined.Root.resize(nt);
  refined.ArenaOf.resize(nt);
  adaptive::Evaluator bound{ this->Lighting.Scene, this->Lighting.VTKCompatible, tolerance };
  PassShader phong = this->Shader();
  phong.Mode = PHONG;
  const TriangleDecision prototype{ *this, in, bound, tolerance, PixelsPerNDC2(*this),
    this->AdaptivePartPixels, &phong };
  ParallelFor(nt,
    [&](std::size_t t)
    {
      if (this->Raster.SkipBlocks && this->Raster.SkipBlocks[t >> Options::BlockShift])
      {
        return; // not drawn
      }
      const int arena = std::max(0, tbb::this_task_arena::current_thread_index());
      TriangleDecision decision = prototype;
      decision.Load(t);
      double within = 0;
      state[t] = decision.Decide(refined.Arenas[std::size_t(arena)], &refined.Root[t], within);
      refined.ArenaOf[t] = static_cast<std::uint16_t>(arena);
    });
  for (std::size_t t = 0; t < nt; ++t)
  {
    report.AdaptiveGouraudTriangles += state[t] == AdaptiveInterpolated;
    report.AdaptivePhongTriangles += state[t] == AdaptivePerPixel;
    report.AdaptiveRefinedTriangles += state[t] == AdaptiveRefined;
  }
  for (const Refinement::Arena& a : refined.Arenas)
  {
    report.AdaptiveInterpolatedParts += a.Colors.size() / std::size_t(3 * refined.Sides);
  }
}

} // namespace pass
} // namespace phong
