// SPDX-License-Identifier: BSD-3-Clause
// Image-against-truth figures for the error report; the definitions are in ImageMetrics.h.
#include "ImageMetrics.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace phong::report
{
namespace
{

using Mask = std::vector<unsigned char>;

std::string sizeText(const Image& im)
{
  return std::to_string(im.Width) + "x" + std::to_string(im.Height);
}

void checkImage(const Image& im, const char* what)
{
  if (im.Width < 0 || im.Height < 0)
  {
    throw std::invalid_argument(
      std::string("phong::report: ") + what + " image has a negative size " + sizeText(im));
  }
  const std::size_t n = std::size_t(im.Width) * std::size_t(im.Height);
  if (im.Rgb.size() != 3 * n || im.Covered.size() != n)
  {
    throw std::invalid_argument(std::string("phong::report: ") + what + " image is " +
      sizeText(im) + " but has " + std::to_string(im.Rgb.size()) + " Rgb values (expected " +
      std::to_string(3 * n) + ") and " + std::to_string(im.Covered.size()) +
      " Covered values (expected " + std::to_string(n) + ")");
  }
}

void checkImages(const Image& method, const Image& truth)
{
  checkImage(method, "method");
  checkImage(truth, "truth");
  if (method.Width != truth.Width || method.Height != truth.Height)
  {
    throw std::invalid_argument("phong::report: method image is " + sizeText(method) +
      " but truth image is " + sizeText(truth));
  }
}

template <typename T>
void checkOptional(const std::vector<T>& v, std::size_t n, const char* what)
{
  if (!v.empty() && v.size() != n)
  {
    throw std::invalid_argument(std::string("phong::report: TruthInfo::") + what + " has " +
      std::to_string(v.size()) + " values but the images have " + std::to_string(n) +
      " pixels (give W*H values or none)");
  }
}

bool bothCovered(const Image& m, const Image& t, std::size_t p)
{
  return m.Covered[p] && t.Covered[p];
}

double pixelError(const Image& m, const Image& t, std::size_t p)
{
  double e = 0;
  for (std::size_t c = 0; c < 3; ++c)
  {
    e = std::max(e, std::abs(double(m.Rgb[3 * p + c]) - double(t.Rgb[3 * p + c])));
  }
  return e;
}

double intensity(const Image& im, std::size_t p)
{
  return (double(im.Rgb[3 * p]) + double(im.Rgb[3 * p + 1]) + double(im.Rgb[3 * p + 2])) / 3.0;
}

/// Contour pixels, plus pixels whose coverage (in either image) differs from an in-image
/// 8-neighbour's: both sides of every coverage boundary are marked.
Mask silhouettes(const Image& m, const Image& t, const TruthInfo& info)
{
  const int w = m.Width, h = m.Height;
  Mask s(std::size_t(w) * std::size_t(h), 0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const std::size_t p = std::size_t(j) * w + i;
      bool sil = !info.Contour.empty() && info.Contour[p];
      for (int dj = -1; dj <= 1 && !sil; ++dj)
      {
        for (int di = -1; di <= 1 && !sil; ++di)
        {
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= w || nj >= h)
          {
            continue;
          }
          const std::size_t q = std::size_t(nj) * w + ni;
          sil = (m.Covered[q] != 0) != (m.Covered[p] != 0) ||
            (t.Covered[q] != 0) != (t.Covered[p] != 0);
        }
      }
      s[p] = sil;
    }
  }
  return s;
}

/// Pixels within Chebyshev distance 1 of a marked pixel (the pixel itself included).
Mask dilate(const Mask& s, int w, int h)
{
  Mask d(s.size(), 0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      if (!s[std::size_t(j) * w + i])
      {
        continue;
      }
      for (int nj = std::max(j - 1, 0); nj <= std::min(j + 1, h - 1); ++nj)
      {
        for (int ni = std::max(i - 1, 0); ni <= std::min(i + 1, w - 1); ++ni)
        {
          d[std::size_t(nj) * w + ni] = 1;
        }
      }
    }
  }
  return d;
}

/// rmse, max_abs, p99_abs, interior_rmse and the pixel counts.
void pixelFigures(const Image& m, const Image& t, const Mask& silhouette, ErrorFigures& f)
{
  const Mask nearSilhouette = dilate(silhouette, m.Width, m.Height);
  std::vector<double> errors;
  double sum2 = 0, interiorSum2 = 0;
  for (std::size_t p = 0; p < m.Covered.size(); ++p)
  {
    if (!bothCovered(m, t, p))
    {
      f.CoverageMismatch += (m.Covered[p] != 0) != (t.Covered[p] != 0);
      continue;
    }
    const double e = pixelError(m, t, p);
    errors.push_back(e);
    sum2 += e * e;
    f.MaxAbs = std::max(f.MaxAbs, e);
    if (!nearSilhouette[p])
    {
      interiorSum2 += e * e;
      ++f.InteriorPixels;
    }
  }
  f.ComparedPixels = long(errors.size());
  if (!errors.empty())
  {
    f.Rmse = std::sqrt(sum2 / double(errors.size()));
    // Nearest rank: the ceil(0.99 N)-th smallest, in integers to avoid 0.99·N rounding.
    const std::size_t rank = (99 * errors.size() + 99) / 100;
    std::nth_element(errors.begin(), errors.begin() + (rank - 1), errors.end());
    f.P99Abs = errors[rank - 1];
  }
  if (f.InteriorPixels > 0)
  {
    f.InteriorRmse = std::sqrt(interiorSum2 / double(f.InteriorPixels));
  }
}

/// highlight_peak_ratio, highlight_shift_px and LobePixels.
void highlightFigures(const Image& m, const Image& t, const TruthInfo& info, ErrorFigures& f)
{
  if (info.Specular.empty())
  {
    return;
  }
  double maxSpec = 0;
  std::size_t seed = 0;
  for (std::size_t p = 0; p < t.Covered.size(); ++p)
  {
    if (t.Covered[p] && info.Specular[p] > maxSpec) // NaN never compares greater
    {
      maxSpec = info.Specular[p];
      seed = p;
    }
  }
  if (!(maxSpec > 0) || !std::isfinite(maxSpec))
  {
    return;
  }
  // The lobe around the truth's strongest highlight only (8-connected): a scene with several
  // highlights would otherwise compare the peak of one with the peak of another.
  const int w = m.Width, h = m.Height;
  std::vector<unsigned char> inLobe(t.Covered.size(), 0);
  std::vector<std::size_t> stack{ seed };
  inLobe[seed] = 1;
  while (!stack.empty())
  {
    const std::size_t p = stack.back();
    stack.pop_back();
    const int i = int(p % std::size_t(w)), j = int(p / std::size_t(w));
    for (int dj = -1; dj <= 1; ++dj)
    {
      for (int di = -1; di <= 1; ++di)
      {
        const int x = i + di, y = j + dj;
        if (x < 0 || y < 0 || x >= w || y >= h)
        {
          continue;
        }
        const std::size_t q = std::size_t(y) * std::size_t(w) + std::size_t(x);
        if (!inLobe[q] && t.Covered[q] && info.Specular[q] > 0.5 * maxSpec)
        {
          inLobe[q] = 1;
          stack.push_back(q);
        }
      }
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  double mPeak = -inf, tPeak = -inf;
  std::size_t mArg = 0, tArg = 0;
  long lobe = 0;
  for (std::size_t p = 0; p < m.Covered.size(); ++p) // row-major: strict > keeps the first tie
  {
    if (!bothCovered(m, t, p) || !inLobe[p])
    {
      continue;
    }
    ++lobe;
    const double mi = intensity(m, p), ti = intensity(t, p);
    if (mi > mPeak)
    {
      mPeak = mi;
      mArg = p;
    }
    if (ti > tPeak)
    {
      tPeak = ti;
      tArg = p;
    }
  }
  if (lobe == 0 || !std::isfinite(mPeak) || !std::isfinite(tPeak))
  {
    return;
  }
  f.LobePixels = lobe;
  f.HighlightPeakRatio = tPeak > 0 ? mPeak / tPeak : NAN;
  const std::size_t W = std::size_t(w);
  const double di = double(mArg % W) - double(tArg % W), dj = double(mArg / W) - double(tArg / W);
  f.HighlightShiftPx = std::hypot(di, dj);
}

/// What the edge samples need, shared by every edge.
struct EdgeContext
{
  const Image& M;
  const Image& T;
  const Mask& Silhouette;
  const ShowsTriangle& Shows;
};

/// The two pixels on one side of a sample, with their signed distances to the edge line.
struct Side
{
  int I1 = 0, J1 = 0, I2 = 0, J2 = 0;
  double D1 = 0, D2 = 0;
  int Triangle = -1;
};

/// The pixel containing `x` if it is inside the image, covered in both images and not a
/// silhouette pixel; its signed distance to the line through `a` with unit normal `n` in `d`.
bool usablePixel(
  const EdgeContext& c, glm::dvec2 x, glm::dvec2 a, glm::dvec2 n, int& i, int& j, double& d)
{
  // Written so that NaN fails too; x < W makes floor(x) <= W - 1.
  if (!(x.x >= 0 && x.x < c.M.Width && x.y >= 0 && x.y < c.M.Height))
  {
    return false;
  }
  i = int(std::floor(x.x));
  j = int(std::floor(x.y));
  const std::size_t p = std::size_t(j) * std::size_t(c.M.Width) + std::size_t(i);
  if (!bothCovered(c.M, c.T, p) || c.Silhouette[p])
  {
    return false;
  }
  d = glm::dot(glm::dvec2(i + 0.5, j + 0.5) - a, n);
  return true;
}

/// Side σ of the sample at s: pixels, distances, and the triangle `shows` confirms for both.
std::optional<Side> sideOf(
  const EdgeContext& c, const ScreenEdge& e, glm::dvec2 s, glm::dvec2 n, double sigma)
{
  Side side;
  if (!usablePixel(c, s + sigma * 1.5 * n, e.A, n, side.I1, side.J1, side.D1) ||
    !usablePixel(c, s + sigma * 3.5 * n, e.A, n, side.I2, side.J2, side.D2) ||
    !(std::abs(side.D2 - side.D1) >= 1))
  {
    return std::nullopt;
  }
  const bool left = c.Shows(e.Left, side.I1, side.J1);
  const bool right = c.Shows(e.Right, side.I1, side.J1);
  if (left == right) // neither, or ambiguous
  {
    return std::nullopt;
  }
  side.Triangle = left ? e.Left : e.Right;
  if (!c.Shows(side.Triangle, side.I2, side.J2))
  {
    return std::nullopt;
  }
  return side;
}

struct Fit
{
  double AtEdge, Slope; ///< I_σ(0) and g_σ, the derivative along +n
};

Fit fitSide(const Image& im, const Side& s)
{
  const std::size_t w = std::size_t(im.Width);
  const double i1 = intensity(im, std::size_t(s.J1) * w + std::size_t(s.I1));
  const double i2 = intensity(im, std::size_t(s.J2) * w + std::size_t(s.I2));
  const double g = (i2 - i1) / (s.D2 - s.D1); // d is signed, so this is d/dn on either side
  return { i1 - s.D1 * g, g };
}

/// edge_jump, edge_kink and EdgeSamples.
void edgeFigures(const EdgeContext& c, const std::vector<ScreenEdge>& edges, ErrorFigures& f)
{
  double jumpSum = 0, kinkSum = 0;
  long used = 0;
  for (const ScreenEdge& e : edges)
  {
    const glm::dvec2 ab = e.B - e.A;
    const double len = glm::length(ab);
    if (e.Left < 0 || e.Right < 0 || e.Left == e.Right || !(len > 0) || !std::isfinite(len))
    {
      continue;
    }
    const glm::dvec2 n(-ab.y / len, ab.x / len);
    for (const double u : { 0.25, 0.5, 0.75 })
    {
      const glm::dvec2 s = e.A + u * ab;
      const std::optional<Side> plus = sideOf(c, e, s, n, +1.0);
      const std::optional<Side> minus = plus ? sideOf(c, e, s, n, -1.0) : std::nullopt;
      if (!minus || plus->Triangle == minus->Triangle)
      {
        continue;
      }
      const Fit mp = fitSide(c.M, *plus), mm = fitSide(c.M, *minus);
      const Fit tp = fitSide(c.T, *plus), tm = fitSide(c.T, *minus);
      const double jump = (mp.AtEdge - mm.AtEdge) - (tp.AtEdge - tm.AtEdge);
      const double kink = (mp.Slope - mm.Slope) - (tp.Slope - tm.Slope);
      jumpSum += std::abs(jump);
      kinkSum += std::abs(kink);
      ++used;
    }
  }
  f.EdgeSamples = used;
  if (used > 0)
  {
    f.EdgeJump = jumpSum / double(used);
    f.EdgeKink = kinkSum / double(used);
  }
}

} // namespace

ErrorFigures compare(const Image& method, const Image& truth, const TruthInfo& info,
  const std::vector<ScreenEdge>& edges, const ShowsTriangle& shows)
{
  checkImages(method, truth);
  const std::size_t n = method.Covered.size();
  checkOptional(info.Contour, n, "Contour");
  checkOptional(info.Specular, n, "Specular");
  if (!edges.empty() && !shows)
  {
    throw std::invalid_argument(
      "phong::report::compare: edges given without a ShowsTriangle callback");
  }
  ErrorFigures f;
  const Mask silhouette = silhouettes(method, truth, info);
  pixelFigures(method, truth, silhouette, f);
  highlightFigures(method, truth, info, f);
  edgeFigures(EdgeContext{ method, truth, silhouette, shows }, edges, f);
  return f;
}

std::vector<float> errorMap(const Image& method, const Image& truth)
{
  checkImages(method, truth);
  std::vector<float> map(method.Covered.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t p = 0; p < map.size(); ++p)
  {
    if (bothCovered(method, truth, p))
    {
      map[p] = float(pixelError(method, truth, p));
    }
  }
  return map;
}

} // namespace phong::report
