// SPDX-License-Identifier: BSD-3-Clause
// The report's image-against-truth figures (no VTK) on small images built from formulas, with the
// expected values worked out by hand (or by closed forms) rather than by the code under test.
#include "ImageMetrics.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <stdexcept>

using namespace phong::report;

namespace
{

using Colour = std::function<glm::dvec3(int i, int j)>;
using Coverage = std::function<bool(int i, int j)>;

/// A w×h image with the colour and coverage of each pixel (i, j) from formulas.
Image MakeImage(int w, int h, const Colour& colour, const Coverage& covered = nullptr)
{
  Image im;
  im.Width = w;
  im.Height = h;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const glm::dvec3 c = colour(i, j);
      im.Rgb.insert(im.Rgb.end(), { float(c.r), float(c.g), float(c.b) });
      im.Covered.push_back(!covered || covered(i, j) ? 1 : 0);
    }
  }
  return im;
}

/// A grey image of intensity v(i, j), spread over the channels so that only their mean is v.
using Grey = std::function<double(int i, int j)>;

Image MakeGrey(int w, int h, const Grey& v, const Coverage& cov = nullptr)
{
  return MakeImage(
    w, h, [&](int i, int j) { return glm::dvec3(v(i, j) + 0.05, v(i, j), v(i, j) - 0.05); }, cov);
}

ErrorFigures Compare(const Image& m, const Image& t, const TruthInfo& info = {})
{
  return compare(m, t, info, {}, nullptr);
}

const ShowsTriangle kNoShows = nullptr;

} // namespace

// ---------------------------------------------------------------------------------------------
// rmse, max_abs, p99_abs

TEST(ImageMetricsPixels, ConstantOffsetIsTheRmseMaxAndP99)
{
  const Image truth = MakeImage(10, 10, [](int, int) { return glm::dvec3(0.3, 0.5, 0.7); });
  // e is the max over channels: R is off by 0.1, G by 0.05, B not at all.
  const Image method = MakeImage(10, 10, [](int, int) { return glm::dvec3(0.4, 0.45, 0.7); });
  const ErrorFigures f = Compare(method, truth);
  EXPECT_NEAR(f.Rmse, 0.1, 1e-6);
  EXPECT_NEAR(f.MaxAbs, 0.1, 1e-6);
  EXPECT_NEAR(f.P99Abs, 0.1, 1e-6);
  EXPECT_NEAR(f.InteriorRmse, 0.1, 1e-6);
  EXPECT_EQ(f.ComparedPixels, 100);
  EXPECT_EQ(f.InteriorPixels, 100); // the image border is not a silhouette
  EXPECT_EQ(f.CoverageMismatch, 0);
}

TEST(ImageMetricsPixels, P99IsTheNearestRank)
{
  // Errors 0.01·k, k = 1..100, in a shuffled order: the 99th smallest is 0.99.
  std::vector<int> k(100);
  std::iota(k.begin(), k.end(), 1);
  std::shuffle(k.begin(), k.end(), std::mt19937(7));
  const Image truth = MakeGrey(10, 10, [](int, int) { return 0.05; });
  const Image method = MakeGrey(10, 10, [&](int i, int j) { return 0.05 + 0.009 * k[j * 10 + i]; });
  const ErrorFigures f = Compare(method, truth);
  EXPECT_NEAR(f.P99Abs, 0.009 * 99, 1e-6);
  EXPECT_NEAR(f.MaxAbs, 0.009 * 100, 1e-6);
  // sum k² = n(n+1)(2n+1)/6 = 338350.
  EXPECT_NEAR(f.Rmse, 0.009 * std::sqrt(338350.0 / 100), 1e-6);

  // 50 pixels: rank ceil(49.5) = 50, the largest (not the 49th).
  const Image truth50 = MakeGrey(10, 5, [](int, int) { return 0.05; });
  const Image method50 =
    MakeGrey(10, 5, [](int i, int j) { return 0.05 + 0.009 * (j * 10 + i + 1); });
  EXPECT_NEAR(Compare(method50, truth50).P99Abs, 0.009 * 50, 1e-6);
}

TEST(ImageMetricsPixels, OutliersUnderOnePercentDoNotMoveP99)
{
  // 200 pixels with error 0.05; outliers of 0.9 in the first `outliers` pixels.
  const auto run = [](int outliers)
  {
    const Image truth = MakeGrey(20, 10, [](int, int) { return 0.05; });
    const Image method =
      MakeGrey(20, 10, [&](int i, int j) { return j * 20 + i < outliers ? 0.95 : 0.1; });
    return Compare(method, truth);
  };
  const ErrorFigures one = run(1);
  EXPECT_NEAR(one.P99Abs, 0.05, 1e-6);
  EXPECT_NEAR(one.MaxAbs, 0.9, 1e-6);
  EXPECT_NEAR(one.Rmse, std::sqrt((199 * 0.05 * 0.05 + 0.9 * 0.9) / 200), 1e-6);
  EXPECT_NEAR(run(2).P99Abs, 0.05, 1e-6); // exactly 1%: rank 198 of 200 is still 0.05
  EXPECT_NEAR(run(3).P99Abs, 0.9, 1e-6);  // 1.5%: rank 198 is an outlier
}

// ---------------------------------------------------------------------------------------------
// interior_rmse and coverage

TEST(ImageMetricsPixels, InteriorExcludesATwoPixelBandAroundAHole)
{
  // 20×20, a 4×4 hole [8,11]² in both images. The silhouette is the hole's pixels next to
  // covered ones and the ring [7,12]² around it; distance <= 1 from those is [6,13]². The band
  // [6,13]² minus the hole (48 pixels) has error 0.5, the rest 0.1.
  const auto inHole = [](int i, int j) { return i >= 8 && i <= 11 && j >= 8 && j <= 11; };
  const auto inBand = [](int i, int j) { return i >= 6 && i <= 13 && j >= 6 && j <= 13; };
  const auto covered = [&](int i, int j) { return !inHole(i, j); };
  const Image truth = MakeGrey(
    20, 20, [](int, int) { return 0.2; }, covered);
  const Image method = MakeGrey(
    20, 20, [&](int i, int j) { return inBand(i, j) ? 0.7 : 0.3; }, covered);
  const ErrorFigures f = Compare(method, truth);
  EXPECT_EQ(f.ComparedPixels, 400 - 16);
  EXPECT_EQ(f.InteriorPixels, 400 - 64);
  EXPECT_NEAR(f.InteriorRmse, 0.1, 1e-6);
  EXPECT_NEAR(f.Rmse, std::sqrt((48 * 0.25 + 336 * 0.01) / 384), 1e-6);
  EXPECT_NEAR(f.MaxAbs, 0.5, 1e-6);
  EXPECT_EQ(f.CoverageMismatch, 0);
}

TEST(ImageMetricsPixels, TruthContoursAreSilhouettes)
{
  // A contour pixel at (5, 5) inside full coverage excludes its 3×3 neighbourhood.
  const auto near55 = [](int i, int j) { return std::abs(i - 5) <= 1 && std::abs(j - 5) <= 1; };
  const Image truth = MakeGrey(10, 10, [](int, int) { return 0.5; });
  const Image method = MakeGrey(10, 10, [&](int i, int j) { return near55(i, j) ? 0.8 : 0.6; });
  TruthInfo info;
  info.Contour.assign(100, 0);
  info.Contour[5 * 10 + 5] = 1;
  const ErrorFigures f = Compare(method, truth, info);
  EXPECT_EQ(f.InteriorPixels, 91);
  EXPECT_NEAR(f.InteriorRmse, 0.1, 1e-6);
  EXPECT_NEAR(f.Rmse, std::sqrt((9 * 0.09 + 91 * 0.01) / 100), 1e-6);
  EXPECT_NEAR(Compare(method, truth).InteriorRmse, f.Rmse, 1e-9); // without it: no exclusion
}

TEST(ImageMetricsPixels, CoverageMismatchIsCountedAndExcluded)
{
  // 10×10. Truth misses (0, 9), the method misses (5, 5): 2 mismatches, with a huge colour
  // difference there that must not reach the error. Both miss (9, 0): neither compared nor a
  // mismatch. Each hole's 3×3 silhouette dilates to 5×5 clipped by the image: 9 + 25 + 9.
  const auto truthCov = [](int i, int j) { return !(i == 0 && j == 9) && !(i == 9 && j == 0); };
  const auto methodCov = [](int i, int j) { return !(i == 5 && j == 5) && !(i == 9 && j == 0); };
  const auto mismatch = [](int i, int j) { return (i == 0 && j == 9) || (i == 5 && j == 5); };
  const Image truth = MakeImage(
    10, 10, [&](int i, int j) { return glm::dvec3(mismatch(i, j) ? 0.0 : 0.4); }, truthCov);
  const Image method = MakeImage(
    10, 10, [&](int i, int j) { return glm::dvec3(mismatch(i, j) ? 1.0 : 0.6); }, methodCov);
  const ErrorFigures f = Compare(method, truth);
  EXPECT_EQ(f.CoverageMismatch, 2);
  EXPECT_EQ(f.ComparedPixels, 97);
  EXPECT_EQ(f.InteriorPixels, 100 - 9 - 25 - 9);
  EXPECT_NEAR(f.Rmse, 0.2, 1e-6);
  EXPECT_NEAR(f.MaxAbs, 0.2, 1e-6);

  const std::vector<float> map = errorMap(method, truth);
  ASSERT_EQ(map.size(), 100u);
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 10; ++i)
    {
      const float e = map[j * 10 + i];
      if (truthCov(i, j) && methodCov(i, j))
      {
        EXPECT_NEAR(e, 0.2f, 1e-6f) << i << "," << j;
      }
      else
      {
        EXPECT_TRUE(std::isnan(e)) << i << "," << j;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Highlight

TEST(ImageMetricsHighlight, ScaledAndShiftedLobe)
{
  // Truth: a Gaussian lobe (sigma 6) peaking at pixel (15, 18); the method's is scaled by 0.6 and
  // peaks at (18, 22), 5 px away and inside the truth's lobe (G > 0.5 <=> r² < 72 ln 2 ≈ 49.9).
  const double sigma2 = 36;
  const auto gauss = [&](int i, int j, int ci, int cj)
  { return std::exp(-((i - ci) * (i - ci) + (j - cj) * (j - cj)) / (2 * sigma2)); };
  const glm::dvec3 tint(0.9, 0.6, 0.3);
  const auto truthCov = [](int i, int j) { return !(i == 39 && j == 0); };
  const Image truth = MakeImage(
    40, 40, [&](int i, int j) { return tint * gauss(i, j, 15, 18); }, truthCov);
  const Image method = MakeImage(40, 40,
    [&](int i, int j)
    { return i == 35 && j == 35 ? glm::dvec3(1.0) : 0.6 * tint * gauss(i, j, 18, 22); });
  TruthInfo info;
  for (int j = 0; j < 40; ++j)
  {
    for (int i = 0; i < 40; ++i)
    {
      info.Specular.push_back(gauss(i, j, 15, 18));
    }
  }
  info.Specular[39] = 100; // (39, 0) is not covered in the truth: must not set the threshold

  const ErrorFigures f = compare(method, truth, info, {}, kNoShows);
  EXPECT_NEAR(f.HighlightPeakRatio, 0.6, 1e-6);
  EXPECT_NEAR(f.HighlightShiftPx, 5.0, 1e-12);
  long lattice = 0; // integer offsets with x² + y² <= 49, all inside the image
  for (int y = -7; y <= 7; ++y)
  {
    for (int x = -7; x <= 7; ++x)
    {
      lattice += x * x + y * y <= 49;
    }
  }
  EXPECT_EQ(f.LobePixels, lattice);
}

TEST(ImageMetricsHighlight, OnlyTheStrongestLobeCounts)
{
  // Two highlights: the strongest at (10, 10), a second (0.8 of it, still above half) at (30, 30)
  // where the method is brighter. The lobe is the strongest one's region, so the ratio compares
  // peaks of the same highlight and the shift stays 0 instead of jumping ~28 px.
  const auto lobe = [](int i, int j, int c)
  { return std::exp(-((i - c) * (i - c) + (j - c) * (j - c)) / 18.0); };
  const Image truth =
    MakeGrey(40, 40, [&](int i, int j) { return 0.5 * lobe(i, j, 10) + 0.4 * lobe(i, j, 30); });
  const Image method =
    MakeGrey(40, 40, [&](int i, int j) { return 0.45 * lobe(i, j, 10) + 0.9 * lobe(i, j, 30); });
  TruthInfo info;
  for (int j = 0; j < 40; ++j)
  {
    for (int i = 0; i < 40; ++i)
    {
      info.Specular.push_back(lobe(i, j, 10) + 0.8 * lobe(i, j, 30));
    }
  }
  const ErrorFigures f = compare(method, truth, info, {}, kNoShows);
  EXPECT_NEAR(f.HighlightPeakRatio, 0.9, 1e-3);
  EXPECT_EQ(f.HighlightShiftPx, 0.0);
}

TEST(ImageMetricsHighlight, TiesTakeTheFirstPixelInRowMajorOrder)
{
  // The whole 5×5 image is the lobe. Truth is flat (argmax: (0, 0), not (4, 4)); the method has
  // two equal peaks, (3, 0) (index 3: 3 px from (0, 0), sqrt(17) from (4, 4)) before (2, 4).
  const Image truth = MakeGrey(5, 5, [](int, int) { return 0.5; });
  const Image method = MakeGrey(
    5, 5, [](int i, int j) { return (i == 3 && j == 0) || (i == 2 && j == 4) ? 0.8 : 0.5; });
  TruthInfo info;
  info.Specular.assign(25, 0.3);
  const ErrorFigures f = compare(method, truth, info, {}, kNoShows);
  EXPECT_EQ(f.LobePixels, 25);
  EXPECT_NEAR(f.HighlightPeakRatio, 1.6, 1e-6);
  EXPECT_NEAR(f.HighlightShiftPx, 3.0, 1e-12);
}

TEST(ImageMetricsHighlight, NoSpecularGivesNaN)
{
  const Image truth = MakeGrey(6, 4, [](int, int) { return 0.5; });
  const Image method = MakeGrey(6, 4, [](int, int) { return 0.6; });
  TruthInfo zero;
  zero.Specular.assign(24, 0.0);
  for (const TruthInfo& info : { TruthInfo{}, zero })
  {
    const ErrorFigures f = compare(method, truth, info, {}, kNoShows);
    EXPECT_TRUE(std::isnan(f.HighlightPeakRatio));
    EXPECT_TRUE(std::isnan(f.HighlightShiftPx));
    EXPECT_EQ(f.LobePixels, 0);
    EXPECT_NEAR(f.Rmse, 0.1, 1e-6); // the rest is still measured
  }
}

// ---------------------------------------------------------------------------------------------
// Edges

namespace
{
// Two triangles filling the square [4,28]² of a 32×32 image, sharing the diagonal (4,4)-(28,28):
// triangle 0 above it (y > x), triangle 1 below. The square's outer edges are boundary edges.
constexpr int kSize = 32;

bool InSquare(double x, double y)
{
  return x > 4 && x < 28 && y > 4 && y < 28;
}

bool SquareCovered(int i, int j)
{
  return InSquare(i + 0.5, j + 0.5);
}

// Signed distance of pixel (i, j)'s centre to the diagonal, positive above it.
double AboveDiagonal(int i, int j)
{
  return ((j + 0.5) - (i + 0.5)) / std::sqrt(2.0);
}

bool ShowsBySide(int t, int i, int j)
{
  EXPECT_GE(t, 0) << "asked about a missing triangle";
  const double x = i + 0.5, y = j + 0.5;
  return InSquare(x, y) && (t == 0 ? y > x : y < x);
}

std::vector<ScreenEdge> SquareEdges()
{
  std::vector<ScreenEdge> e(1);
  e[0].A = { 4, 4 };
  e[0].B = { 28, 28 };
  e[0].Left = 0;
  e[0].Right = 1;
  // Boundary edges (one drawn triangle): no samples, no call with triangle -1.
  e.push_back({ { 4, 4 }, { 28, 4 }, 1, -1 });
  e.push_back({ { 4, 4 }, { 4, 28 }, -1, 0 });
  return e;
}

// A truth with gradient components along and across the edge.
double TruthRamp(int i, int j)
{
  return 0.2 + 0.01 * (i + 0.5) + 0.005 * (j + 0.5);
}

ErrorFigures CompareSquare(
  const Grey& method, const TruthInfo& info = {}, const Coverage& methodCov = SquareCovered)
{
  const Image t = MakeGrey(kSize, kSize, TruthRamp, SquareCovered);
  const Image m = MakeGrey(kSize, kSize, method, methodCov);
  return compare(m, t, info, SquareEdges(), ShowsBySide);
}
} // namespace

TEST(ImageMetricsEdges, FlatLikeStepIsAJumpWithoutKink)
{
  const ErrorFigures f = CompareSquare(
    [](int i, int j) { return TruthRamp(i, j) + (AboveDiagonal(i, j) > 0 ? 0.2 : 0.0); });
  EXPECT_EQ(f.EdgeSamples, 3);
  EXPECT_NEAR(f.EdgeJump, 0.2, 1e-5);
  EXPECT_NEAR(f.EdgeKink, 0.0, 1e-5);
}

TEST(ImageMetricsEdges, GouraudLikeSlopeChangeIsAKinkWithoutJump)
{
  const ErrorFigures f = CompareSquare(
    [](int i, int j) { return TruthRamp(i, j) + 0.01 * std::max(AboveDiagonal(i, j), 0.0); });
  EXPECT_EQ(f.EdgeSamples, 3);
  EXPECT_NEAR(f.EdgeJump, 0.0, 1e-5);
  EXPECT_NEAR(f.EdgeKink, 0.01, 1e-5);
}

TEST(ImageMetricsEdges, MethodEqualToTruthGivesZero)
{
  const ErrorFigures f = CompareSquare(TruthRamp);
  EXPECT_EQ(f.EdgeSamples, 3);
  EXPECT_NEAR(f.EdgeJump, 0.0, 1e-7);
  EXPECT_NEAR(f.EdgeKink, 0.0, 1e-7);
}

TEST(ImageMetricsEdges, HandComputedVerticalEdge)
{
  // 20×20, edge x = 10 from y = 2 to 18: samples at y = 6, 10, 14 use the pixels of columns
  // 8 and 6 (centres 1.5 and 3.5 px left of it) and 11 and 13 (1.5 and 3.5 px right).
  // Method intensity by column: 6 → 0.1, 8 → 0.2, 11 → 0.5, 13 → 0.9. Along +x:
  //   left:  slope (0.2 − 0.1)/2 = 0.05, value at the edge 0.2 + 1.5·0.05 = 0.275
  //   right: slope (0.9 − 0.5)/2 = 0.2,  value at the edge 0.5 − 1.5·0.2  = 0.2
  // step 0.2 − 0.275 = −0.075, kink 0.2 − 0.05 = 0.15. The truth, a ramp along x, has neither.
  const auto column = [](int i, int) {
    return i == 6 ? 0.1 : i == 8 ? 0.2 : i == 11 ? 0.5 : i == 13 ? 0.9 : 0.3;
  };
  const Image method = MakeGrey(20, 20, column);
  const Image truth = MakeGrey(20, 20, [](int i, int) { return 0.1 + 0.04 * i; });
  const ShowsTriangle shows = [](int t, int i, int)
  { return t == 0 ? i + 0.5 < 10 : i + 0.5 > 10; };
  std::vector<ScreenEdge> edges{ { { 10, 2 }, { 10, 18 }, 0, 1 } };
  const ErrorFigures f = compare(method, truth, {}, edges, shows);
  EXPECT_EQ(f.EdgeSamples, 3);
  EXPECT_NEAR(f.EdgeJump, 0.075, 1e-6);
  EXPECT_NEAR(f.EdgeKink, 0.15, 1e-6);

  // The other orientation (the opposite normal) and the other id order give the same figures.
  edges = { { { 10, 18 }, { 10, 2 }, 1, 0 } };
  const ErrorFigures g = compare(method, truth, {}, edges, shows);
  EXPECT_EQ(g.EdgeSamples, 3);
  EXPECT_NEAR(g.EdgeJump, f.EdgeJump, 1e-12);
  EXPECT_NEAR(g.EdgeKink, f.EdgeKink, 1e-12);

  // A third triangle shows column 6 (left of x = 7): the left side's two pixels disagree.
  const ShowsTriangle third = [](int t, int i, int)
  { return t == 0 ? i + 0.5 < 10 && i + 0.5 > 7 : i + 0.5 > 10; };
  const ErrorFigures h = compare(method, truth, {}, edges, third);
  EXPECT_EQ(h.EdgeSamples, 0);
  EXPECT_TRUE(std::isnan(h.EdgeJump));
}

TEST(ImageMetricsEdges, RejectedByShowsGivesNoSamples)
{
  const Image t = MakeGrey(kSize, kSize, TruthRamp, SquareCovered);
  const Image m = MakeGrey(
    kSize, kSize, [](int, int) { return 0.4; }, SquareCovered);
  const ErrorFigures none = compare(m, t, {}, SquareEdges(), [](int, int, int) { return false; });
  EXPECT_EQ(none.EdgeSamples, 0);
  EXPECT_TRUE(std::isnan(none.EdgeJump));
  EXPECT_TRUE(std::isnan(none.EdgeKink));

  // Both sides showing the same triangle (as across an occluding fold) is not an edge sample.
  const ErrorFigures same = compare(
    m, t, {}, SquareEdges(), [](int tri, int i, int j) { return tri == 0 && SquareCovered(i, j); });
  EXPECT_EQ(same.EdgeSamples, 0);
  EXPECT_TRUE(std::isnan(same.EdgeJump));

  // Triangle 1 also claiming the pixels above the diagonal makes that side ambiguous.
  const ErrorFigures both = compare(m, t, {}, SquareEdges(),
    [](int tri, int i, int j) { return tri == 1 ? SquareCovered(i, j) : ShowsBySide(tri, i, j); });
  EXPECT_EQ(both.EdgeSamples, 0);
}

TEST(ImageMetricsEdges, PixelsLessThanOnePixelApartAreNotAFit)
{
  // An edge tilted 10° from the vertical, so long that only its midpoint s samples the 24×24
  // image; its unit normal n = (cos 10°, sin 10°). With s + 1.5n at x = 11.01, s + 3.5n is at
  // x = 12.98: the pixels are columns 11 and 12 of row 10, |d2 − d1| = cos 10° < 1, rejected.
  // With x = 11.5 instead, columns 11 and 13: |d2 − d1| = 2 cos 10°, used.
  const double th = 10 * std::acos(-1.0) / 180;
  const glm::dvec2 n(std::cos(th), std::sin(th)), along(n.y, -n.x); // n = (−along.y, along.x)
  const Image im = MakeGrey(24, 24, [](int i, int j) { return 0.02 * i + 0.01 * j; });
  const auto samples = [&](double x1)
  {
    const glm::dvec2 s = glm::dvec2(x1, 10.2) - 1.5 * n;
    const ShowsTriangle bySide = [=](int t, int i, int j)
    { return (glm::dot(glm::dvec2(i + 0.5, j + 0.5) - s, n) > 0) == (t == 1); };
    const std::vector<ScreenEdge> edges{ { s - 100.0 * along, s + 100.0 * along, 0, 1 } };
    return compare(im, im, {}, edges, bySide).EdgeSamples;
  };
  EXPECT_EQ(samples(11.01), 0);
  EXPECT_EQ(samples(11.5), 1);
}

TEST(ImageMetricsEdges, SilhouetteAndUncoveredPixelsDropSamples)
{
  // The u = 0.5 sample (16, 16) uses pixel (14, 17) above the diagonal; mark it a truth contour.
  // The u = 0.25 sample (10, 10) uses pixel (12, 7) below it; leave it out of the method's image.
  // The u = 0.75 sample (22, 22) is far from both and stays.
  TruthInfo info;
  info.Contour.assign(kSize * kSize, 0);
  info.Contour[17 * kSize + 14] = 1;
  const auto methodCov = [](int i, int j) { return SquareCovered(i, j) && !(i == 12 && j == 7); };
  const auto step = [](int i, int j)
  { return TruthRamp(i, j) + (AboveDiagonal(i, j) > 0 ? 0.2 : 0.0); };
  const ErrorFigures f = CompareSquare(step, info, methodCov);
  EXPECT_EQ(f.EdgeSamples, 1);
  EXPECT_NEAR(f.EdgeJump, 0.2, 1e-5);
  EXPECT_EQ(CompareSquare(step, info).EdgeSamples, 2);
}

TEST(ImageMetricsEdges, EdgesOutsideTheImageOrDegenerateAreSkipped)
{
  // 8×8, triangle 0 left of x = 4 and 1 right of it. The control edge on x = 4 gives 3 samples
  // (columns 0, 2 | 5, 7); the others must add none, and must not crash.
  const Image im = MakeGrey(8, 8, [](int i, int) { return 0.1 * i; });
  const ShowsTriangle shows = [](int t, int i, int) { return t == 0 ? i + 0.5 < 4 : i + 0.5 > 4; };
  const double nan = std::nan("");
  const std::vector<ScreenEdge> edges{ { { 4, 1 }, { 4, 7 }, 0, 1 },       // the control
    { { 0.2, -50 }, { 0.2, 50 }, 0, 1 },                                   // one side off the image
    { { -1e300, 3 }, { 1e300, 3 }, 0, 1 }, { { nan, 1 }, { 2, 2 }, 0, 1 }, // huge, NaN
    { { 3, 3 }, { 3, 3 }, 0, 1 }, { { 1, 1 }, { 6, 6 }, 2, 2 } };          // no length, one id
  const ErrorFigures f = compare(im, im, {}, edges, shows);
  EXPECT_EQ(f.EdgeSamples, 3);
  EXPECT_NEAR(f.EdgeJump, 0.0, 1e-12);
  EXPECT_NEAR(f.EdgeKink, 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Sizes and empty input

TEST(ImageMetricsInput, MismatchedSizesThrow)
{
  const Image a = MakeGrey(4, 3, [](int, int) { return 0.5; });
  const Image wider = MakeGrey(5, 3, [](int, int) { return 0.5; });
  EXPECT_THROW(Compare(a, wider), std::invalid_argument);
  EXPECT_THROW(errorMap(wider, a), std::invalid_argument);

  Image shortRgb = a;
  shortRgb.Rgb.pop_back();
  EXPECT_THROW(Compare(shortRgb, a), std::invalid_argument);
  Image shortCov = a;
  shortCov.Covered.pop_back();
  EXPECT_THROW(Compare(a, shortCov), std::invalid_argument);
  EXPECT_THROW(errorMap(a, shortCov), std::invalid_argument);
  Image negative;
  negative.Width = -1;
  negative.Height = -1;
  EXPECT_THROW(Compare(negative, negative), std::invalid_argument);

  TruthInfo badContour;
  badContour.Contour.assign(11, 0);
  EXPECT_THROW(Compare(a, a, badContour), std::invalid_argument);
  TruthInfo badSpecular;
  badSpecular.Specular.assign(13, 0.0);
  EXPECT_THROW(Compare(a, a, badSpecular), std::invalid_argument);

  const std::vector<ScreenEdge> edges{ { { 0, 0 }, { 3, 3 }, 0, 1 } };
  EXPECT_THROW(compare(a, a, {}, edges, nullptr), std::invalid_argument);
  try
  {
    Compare(a, wider);
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("4x3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("5x3"), std::string::npos) << e.what();
  }
}

TEST(ImageMetricsInput, EmptyInputGivesZerosAndNaNs)
{
  const auto expectEmpty = [](const ErrorFigures& f)
  {
    EXPECT_EQ(f.Rmse, 0);
    EXPECT_EQ(f.MaxAbs, 0);
    EXPECT_EQ(f.P99Abs, 0);
    EXPECT_EQ(f.InteriorRmse, 0);
    EXPECT_EQ(f.ComparedPixels, 0);
    EXPECT_EQ(f.InteriorPixels, 0);
    EXPECT_TRUE(std::isnan(f.HighlightPeakRatio));
    EXPECT_TRUE(std::isnan(f.HighlightShiftPx));
    EXPECT_TRUE(std::isnan(f.EdgeJump));
    EXPECT_TRUE(std::isnan(f.EdgeKink));
    EXPECT_EQ(f.EdgeSamples, 0);
  };
  const Image empty;
  const std::vector<ScreenEdge> edges{ { { 0, 0 }, { 3, 3 }, 0, 1 } };
  expectEmpty(compare(empty, empty, {}, edges, [](int, int, int) { return true; }));
  EXPECT_TRUE(errorMap(empty, empty).empty());

  // Nothing covered: no error, no highlight (the specular is on background), no edges.
  const Image blank = MakeGrey(
    6, 6, [](int, int) { return 0.5; }, [](int, int) { return false; });
  TruthInfo info;
  info.Specular.assign(36, 1.0);
  const ErrorFigures f = compare(blank, blank, info, edges, [](int, int, int) { return true; });
  expectEmpty(f);
  EXPECT_EQ(f.CoverageMismatch, 0);
}
