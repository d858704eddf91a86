// SPDX-License-Identifier: BSD-3-Clause
// The reference's sphere (LightShapesReference.h has the rules and the rectangle): Le ∫ g dω by
// adaptive Gauss–Legendre in long double over the visible part of the sphere in area measure,
// written independently of LightShapes.h (no closed form, no direction-space parametrisation).
// A point on or inside the sphere takes the surface value: the hemisphere facing the centre,
// integrated over directions (the one place a direction parametrisation is the natural one).
#pragma once

#include "LightShapesReference.h"

namespace ref
{

/// A half-space of the sphere's points along a meridian of a patch's frame (pole A, e(φ) the
/// meridian's direction): Z + K1 (1 − cos ξ) + K2(φ) sin ξ ≥ 0, K1 = −r M·A, K2 = r M·e(φ): the
/// function K0 + r M·s of the outward normal s, with Z, its value at the pole, given directly
/// (it keeps its precision when the point nearly touches the sphere or the plane the pole).
struct Cut
{
  V3 M;
  LD Z;
};

/// The frame's two vectors orthogonal to the unit axis.
inline void frame(const V3& axis, V3& b1, V3& b2)
{
  const V3 helper = std::fabs(axis.x) < 0.6L ? V3(1, 0, 0) : V3(0, 1, 0);
  b1 = glm::normalize(glm::cross(helper, axis));
  b2 = glm::cross(axis, b1);
}

/// The roots ξ ∈ (0, xiMax) of Z + K1 (1 − cos ξ) + K2 sin ξ: with t = tan(ξ/2) the quadratic
/// (Z + 2K1) t² + 2K2 t + Z = 0, solved by the form that does not cancel.
inline void cutRoots(LD z, LD k1, LD k2, LD xiMax, std::vector<LD>& roots)
{
  const LD a = z + 2 * k1, disc = k2 * k2 - a * z;
  if (disc < 0)
  {
    return;
  }
  const LD q = -(k2 + std::copysign(std::sqrt(disc), k2));
  for (LD t : { a != 0 ? q / a : LD(-1), q != 0 ? z / q : LD(-1) })
  {
    const LD xi = 2 * std::atan(t);
    if (t > 0 && xi < xiMax)
    {
      roots.push_back(xi);
    }
  }
}

/// A patch of the sphere of radius r about c (relative to the shaded point): the points
/// y = Y0 − 2r sin²(ξ/2) A + r sin ξ e(φ), ξ ≤ XiMax, that satisfy the cuts; Y0 = c + r A is the
/// pole's (given directly), NY0 = N·Y0.
struct Patch
{
  V3 C, Y0, A;
  LD R = 1, XiMax = 0, NY0 = 0;
  LD Gap = 0; ///< d − r
  LD AY0 = 0; ///< A·Y0
  std::vector<Cut> Cuts;
};

/// The azimuths where the pieces of a patch's meridians change: where a cut's root reaches
/// XiMax (graded towards it when the root sweeps there from far below: the meridian's integral
/// then has a logarithmic peak just beyond), where a cut's two roots meet, where two cuts cross
/// on the sphere.
inline std::vector<LD> patchBreaks(const Patch& p, const V3& b1, const V3& b2)
{
  std::vector<LD> breaks{ 0, 2 * kPi };
  auto addAngles = [&](LD kb, LD phiB, LD cosine, LD scale) { // cos(φ − φ_b) = cosine
    if (kb > 0 && std::fabs(cosine) <= 1)
    {
      for (LD sgn : { LD(-1), LD(1) })
      {
        const LD phi = std::fmod(phiB + sgn * std::acos(cosine) + 4 * kPi, 2 * kPi);
        breaks.push_back(phi);
        graded(breaks, phi, scale, 0, 2 * kPi);
      }
    }
  };
  const LD r = p.R, half = std::sin(p.XiMax / 2);
  for (const Cut& cut : p.Cuts)
  {
    const LD k1 = -r * glm::dot(cut.M, p.A);
    const LD kx = r * glm::dot(cut.M, b1), ky = r * glm::dot(cut.M, b2), kb = std::hypot(kx, ky);
    const LD phiB = std::atan2(ky, kx), atMax = cut.Z + 2 * k1 * half * half;
    const LD sweep = kb > 0 ? std::fabs(cut.Z) / kb / p.XiMax : 1;
    addAngles(kb, phiB, kb > 0 ? -atMax / (kb * std::sin(p.XiMax)) : 2, sweep);
    const LD az = (cut.Z + 2 * k1) * cut.Z;
    if (az >= 0)
    {
      addAngles(kb, phiB, kb > 0 ? std::sqrt(az) / kb : 2, 0);
      addAngles(kb, phiB, kb > 0 ? -std::sqrt(az) / kb : 2, 0);
    }
  }
  for (size_t i = 0; i < p.Cuts.size(); ++i)
  {
    for (size_t j = i + 1; j < p.Cuts.size(); ++j) // planes M·(y − c) = −K0 meet in a line
    {
      const V3 &m1 = p.Cuts[i].M, &m2 = p.Cuts[j].M, l = glm::cross(m1, m2);
      const LD ll = glm::dot(l, l);
      const LD k0i = p.Cuts[i].Z - r * glm::dot(m1, p.A), k0j = p.Cuts[j].Z - r * glm::dot(m2, p.A);
      if (!(ll > 0))
      {
        continue;
      }
      const V3 q = (-k0i * glm::cross(m2, l) - k0j * glm::cross(l, m1)) / ll;
      const LD qb = glm::dot(q, l), disc = qb * qb - ll * (glm::dot(q, q) - r * r);
      for (LD sgn : { LD(-1), LD(1) })
      {
        if (disc >= 0)
        {
          const V3 y = q + ((-qb + sgn * std::sqrt(disc)) / ll) * l; // relative to the centre
          const LD phi = std::atan2(glm::dot(y, b2), glm::dot(y, b1));
          breaks.push_back(phi < 0 ? phi + 2 * kPi : phi);
        }
      }
    }
  }
  return breaks;
}

/// Where a patch's integrand peaks, in its frame: the density at the point nearest the shaded
/// point (ξ_D, φ_D, width ScaleD = (d − r)/r), the lobe where its axis meets the sphere (or
/// the limb towards it: ξ_W, φ_W, ScaleW). Stretch: the pole is the nearest point and the
/// density far narrower than the cap (a point near the surface): radialPiece() then changes
/// variable instead of grading.
struct PatchPeaks
{
  LD XiD = 0, PhiD = 0, ScaleD = 0, XiW = -1, PhiW = 0, ScaleW = 0, Width = 0;
  bool Stretch = false;
};

inline PatchPeaks patchPeaks(const Patch& p, const Integrand& g, const V3& b1, const V3& b2)
{
  PatchPeaks k;
  const LD r = p.R, d = glm::length(p.C);
  auto angles = [&](const V3& x, LD& xi, LD& phi)
  {
    xi = std::acos(std::max(LD(-1), std::min(LD(1), glm::dot(x, p.A))));
    phi = std::atan2(glm::dot(x, b2), glm::dot(x, b1));
  };
  angles(-p.C / d, k.XiD, k.PhiD);
  k.ScaleD = p.Gap / r;
  k.Width = lobeWidth(g);
  k.ScaleW = k.Width * k.Width;
  const LD wc = glm::dot(g.R, p.C), disc = wc * wc - (d * d - r * r);
  const LD hit = disc >= 0 ? wc - std::sqrt(disc) : -1;
  if (k.Width > 0)
  {
    angles(hit > 0 ? (hit * g.R - p.C) / r : glm::normalize(g.R - glm::dot(g.R, p.C / d) * p.C / d),
      k.XiW, k.PhiW);
    k.ScaleW = hit > 0 ? k.Width * hit / r : k.ScaleW;
  }
  k.Stretch = k.XiD < 1e-12L && k.ScaleD < 1e-3L;
  return k;
}

/// ∫_a^b radial(ξ) dξ, graded at the peaks; or, when stretched, in t with ξ = k sinh t
/// (k = ScaleD): the density's peak at the pole, of width k, becomes tanh t, smooth (a point
/// 1e-9 from the sphere: no 4^k ladder of pieces).
template <class F>
LD radialPiece(F& radial, LD a, LD b, const PatchPeaks& k, LD absTol, int maxIntervals)
{
  if (k.Stretch)
  {
    auto stretched = [&](LD t)
    { return radial(k.ScaleD * std::sinh(t)) * k.ScaleD * std::cosh(t); };
    const LD ta = std::asinh(a / k.ScaleD), tb = std::asinh(b / k.ScaleD);
    std::vector<LD> ends{ ta, tb };
    if (k.Width > 0)
    {
      const LD tw = std::asinh(k.XiW / k.ScaleD);
      graded(ends, tw, k.ScaleW / (k.ScaleD * std::cosh(tw)), ta, tb);
    }
    return integrate(stretched, ends, kRelTol, absTol, maxIntervals);
  }
  std::vector<LD> ends{ a, b };
  graded(ends, k.XiD, k.ScaleD, a, b);
  if (k.Width > 0)
  {
    graded(ends, k.XiW, k.ScaleW, a, b);
  }
  return integrate(radial, ends, kRelTol, absTol, maxIntervals);
}

/// Le ∫ g dω over the patch, dω = cos θ_y/|y|² dA, Le = 1/(π r²): each meridian is split at
/// the cuts' roots, and graded at the density's peak (the point nearest the shaded point, of
/// width (d − r)/r) and the lobe's (where its axis meets the sphere, or the limb towards it).
inline LD spherePatch(const Patch& p, const Integrand& g)
{
  V3 b1, b2;
  frame(p.A, b1, b2);
  std::vector<LD> breaks = patchBreaks(p, b1, b2);
  const PatchPeaks k = patchPeaks(p, g, b1, b2);
  for (LD turn : { LD(0), 2 * kPi })
  {
    graded(breaks, k.PhiD + turn, k.ScaleD / std::max(std::sin(k.XiD), k.ScaleD), 0, 2 * kPi);
    graded(breaks, k.PhiW + turn, k.Width > 0 ? k.ScaleW / std::max(std::sin(k.XiW), k.ScaleW) : 0,
      0, 2 * kPi);
  }
  const LD r = p.R, na = glm::dot(g.N, p.A);
  LD innerAbs = 0;
  int innerMax = 400;
  auto outer = [&](LD phi)
  {
    const V3 e = std::cos(phi) * b1 + std::sin(phi) * b2;
    const LD ne = glm::dot(g.N, e), ey0 = glm::dot(e, p.Y0);
    std::vector<LD> roots{ 0, p.XiMax };
    for (const Cut& cut : p.Cuts)
    {
      cutRoots(cut.Z, -r * glm::dot(cut.M, p.A), r * glm::dot(cut.M, e), p.XiMax, roots);
    }
    std::sort(roots.begin(), roots.end());
    auto radial = [&](LD xi)
    {
      const LD s2 = std::sin(xi / 2), sx = std::sin(xi);
      const V3 y = p.Y0 - (2 * r * s2 * s2) * p.A + (r * sx) * e;
      const LD yl2 = glm::dot(y, y), yl = std::sqrt(yl2);
      const LD nw = (p.NY0 - 2 * r * s2 * s2 * na + r * sx * ne) / yl;
      // The emitter's cosine −s·y/|y| from the pole's terms (−s·y = −cos ξ A·Y0 − sin ξ e·Y0
      // − 2r sin²(ξ/2)), at least 0 (rounding at the silhouette, where it vanishes).
      const LD sy = -std::cos(xi) * p.AY0 - sx * ey0 - 2 * r * s2 * s2;
      return g(y / yl, nw) * std::max(LD(0), sy / yl) * sx / (kPi * yl2);
    };
    LD sum = 0;
    for (size_t i = 0; i + 1 < roots.size(); ++i)
    {
      const LD mid = (roots[i] + roots[i + 1]) / 2, sm = std::sin(mid / 2);
      bool inside = roots[i + 1] > roots[i];
      for (const Cut& cut : p.Cuts)
      {
        const LD k1 = -r * glm::dot(cut.M, p.A), k2 = r * glm::dot(cut.M, e);
        inside = inside && cut.Z + 2 * k1 * sm * sm + k2 * std::sin(mid) > 0;
      }
      sum += inside ? radialPiece(radial, roots[i], roots[i + 1], k, innerAbs, innerMax) : 0;
    }
    return sum;
  };
  // Each meridian to kRelTol of its own value or, when it is a sliver far below the others
  // (whose value rounding noise would keep from converging), to kRelTol of the whole's share:
  // the whole from a coarse pass first.
  innerMax = 8;
  const LD coarse = integrate(outer, breaks, 1e-6L, 0, 60);
  innerAbs = kRelTol * std::fabs(coarse) / (4 * kPi);
  innerMax = 400;
  return integrate(outer, breaks, kRelTol);
}

/// A point on or inside the sphere takes the value at its surface: Le ∫ g over the hemisphere
/// a·ω ≥ 0 facing the centre (a = c/|c|; any, at the centre), in polar coordinates about a:
/// each cut m·ω = cos ζ (m·a) + sin ζ (m·e(φ)) ≥ 0 bounds ζ on a meridian; φ is split where a
/// cut crosses the rim and where two cross, and graded at the lobe's azimuth.
inline LD surfaceValue(const V3& c, LD r, const Integrand& g)
{
  const LD d = glm::length(c);
  const V3 a = d > 0 ? c / d : V3(1, 0, 0);
  V3 b1, b2;
  frame(a, b1, b2);
  std::vector<V3> cuts = g.cuts();
  std::vector<LD> breaks{ 0, 2 * kPi };
  auto azimuth = [&](const V3& x)
  {
    const LD phi = std::atan2(glm::dot(x, b2), glm::dot(x, b1));
    breaks.push_back(phi < 0 ? phi + 2 * kPi : phi);
  };
  for (size_t i = 0; i < cuts.size(); ++i)
  {
    const V3 rim = glm::cross(cuts[i], a); // the cut's great circle meets the rim at ± this
    azimuth(rim);
    azimuth(-rim);
    for (size_t j = i + 1; j < cuts.size(); ++j)
    {
      const V3 x = glm::cross(cuts[i], cuts[j]);
      azimuth(glm::dot(x, a) >= 0 ? x : -x);
    }
  }
  const LD width = lobeWidth(g);
  if (width > 0)
  {
    const LD wx = glm::dot(g.R, b1), wy = glm::dot(g.R, b2), flat = std::hypot(wx, wy);
    for (LD turn : { LD(0), 2 * kPi })
    {
      graded(breaks, std::atan2(wy, wx) + turn, width / std::max(flat, width), 0, 2 * kPi);
    }
  }
  auto outer = [&](LD phi)
  {
    const V3 e = std::cos(phi) * b1 + std::sin(phi) * b2;
    LD lo = 0, hi = kPi / 2;
    for (const V3& m : cuts)
    {
      const LD ma = glm::dot(m, a), me = glm::dot(m, e);
      if (ma >= 0)
      {
        hi = me < 0 ? std::min(hi, std::atan2(ma, -me)) : hi;
      }
      else
      {
        lo = me > 0 ? std::max(lo, std::atan2(-ma, me)) : hi;
      }
    }
    if (!(lo < hi))
    {
      return LD(0);
    }
    auto inner = [&](LD zeta)
    { return g(std::cos(zeta) * a + std::sin(zeta) * e) * std::sin(zeta); };
    std::vector<LD> ends{ lo, hi };
    if (width > 0)
    {
      const LD zw = std::acos(std::max(LD(-1), std::min(LD(1), glm::dot(g.R, a))));
      graded(ends, zw, width, lo, hi);
    }
    return integrate(inner, ends, kRelTol, 0, 400);
  };
  return integrate(outer, breaks, kRelTol) / (kPi * r * r);
}

/// Le ∫ g dω over the sphere of radius r about c (relative to the point); on or inside it, the
/// surface value. About the point nearest the shaded point, where the visible cap is
/// ξ ≤ atan2(√(d² − r²), r) and the horizon a cut; or, when the horizon nearly touches the cap
/// (r − |z| < r/100), about N, where the horizon is ξ ≤ 2 asin √((z + r)/2r) and the visibility
/// s·a ≥ r/d a cut. d − r, z and z + r from exact products (__float128 holds a product of two
/// doubles), so that a point 1e-9 from the surface keeps them to long double's precision.
inline LD sphere(const V3& c, LD r, const Integrand& g)
{
  using Q = __float128;
  const Q d2 = Q(c.x) * Q(c.x) + Q(c.y) * Q(c.y) + Q(c.z) * Q(c.z);
  const Q zq = Q(g.N.x) * Q(c.x) + Q(g.N.y) * Q(c.y) + Q(g.N.z) * Q(c.z);
  const LD d = std::sqrt(static_cast<LD>(d2)), z = static_cast<LD>(zq);
  const LD zr = static_cast<LD>(zq + Q(r)), dmr = static_cast<LD>(d2 - Q(r) * Q(r)) / (d + r);
  if (!(dmr > 0))
  {
    return surfaceValue(c, r, g);
  }
  const V3 a = -c / d;
  Patch p;
  p.C = c;
  p.R = r;
  p.Gap = dmr;
  const bool lobe = g.What == Integrand::Phong && g.Shininess > 0;
  if (std::fabs(z) < r && r - std::fabs(z) < r / 100)
  {
    p.A = g.N;
    p.Y0 = c + r * g.N;
    p.NY0 = zr;
    p.AY0 = zr;
    p.XiMax = 2 * std::asin(std::sqrt(zr / (2 * r)));
    p.Cuts.push_back({ a, -r * zr / d }); // r a·s − r²/d at s = N
    if (lobe)
    {
      p.Cuts.push_back({ g.R, glm::dot(g.R, p.Y0) });
    }
    return spherePatch(p, g);
  }
  p.A = a;
  p.Y0 = -dmr * a;
  p.NY0 = dmr * z / d;
  p.AY0 = -dmr;
  p.XiMax = std::atan2(std::sqrt(dmr * (d + r)), r);
  p.Cuts.push_back({ g.N, p.NY0 });
  if (lobe)
  {
    p.Cuts.push_back({ g.R, -dmr * glm::dot(g.R, a) });
  }
  return spherePatch(p, g);
}

} // namespace ref
