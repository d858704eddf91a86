// SPDX-License-Identifier: BSD-3-Clause
// The pixels of the pass's lines and points against independent statements of the rules
// vtkPhongPrimitiveDraw.h documents.
// - Lines wider than one pixel and points (OpenGL's non-antialiased wide lines and points): a
//   segment of width w covers the pixel centres whose minor-axis distance to it is below w/2 and
//   whose major-axis coordinate lies between its ends; a point of size s covers the centres of
//   the s × s square around it. Evaluated in double from the exactly projected ends; centres
//   within 1/64 px of a boundary (ties, the 1/256-px snapping) are not compared.
// - One-pixel lines: the diamond-exit rule of the OpenGL 4.6 specification (section 14.5.1),
//   taken literally: a segment from pa to pb produces the fragment centred at c iff the segment
//   from pa' = pa − (ε, ε²) to pb' = pb − (ε, ε²) meets R_c = {|x − xc| + |y − yc| < 1/2} and
//   pb' is not in R_c, for an infinitesimal ε > 0. Evaluated exactly (integers on the 1/256-px
//   grid, ε symbolic) for every pixel of the segment's neighbourhood, with ends on that grid and
//   a projection that maps them to the window exactly, so nothing is left out of the comparison.
#include "vtkPhongSoftwareRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
const int W = 160, H = 120;

struct Coverage
{
  bool Inside = false, Ambiguous = false;
};

/// Expected coverage of pixel centre (cx, cy) by the segment a → b (window pixels), width w.
void Segment(const double a[2], const double b[2], double w, double cx, double cy, Coverage& c)
{
  const double band = 1.0 / 64;
  const bool xMajor = std::fabs(b[0] - a[0]) >= std::fabs(b[1] - a[1]);
  const int major = xMajor ? 0 : 1, minor = 1 - major;
  const double p[2] = { cx, cy };
  const double lo = std::min(a[major], b[major]), hi = std::max(a[major], b[major]);
  if (hi - lo < band)
  {
    return; // (degenerate: not generated)
  }
  const double t = (p[major] - a[major]) / (b[major] - a[major]);
  const double offset = std::fabs(p[minor] - (a[minor] + t * (b[minor] - a[minor])));
  const bool along = p[major] > lo + band && p[major] < hi - band;
  const bool across = offset < w / 2 - band;
  c.Inside = c.Inside || (along && across);
  const bool nearEnd = std::fabs(p[major] - lo) <= band || std::fabs(p[major] - hi) <= band;
  const bool nearSide = std::fabs(offset - w / 2) <= band;
  c.Ambiguous = c.Ambiguous || (nearEnd && offset < w / 2 + band) ||
    (nearSide && p[major] > lo - band && p[major] < hi + band);
}

/// Expected coverage by the point at q of size s.
void Point(const double q[2], double s, double cx, double cy, Coverage& c)
{
  const double band = 1.0 / 64, dx = std::fabs(cx - q[0]), dy = std::fabs(cy - q[1]);
  c.Inside = c.Inside || (dx < s / 2 - band && dy < s / 2 - band);
  c.Ambiguous = c.Ambiguous || (std::fabs(dx - s / 2) <= band && dy < s / 2 + band) ||
    (std::fabs(dy - s / 2) <= band && dx < s / 2 + band);
}
} // namespace

TEST(LinePixels, SegmentsAndPointsCoverWhatTheRulesSay)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.95, 0.95);
  long long compared = 0, mismatches = 0, covered = 0;
  for (int scene = 0; scene < 12; ++scene)
  {
    const bool points = scene % 3 == 2;
    const double width = points ? 1 + scene % 4 : 2 + (scene / 2) % 3; // (1 px: below)
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> cells;
    for (int k = 0; k < 10; ++k)
    {
      const vtkIdType a = pts->InsertNextPoint(u(rng), 0.75 * u(rng), 0.0);
      const vtkIdType b = pts->InsertNextPoint(u(rng), 0.75 * u(rng), 0.0);
      const vtkIdType seg[2] = { a, b };
      points ? (cells->InsertNextCell(1, &a), cells->InsertNextCell(1, &b))
             : cells->InsertNextCell(2, seg);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    points ? pd->SetVerts(cells) : pd->SetLines(cells);
    vtkNew<vtkOpenGLPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetLineWidth(width);
    actor->GetProperty()->SetPointSize(width + 1);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.8 + 0.05 * scene);
    camera->SetPosition(0.01 * scene, 0.02, 3);
    camera->SetFocalPoint(0.01 * scene, 0.02, 0);
    camera->SetClippingRange(1, 5);
    vtkPhongSoftwareRenderer software;
    software.Render(renderer, W, H, vtkPhongSoftwareRenderer::Settings());
    const std::vector<float>& depth = software.GetFramebuffer().Depth;
    vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(double(W) / H, -1, 1);
    std::vector<std::array<double, 2>> window;
    for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
    {
      double p[4] = { 0, 0, 0, 1 }, c[4];
      pts->GetPoint(i, p);
      m->MultiplyPoint(p, c);
      window.push_back({ (c[0] / c[3] * 0.5 + 0.5) * W, (c[1] / c[3] * 0.5 + 0.5) * H });
    }
    for (int y = 0; y < H; ++y)
    {
      for (int x = 0; x < W; ++x)
      {
        Coverage c;
        for (std::size_t k = 0; k + 1 < window.size(); k += 2)
        {
          if (points)
          {
            Point(window[k].data(), width + 1, x + 0.5, y + 0.5, c);
            Point(window[k + 1].data(), width + 1, x + 0.5, y + 0.5, c);
          }
          else
          {
            Segment(window[k].data(), window[k + 1].data(), width, x + 0.5, y + 0.5, c);
          }
        }
        if (c.Ambiguous)
        {
          continue;
        }
        const bool drawn = depth[static_cast<std::size_t>(y) * W + x] < 1.f;
        ++compared;
        covered += c.Inside;
        mismatches += drawn != c.Inside;
        EXPECT_EQ(drawn, c.Inside) << "scene " << scene << ", pixel " << x << ", " << y;
      }
    }
  }
  std::printf(
    "%lld pixel centres compared (%lld covered), %lld mismatches\n", compared, covered, mismatches);
  EXPECT_GT(covered, 5000);
}

namespace
{
/// a + b·ε + c·ε² for an infinitesimal ε > 0: compared lexicographically, which is the
/// comparison for every small enough ε.
struct Infinitesimal
{
  long long A = 0, B = 0, C = 0;
};
Infinitesimal operator*(const Infinitesimal& p, long long k)
{
  return { p.A * k, p.B * k, p.C * k };
}
Infinitesimal operator-(long long k, const Infinitesimal& p)
{
  return { k - p.A, -p.B, -p.C };
}
bool operator<(const Infinitesimal& p, const Infinitesimal& q)
{
  return p.A != q.A ? p.A < q.A : p.B != q.B ? p.B < q.B : p.C < q.C;
}

/// A bound on the segment's parameter t: Num / Den, Den > 0.
struct Bound
{
  Infinitesimal Num;
  long long Den;
};
bool operator<(const Bound& p, const Bound& q)
{
  return p.Num * q.Den < q.Num * p.Den;
}

const long long Unit = 256, Half = 128; // one pixel, half a pixel on the 1/256-px grid

/// The specification's rule for the segment a → b and the pixel centred at c (1/256 px units).
/// A point p(t) = a' + t·(b − a), t ∈ [0, 1], lies in R_c iff σx·(px − cx) + σy·(py − cy) < 1/2
/// for the four sign pairs: each a bound on t; the segment meets R_c iff they and 0 ≤ t ≤ 1
/// leave some t.
bool DiamondExit(const long long a[2], const long long b[2], long long cx, long long cy)
{
  const long long dx = b[0] - a[0], dy = b[1] - a[1];
  Bound lower[4], upper[4];
  int lowers = 0, uppers = 0;
  bool bInside = true;
  for (const long long sx : { -1, 1 })
  {
    for (const long long sy : { -1, 1 })
    {
      // σ·(a' − c) and σ·(b' − c), with a' = a − (ε, ε²) and b' = b − (ε, ε²).
      const Infinitesimal va{ sx * (a[0] - cx) + sy * (a[1] - cy), -sx, -sy };
      const Infinitesimal vb{ sx * (b[0] - cx) + sy * (b[1] - cy), -sx, -sy };
      bInside = bInside && vb < Infinitesimal{ Half };
      const long long k = sx * dx + sy * dy; // σ·(p(t) − c) = va + t·k < 1/2
      const Infinitesimal room = Half - va;
      if (k == 0 && !(Infinitesimal{} < room))
      {
        return false;
      }
      if (k > 0)
      {
        upper[uppers++] = { room, k };
      }
      else if (k < 0)
      {
        lower[lowers++] = { room * -1, -k };
      }
    }
  }
  const Bound zero{ {}, 1 }, one{ { 1 }, 1 };
  for (int i = 0; i < lowers; ++i)
  {
    bool ok = lower[i] < one;
    for (int j = 0; j < uppers; ++j)
    {
      ok = ok && lower[i] < upper[j];
    }
    if (!ok)
    {
      return false;
    }
  }
  for (int j = 0; j < uppers; ++j)
  {
    if (!(zero < upper[j]))
    {
      return false;
    }
  }
  return !bInside;
}

/// Segment ends on the 1/256-px grid (units) within [lo, hi] px on each axis, of one of the
/// kinds the rule has cases for.
void MakeSegment(std::mt19937& rng, int kind, double lo, double hi, long long a[2], long long b[2])
{
  auto uniform = [&](double l, double h)
  {
    return std::uniform_int_distribution<long long>(std::llround(l * Unit), std::llround(h * Unit))(
      rng);
  };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  auto onGrid = [&](long long v, long long step) { return v / step * step; };
  const double mid = 0.5 * (lo + hi), reach = 0.5 * (hi - lo) - 1;
  for (int k = 0; k < 2; ++k)
  {
    a[k] = uniform(lo + 1, hi - 1);
  }
  long long d[2] = { uniform(-reach, reach), uniform(-reach, reach) };
  switch (kind)
  {
    case 0: // fractional ends anywhere
      break;
    case 1: // ends on diamond boundaries: |x − xc| + |y − yc| = 1/2
      for (long long* p : { a, d })
      {
        const long long s = uniform(-0.5, 0.5), t = (Half - std::abs(s)) * (pick(2) ? 1 : -1);
        const long long c0 = onGrid(uniform(mid - 4, mid + 4), Unit) + Half;
        const long long c1 = onGrid(uniform(mid - 4, mid + 4), Unit) + Half;
        p[0] = c0 + s;
        p[1] = c1 + t;
      }
      d[0] -= a[0];
      d[1] -= a[1];
      break;
    case 2: // ends on the half- or quarter-pixel lattice (pixel centres, corners, edges: ties)
    {
      const long long step = pick(2) ? Half : Half / 2;
      for (long long* p : { a, d })
      {
        p[0] = onGrid(p[0], step);
        p[1] = onGrid(p[1], step);
      }
      break;
    }
    case 3: // near 45°: equal extents, one of them moved by up to 2/256 px
      d[1] = (pick(2) ? 1 : -1) * std::abs(d[0]) + pick(5) - 2;
      break;
    case 4: // axis-aligned
      d[pick(2)] = 0;
      break;
    case 5: // zero length
      d[0] = d[1] = 0;
      break;
    default: // sub-pixel
      d[0] = uniform(-1.2, 1.2);
      d[1] = uniform(-1.2, 1.2);
      break;
  }
  const long long first = std::llround((lo + 1) * Unit), last = std::llround((hi - 1) * Unit);
  for (int k = 0; k < 2; ++k) // (a margin of a pixel: no pixel outside [lo, hi])
  {
    a[k] = std::min(std::max(a[k], first), last);
    b[k] = std::min(std::max(a[k] + d[k], first), last);
  }
}
} // namespace

namespace
{
const int Size = 256; // the window: pixel = world unit + 128, exactly

/// What the pass drew for 1-pixel segments with ends e (1/256 px: xa, ya, xb, yb) at depths z
/// (world): the window's depth buffer, and the ends' window depths by VTK's projection (whose
/// x and y are checked to be exactly the ends).
std::vector<float> DrawSegments(const std::vector<std::array<long long, 4>>& ends,
  const std::vector<std::array<double, 2>>& z, std::vector<std::array<double, 2>>& endDepths)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  for (std::size_t s = 0; s < ends.size(); ++s)
  {
    const long long* e = ends[s].data();
    const vtkIdType ids[2] = { pts->InsertNextPoint(
                                 double(e[0]) / Unit - 128, double(e[1]) / Unit - 128, z[s][0]),
      pts->InsertNextPoint(double(e[2]) / Unit - 128, double(e[3]) / Unit - 128, z[s][1]) };
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(Size / 2);
  camera->SetPosition(0, 0, 3);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetClippingRange(1, 5);
  vtkPhongSoftwareRenderer software;
  software.Render(renderer, Size, Size, vtkPhongSoftwareRenderer::Settings());
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(1, -1, 1);
  endDepths.resize(ends.size());
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[4] = { 0, 0, 0, 1 }, c[4];
    pts->GetPoint(i, p);
    m->MultiplyPoint(p, c);
    const long long* e = ends[static_cast<std::size_t>(i / 2)].data() + 2 * (i % 2);
    EXPECT_EQ((c[0] / c[3] * 0.5 + 0.5) * Size * Unit, double(e[0]));
    EXPECT_EQ((c[1] / c[3] * 0.5 + 0.5) * Size * Unit, double(e[1]));
    endDepths[static_cast<std::size_t>(i / 2)][i % 2] = c[2] / c[3] * 0.5 + 0.5;
  }
  return software.GetFramebuffer().Depth;
}

struct Tally
{
  long long Segments = 0, Produced = 0, Mismatches = 0, DepthErrors = 0;
};

/// The pixels of box (x0, y0, x1, y1) against the rule for segment e, and the depth of each
/// one produced against the ends' depths interpolated along the major axis.
void CompareSegment(const long long e[4], const std::array<double, 2>& z,
  const std::vector<float>& depth, const int box[4], Tally& tally)
{
  const long long a[2] = { e[0], e[1] }, b[2] = { e[2], e[3] };
  const int major = std::llabs(b[0] - a[0]) >= std::llabs(b[1] - a[1]) ? 0 : 1;
  ++tally.Segments;
  for (int y = box[1]; y < box[3]; ++y)
  {
    for (int x = box[0]; x < box[2]; ++x)
    {
      const long long c[2] = { x * Unit + Half, y * Unit + Half };
      const bool expected = DiamondExit(a, b, c[0], c[1]);
      const float drawnDepth = depth[static_cast<std::size_t>(y) * Size + x];
      const bool drawn = drawnDepth < 1.f;
      tally.Produced += expected;
      tally.Mismatches += drawn != expected;
      EXPECT_EQ(drawn, expected) << "segment (" << a[0] << ", " << a[1] << ") → (" << b[0] << ", "
                                 << b[1] << ") /256, pixel " << x << ", " << y;
      const double t = double(c[major] - a[major]) / double(b[major] - a[major]);
      const double want = z[0] + t * (z[1] - z[0]);
      // (beyond an end out of the depth range the pass keeps the end's depth)
      if (drawn && expected && std::fabs(want - 0.5) < 0.49)
      {
        const bool ok = std::fabs(drawnDepth - want) < 2e-6;
        tally.DepthErrors += !ok;
        EXPECT_TRUE(ok) << "depth " << drawnDepth << " at pixel " << x << ", " << y << ", expected "
                        << want << ", segment (" << a[0] << ", " << a[1] << ") → (" << b[0] << ", "
                        << b[1] << ") /256";
      }
    }
  }
}
} // namespace

// Many 1-pixel segments (each alone in a 32 × 32-px cell, so every pixel is the one segment's)
// and long ones crossing the window, drawn by the pass: exactly the pixels the specification's
// rule produces, and the depth at each of them interpolated along the major axis.
TEST(LinePixels, OnePixelLinesFollowTheDiamondExitRule)
{
  const int cell = 32, cells = Size / cell;
  const int previous = vtkMapper::GetResolveCoincidentTopology();
  vtkMapper::SetResolveCoincidentTopologyToOff(); // no depth offset: compare depths
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> depth(-0.5, 0.5);
  Tally tally;
  int kinds[7] = {};
  for (int image = 0; image < 560; ++image)
  {
    const bool crossing = image >= 500; // then one long segment, ends up to 40 px outside
    const int count = crossing ? 1 : cells * cells;
    std::vector<std::array<long long, 4>> ends;
    std::vector<std::array<double, 2>> z, endDepths;
    std::vector<std::array<int, 4>> boxes;
    for (int s = 0; s < count; ++s)
    {
      const int kind = crossing ? 0 : std::uniform_int_distribution<int>(0, 6)(rng);
      const int x0 = cell * (s % cells), y0 = cell * (s / cells);
      boxes.push_back(crossing ? std::array<int, 4>{ 0, 0, Size, Size }
                               : std::array<int, 4>{ x0, y0, x0 + cell, y0 + cell });
      const long long shift[2] = { (crossing ? -40 : x0) * Unit, (crossing ? -40 : y0) * Unit };
      long long a[2], b[2];
      MakeSegment(rng, kind, 0, crossing ? Size + 80 : cell, a, b);
      ++kinds[kind];
      ends.push_back({ a[0] + shift[0], a[1] + shift[1], b[0] + shift[0], b[1] + shift[1] });
      z.push_back({ depth(rng), depth(rng) });
    }
    const std::vector<float> drawn = DrawSegments(ends, z, endDepths);
    for (std::size_t s = 0; s < ends.size(); ++s)
    {
      CompareSegment(ends[s].data(), endDepths[s], drawn, boxes[s].data(), tally);
    }
  }
  vtkMapper::SetResolveCoincidentTopology(previous);
  std::printf("%lld one-pixel segments (kinds:", tally.Segments);
  for (int k : kinds)
  {
    std::printf(" %d", k);
  }
  std::printf("), %lld pixels produced, %lld differ from the rule, %lld depths off\n",
    tally.Produced, tally.Mismatches, tally.DepthErrors);
  EXPECT_GT(tally.Produced, 100000);
}
