// The pixels of the pass's lines and points against an independent statement of the rules
// vtkPhongPrimitiveDraw.h documents (OpenGL's non-antialiased wide lines and points): a segment
// of width w covers the pixel centres whose minor-axis distance to it is below w/2 and whose
// major-axis coordinate lies between its ends; a point of size s covers the centres of the
// s × s square around it. Evaluated in double from the exactly projected ends; centres within
// 1/64 px of a boundary (ties, the 1/256-px snapping) are not compared.
#include "vtkPhongSoftwareRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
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
    const double width = 1 + scene % 4; // 1, 2, 3, 4 px
    const bool points = scene % 3 == 2;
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
