// SPDX-License-Identifier: BSD-3-Clause
#include "ReportAreaTruth.h"

#include "LightShapesReference.h" // the independent reference (Testing/Cxx), for the estimate

#include <glm/geometric.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <queue>
#include <vector>

namespace phong
{
namespace truth
{
namespace
{
using LD = long double;
using LV3 = glm::vec<3, LD, glm::defaultp>;

/// A pair of integrals, the diffuse and the specular one, integrated together.
struct Pair
{
  LD D = 0, S = 0;
  Pair& operator+=(const Pair& o)
  {
    this->D += o.D;
    this->S += o.S;
    return *this;
  }
  Pair& operator-=(const Pair& o)
  {
    this->D -= o.D;
    this->S -= o.S;
    return *this;
  }
  LD Size() const { return std::fabs(this->D) + std::fabs(this->S); }
};

/// Gauss–Kronrod (7, 15) on [−1, 1] (QUADPACK's qk15 table): Kronrod nodes ±X[k], K weights
/// WK[k], and the Gauss weights WG for the odd k (X[1], X[3], X[5] and the centre X[7] = 0).
const LD X[8] = { 0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
  0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
  0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
  0.207784955007898467600689403773245L, 0.0L };
const LD WK[8] = { 0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
  0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
  0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
  0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L };
const LD WG[4] = { 0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
  0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L };

/// K15 on [a, b] and its error estimate |K15 − G7| summed over the pair.
template <class F>
Pair kronrod(F& f, LD a, LD b, LD& error)
{
  const LD c = (a + b) / 2, h = (b - a) / 2;
  Pair k, g;
  for (int i = 0; i < 8; ++i)
  {
    const int copies = i == 7 ? 1 : 2;
    for (int s = 0; s < copies; ++s)
    {
      const Pair y = f(c + (s ? -h : h) * X[i]);
      k.D += WK[i] * y.D;
      k.S += WK[i] * y.S;
      if (i % 2 == 1)
      {
        g.D += WG[i / 2] * y.D;
        g.S += WG[i / 2] * y.S;
      }
    }
  }
  k.D *= h;
  k.S *= h;
  error = (std::fabs(k.D - h * g.D) + std::fabs(k.S - h * g.S));
  return k;
}

/// Global adaptive over the pieces between `breaks`: the interval with the largest estimate is
/// halved until the estimates sum to at most tolerance × |the result| (D + S), or 2000 pieces.
template <class F>
Pair adaptive(F&& f, std::vector<LD> breaks, LD tolerance)
{
  struct Piece
  {
    LD A, B, Error;
    Pair Value;
    bool operator<(const Piece& o) const { return this->Error < o.Error; }
  };
  std::sort(breaks.begin(), breaks.end());
  std::priority_queue<Piece> queue;
  Pair total;
  LD error = 0;
  auto add = [&](LD a, LD b)
  {
    Piece p{ a, b, 0, Pair() };
    p.Value = kronrod(f, a, b, p.Error);
    total += p.Value;
    error += p.Error;
    queue.push(p);
  };
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
  {
    if (breaks[i + 1] > breaks[i])
    {
      add(breaks[i], breaks[i + 1]);
    }
  }
  while (!queue.empty() && error > tolerance * total.Size() && queue.size() < 2000)
  {
    const Piece worst = queue.top();
    queue.pop();
    total -= worst.Value;
    error -= worst.Error;
    const LD m = (worst.A + worst.B) / 2;
    add(worst.A, m);
    add(m, worst.B);
  }
  return total;
}

/// m·(c + σu + τv) = A0 + A1 σ + A2 τ.
struct Line
{
  LD A0, A1, A2;
  Line(const LV3& m, const LV3& c, const LV3& u, const LV3& v)
    : A0(glm::dot(m, c))
    , A1(glm::dot(m, u))
    , A2(glm::dot(m, v))
  {
  }
  /// τ where the line crosses at σ (NaN when parallel to τ).
  LD Tau(LD s) const { return this->A2 != 0 ? -(this->A0 + this->A1 * s) / this->A2 : NAN; }
};

/// The breaks in σ: the ends, where each line meets τ = ±1, where the two lines meet, and where
/// the lobe's axis meets the plane (`axisSigma`, NaN when it does not: a narrow lobe between
/// the nodes of both rules would pass the error test unseen).
std::vector<LD> SigmaBreaks(const Line& horizon, const Line& lobe, LD axisSigma)
{
  std::vector<LD> breaks{ -1, 1 };
  auto add = [&](LD s)
  {
    if (s > -1 && s < 1)
    {
      breaks.push_back(s);
    }
  };
  for (const Line* l : { &horizon, &lobe })
  {
    for (LD t : { LD(-1), LD(1) })
    {
      add(l->A1 != 0 ? -(l->A0 + l->A2 * t) / l->A1 : 2);
    }
  }
  const LD det = horizon.A1 * lobe.A2 - horizon.A2 * lobe.A1;
  add(det != 0 ? (horizon.A2 * lobe.A0 - horizon.A0 * lobe.A2) / det : 2);
  add(std::isfinite(axisSigma) ? axisSigma : 2);
  return breaks;
}

/// x^n by squaring for a whole n (else std::pow), x > 0.
LD Power(LD x, LD n)
{
  if (n != std::floor(n) || n > 1e6L)
  {
    return std::pow(x, n);
  }
  LD r = 1;
  for (long e = static_cast<long>(n); e > 0; e >>= 1, x *= x)
  {
    r = (e & 1) ? r * x : r;
  }
  return r;
}
} // namespace

AreaIntegrals rectangleIntegrals(const RectangleLight& light, const glm::dvec3& p,
  const glm::dvec3& n, const glm::dvec3& v, double shininess, long double tolerance)
{
  AreaIntegrals out;
  const LV3 c = LV3(light.Position) - LV3(p), u(light.U), w(light.V), N(n), V(v);
  const LV3 emitter = glm::normalize(glm::cross(u, w));
  const LD h = -glm::dot(emitter, c); // the point's height on the emitting side
  if (!(h > 0))
  {
    return out; // in the plane or behind it: nothing
  }
  if (h < 0.02L * std::min(glm::length(u), glm::length(w)))
  {
    return referenceIntegrals(light, p, n, v, shininess); // h/|y|³ peaks: the reference's care
  }
  const LV3 R = glm::normalize(2 * glm::dot(N, V) * N - V);
  const Line horizon(N, c, u, w), lobe(R, c, u, w);
  // σ where the lobe's axis p + tR meets the plane (t > 0), from the Gram system of u, w.
  const LD hit = glm::dot(emitter, c) / glm::dot(emitter, R);
  const LD uu = glm::dot(u, u), uw = glm::dot(u, w), ww = glm::dot(w, w);
  const LV3 b = hit * R - c;
  const LD axisSigma =
    hit > 0 ? (glm::dot(b, u) * ww - glm::dot(b, w) * uw) / (uu * ww - uw * uw) : NAN;
  const LD exponent = shininess;
  long evaluations = 0;
  auto outer = [&](LD s)
  {
    // τ where N·y ≥ 0 (both integrands vanish elsewhere), split where ω·R_V = 0.
    LD lo = -1, hi = 1;
    const LD t0 = horizon.Tau(s);
    if (horizon.A2 > 0)
    {
      lo = std::max(lo, t0);
    }
    else if (horizon.A2 < 0)
    {
      hi = std::min(hi, t0);
    }
    else if (horizon.A0 + horizon.A1 * s < 0)
    {
      return Pair();
    }
    if (!(lo < hi))
    {
      return Pair();
    }
    std::vector<LD> ends{ lo, hi };
    const LD tr = lobe.Tau(s);
    if (tr > lo && tr < hi)
    {
      ends.push_back(tr);
    }
    const LV3 a = c + s * u;
    // Where ω·R_V peaks along a + τw (its derivative's zero), for the same reason.
    const LD ra = glm::dot(R, a), rw = glm::dot(R, w), aw = glm::dot(a, w);
    const LD peak = (ra * aw - rw * glm::dot(a, a)) / (rw * aw - ra * ww);
    if (peak > lo && peak < hi && glm::dot(R, a + peak * w) > 0)
    {
      ends.push_back(peak);
    }
    auto inner = [&](LD t)
    {
      ++evaluations;
      const LV3 y = a + t * w;
      const LD r2 = glm::dot(y, y), r = std::sqrt(r2), density = h / (r2 * r);
      const LD NoW = std::max(LD(0), (horizon.A0 + horizon.A1 * s + horizon.A2 * t) / r);
      const LD RoW = glm::dot(R, y) / r;
      Pair g;
      g.D = NoW * density;
      g.S = NoW > 0 && RoW > 0 ? Power(RoW, exponent) * density : 0;
      return g;
    };
    return adaptive(inner, ends, tolerance);
  };
  const Pair sum = adaptive(outer, SigmaBreaks(horizon, lobe, axisSigma), tolerance);
  out.Diffuse = sum.D / 4; // Le/Ip · |u × v| dσ dτ = dσ dτ / 4
  out.Specular = sum.S / 4;
  out.Evaluations = evaluations;
  return out;
}

AreaIntegrals referenceIntegrals(const RectangleLight& light, const glm::dvec3& p,
  const glm::dvec3& n, const glm::dvec3& v, double shininess)
{
  const ref::V3 c = ref::V3(light.Position) - ref::V3(p), u(light.U), w(light.V);
  AreaIntegrals out;
  out.Reference = true;
  out.Diffuse =
    ref::rectangle(c, u, w, ref::integrand(ref::Integrand::Diffuse, ref::V3(n), ref::V3(v), 0));
  out.Specular = ref::rectangle(
    c, u, w, ref::integrand(ref::Integrand::Phong, ref::V3(n), ref::V3(v), shininess));
  return out;
}

glm::dvec3 areaColor(const RectangleLight& light, const Material<double>& m,
  const glm::dvec3& ambient, const AreaIntegrals& a)
{
  const glm::dvec3 kdCd = m.Diffuse * m.DiffuseColor, ksCs = m.Specular * m.SpecularColor;
  return ambient +
    light.Color * (kdCd * static_cast<double>(a.Diffuse) + ksCs * static_cast<double>(a.Specular));
}

namespace
{
/// The point, the normal turned towards the eye (as renderTruth() does) and the view vector of
/// a covered pixel.
void PixelGeometry(const TruthImage& image, const CameraFrame& frame, const Scene<double>& s, int i,
  int j, glm::dvec3& p, glm::dvec3& n, glm::dvec3& v)
{
  const std::size_t k = image.index(i, j);
  const Ray ray = frame.pixelRay(i, j);
  p = image.Point[k];
  n = glm::dot(image.Normal[k], ray.Direction) > 0 ? -image.Normal[k] : image.Normal[k];
  v = viewVector(s.Eye, p);
}

double MaxChannel(const glm::dvec3& a, const glm::dvec3& b)
{
  const glm::dvec3 d = glm::abs(a - b);
  return std::max(d.x, std::max(d.y, d.z));
}

/// The sampled estimate of the truth's error (see AreaTruthError).
void EstimateError(const TruthImage& image, const CameraFrame& frame,
  const Material<double>& material, const Scene<double>& ambient, const RectangleLight& light,
  const AreaTruthOptions& options, AreaTruthError& e)
{
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::size_t> covered;
  for (std::size_t k = 0; k < image.Covered.size(); ++k)
  {
    if (image.Covered[k])
    {
      covered.push_back(k);
    }
  }
  // Evenly spaced through the image, and the 8 brightest highlight pixels (where the lobe is
  // narrowest on the source).
  const std::size_t even = std::min<std::size_t>(covered.size(), std::max(options.Samples - 8, 0));
  std::vector<std::size_t> sample;
  for (std::size_t s = 0; s < even; ++s)
  {
    sample.push_back(covered[s * covered.size() / even]);
  }
  const std::size_t top = std::min<std::size_t>(covered.size(), 8);
  std::partial_sort(covered.begin(), covered.begin() + top, covered.end(),
    [&](std::size_t a, std::size_t b) { return image.Specular[a] > image.Specular[b]; });
  sample.insert(sample.end(), covered.begin(), covered.begin() + top);
  const std::size_t count = options.Samples > 0 ? sample.size() : 0;
  std::vector<double> toRef(count, 0), toTight(count, 0);
  tbb::parallel_for(std::size_t(0), count,
    [&](std::size_t s)
    {
      const std::size_t k = sample[s];
      const int i = static_cast<int>(k % image.Width), j = static_cast<int>(k / image.Width);
      glm::dvec3 p, n, v;
      PixelGeometry(image, frame, ambient, i, j, p, n, v);
      // The colours differ by Ip·(kd·Cd·ΔD + ks·Cs·ΔS): the light's part alone is compared.
      const double shininess = material.SpecularPower;
      const glm::dvec3 zero(0);
      const glm::dvec3 mine = areaColor(
        light, material, zero, rectangleIntegrals(light, p, n, v, shininess, options.Tolerance));
      const glm::dvec3 tight = areaColor(light, material, zero,
        rectangleIntegrals(light, p, n, v, shininess, options.Tolerance / 1000));
      const glm::dvec3 ref =
        areaColor(light, material, zero, referenceIntegrals(light, p, n, v, shininess));
      toRef[s] = MaxChannel(mine, ref);
      toTight[s] = MaxChannel(mine, tight);
    });
  e.Samples = static_cast<int>(count);
  for (std::size_t s = 0; s < count; ++s)
  {
    e.MaxToReference = std::max(e.MaxToReference, toRef[s]);
    e.MaxToTighter = std::max(e.MaxToTighter, toTight[s]);
  }
  e.SampleMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

TruthImage renderAreaTruth(const AnalyticScene& scene, const Camera& camera,
  const Material<double>& material, const Scene<double>& ambient, const RectangleLight& light,
  bool vtkCompatible, const AreaTruthOptions& options, AreaTruthError* error)
{
  // Geometry, contours and the ambient term: the analytic truth with no lights.
  Scene<double> none = ambient;
  none.NumberOfLights = 0;
  none.Lights = nullptr;
  TruthImage image = renderTruth(scene, camera, material, none, vtkCompatible);
  const CameraFrame frame(camera);
  std::atomic<long> evaluations(0), nearPlane(0);
  tbb::parallel_for(tbb::blocked_range<int>(0, image.Height),
    [&](const tbb::blocked_range<int>& rows)
    {
      long count = 0, handed = 0;
      for (int j = rows.begin(); j != rows.end(); ++j)
      {
        for (int i = 0; i < image.Width; ++i)
        {
          const std::size_t k = image.index(i, j);
          if (!image.Covered[k])
          {
            continue;
          }
          glm::dvec3 p, n, v;
          PixelGeometry(image, frame, none, i, j, p, n, v);
          const AreaIntegrals a =
            rectangleIntegrals(light, p, n, v, material.SpecularPower, options.Tolerance);
          count += a.Evaluations;
          handed += a.Reference ? 1 : 0;
          const glm::dvec3 amb(image.Color[3 * k], image.Color[3 * k + 1], image.Color[3 * k + 2]);
          const glm::dvec3 color = areaColor(light, material, amb, a);
          const glm::dvec3 spec = light.Color * material.Specular * material.SpecularColor *
            static_cast<double>(a.Specular);
          image.Color[3 * k] = color.x;
          image.Color[3 * k + 1] = color.y;
          image.Color[3 * k + 2] = color.z;
          image.Specular[k] = (spec.x + spec.y + spec.z) / 3;
        }
      }
      evaluations += count;
      nearPlane += handed;
    });
  if (error)
  {
    long covered = 0;
    for (unsigned char c : image.Covered)
    {
      covered += c;
    }
    *error = AreaTruthError();
    error->Tolerance = options.Tolerance;
    error->MeanEvaluations = covered > 0 ? static_cast<double>(evaluations) / covered : 0;
    error->ReferencePixels = nearPlane;
    EstimateError(image, frame, material, none, light, options, *error);
  }
  return image;
}

} // namespace truth
} // namespace phong
