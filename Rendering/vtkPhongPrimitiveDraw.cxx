// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongPrimitiveDraw.h"

#include <algorithm>
#include <cmath>

namespace phong
{
namespace pass
{
namespace
{
/// A primitive's end before expansion: clip position and the attributes the shader reads.
struct End
{
  glm::vec4 Clip;
  Vec3 Point, Normal, Color;
  float Alpha;
};

End Lerp(const End& a, const End& b, float t)
{
  return { a.Clip + t * (b.Clip - a.Clip), a.Point + t * (b.Point - a.Point),
    a.Normal + t * (b.Normal - a.Normal), a.Color + t * (b.Color - a.Color),
    a.Alpha + t * (b.Alpha - a.Alpha) };
}

/// Keeps the part of the segment a → b where the plane distance (da at a, db at b) is ≥ 0;
/// false when there is none.
bool ClipPlane(End& a, End& b, float da, float db)
{
  if (!(da >= 0.f) && !(db >= 0.f))
  {
    return false;
  }
  if (da < 0.f)
  {
    a = Lerp(a, b, da / (da - db));
  }
  else if (db < 0.f)
  {
    b = Lerp(b, a, db / (db - da));
  }
  return true;
}

/// OpenGL's near plane z = −w: false when the segment lies wholly in front of it (nearer the
/// eye); else a and b are moved onto it as needed.
bool ClipNear(End& a, End& b)
{
  return ClipPlane(a, b, a.Clip.z + a.Clip.w, b.Clip.z + b.Clip.w) && std::isfinite(a.Clip.w) &&
    std::isfinite(b.Clip.w) && a.Clip.w > 0.f && b.Clip.w > 0.f;
}
} // namespace

namespace
{
/// The ends of primitive i of `d` (a point's twice), clipped to the near plane; false when
/// nothing of it is drawn.
bool MakeEnds(const PrimitiveDraw& d, std::size_t i, End e[2])
{
  const int per = d.What == PrimitiveDraw::SEGMENTS ? 2 : 1;
  const vtkIdType cell = d.CellIds ? d.CellIds[i]
    : d.FaceIds                    ? d.Mesh.CellOf[static_cast<std::size_t>(d.FaceIds[i])]
                                   : -1;
  for (int k = 0; k < per; ++k)
  {
    const std::uint32_t id = d.Ids[per * i + k];
    const Vec3& p = d.Mesh.Points[id];
    e[k].Clip = d.T.ToClip * glm::vec4(p, 1.f);
    e[k].Point = p;
    e[k].Normal = d.Normals == PrimitiveDraw::POINT_NORMALS ? d.Mesh.Normals[id]
      : d.Normals == PrimitiveDraw::CELL_NORMALS
      ? d.Mesh.CellNormals[static_cast<std::size_t>(d.FaceIds[i])]
      : Vec3(0.f, 0.f, 1.f);
    const vtkIdType colorId = d.Colors.CellFlag == 1 ? cell : static_cast<vtkIdType>(id);
    e[k].Color = d.Colors(colorId);
    e[k].Alpha = d.AlphaPass ? d.Colors.Alpha(colorId) : 1.f;
  }
  if (d.What == PrimitiveDraw::POINTS)
  {
    e[1] = e[0];
    // OpenGL clips a point whose centre is outside the near plane.
    return e[0].Clip.z + e[0].Clip.w >= 0.f && e[0].Clip.w > 0.f;
  }
  return ClipNear(e[0], e[1]);
}

/// VTK's wireframe normal (vtkOpenGLPolyDataMapper, no normals): with the line's view direction
/// l, cross((l.y, −l.x, 0), l): perpendicular to l, facing the viewer (object space).
Vec3 ViewFacingNormal(const PrimitiveDraw& d, const End e[2])
{
  const glm::dmat3 model(d.T.Model);
  const glm::dvec3 l = d.ViewRotation * (model * glm::dvec3(e[1].Point - e[0].Point));
  glm::dvec3 n(-l.x * l.z, -l.y * l.z, l.x * l.x + l.y * l.y);
  n = glm::length(n) > 0.0 ? glm::normalize(n) : glm::dvec3(0, 0, 1);
  return Vec3(glm::transpose(model) * (glm::transpose(d.ViewRotation) * n));
}

/// Appends corners c (a convex quadrilateral in either order, clip positions final) as two
/// triangles counter-clockwise on screen (front facing, as OpenGL treats lines and points).
void AppendCorners(DrawBuffers& in, bool colors, bool alpha, const End c[4], std::int32_t face)
{
  VertexOutputs& out = in.Out;
  const std::uint32_t base = static_cast<std::uint32_t>(out.Clip.size());
  for (int k = 0; k < 4; ++k)
  {
    out.Clip.push_back(c[k].Clip);
    out.CornerPoints.push_back(c[k].Point);
    out.CornerNormals.push_back(c[k].Normal);
    if (colors)
    {
      out.FrontColors.push_back(c[k].Color);
    }
    if (alpha && colors)
    {
      out.Alpha.push_back(c[k].Alpha);
    }
  }
  const glm::vec2 p0 = glm::vec2(c[0].Clip) / c[0].Clip.w;
  const glm::vec2 p1 = glm::vec2(c[1].Clip) / c[1].Clip.w;
  const glm::vec2 p2 = glm::vec2(c[2].Clip) / c[2].Clip.w;
  const bool ccw = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x) > 0.f;
  if (ccw)
  {
    in.Triangles.push_back({ { base, base + 1, base + 2 }, face });
    in.Triangles.push_back({ { base, base + 2, base + 3 }, face });
  }
  else
  {
    in.Triangles.push_back({ { base, base + 2, base + 1 }, face });
    in.Triangles.push_back({ { base, base + 3, base + 2 }, face });
  }
}

/// Appends the quad of ends e (corners 0..3: start −, end −, end +, start +; points: the
/// square's corners), its sides offset by a (across) and b (along) in NDC, y moved by `tie`,
/// depth by `depth`.
void AppendQuad(DrawBuffers& in, bool colors, bool alpha, const End e[2], const glm::vec2& a,
  const glm::vec2& b, float tie, float depth, std::int32_t face)
{
  auto corner = [&](const End& end, float s, float t)
  {
    End c = end;
    c.Clip.x += (s * a.x + t * b.x) * end.Clip.w;
    c.Clip.y += (s * a.y + t * b.y + tie) * end.Clip.w;
    c.Clip.z += depth * end.Clip.w;
    return c;
  };
  const End c[4] = { corner(e[0], -1.f, -1.f), corner(e[1], -1.f, 1.f), corner(e[1], 1.f, 1.f),
    corner(e[0], 1.f, -1.f) };
  AppendCorners(in, colors, alpha, c, face);
}
} // namespace

namespace
{
using Fixed = std::int64_t; ///< window coordinates on the rasteriser's sub-pixel grid
constexpr Fixed Unit = Fixed(1) << raster::Rasterizer::SubPixelBits, Half = Unit / 2;

Fixed FloorDiv(Fixed n, Fixed d) // d > 0
{
  return n >= 0 ? n / d : -((-n + d - 1) / d);
}

/// OpenGL's diamond-exit rule (4.6 spec, 14.5.1) for the segment A → B, exactly: pixel f is
/// produced iff the segment meets R_f = {|x − xf| + |y − yf| < 1/2} and B is not in R_f, the
/// ends first moved by −(ε, ε²) for an infinitesimal ε > 0 (the spec's way of settling ends
/// and lines on diamond boundaries). Equivalently each diamond moves by +(ε, ε²): then the line
/// (|slope| ≤ 1 along the major axis) crosses exactly one diamond per major-axis pixel j,
/// MinorPixel(j)'s, over an interval around its centre, and j is produced iff the segment
/// starts before that interval's exit and ends at or after it: a run of consecutive j.
class DiamondExit
{
public:
  DiamondExit(const Fixed a[2], const Fixed b[2])
    : A{ a[0], a[1] }
    , B{ b[0], b[1] }
    , D{ b[0] - a[0], b[1] - a[1] }
    , Major(std::abs(D[0]) >= std::abs(D[1]) ? 0 : 1)
    , Minor(1 - Major)
    , Dir(D[Major] > 0 ? 1 : -1)
    , Den(std::abs(D[Major]) * Unit)
    , Step(Unit * D[Minor] * Dir)
    // On a boundary between two minor-axis pixels the moved diamonds take the upper where an
    // x-major line rises, else the lower (the left one for y-major lines): floor((n − 1) / Den)
    // is the lower for n on the boundary and floor(n / Den) anywhere else.
    , Bias(Major == 0 && D[1] != 0 && (D[0] > 0) == (D[1] > 0) ? 0 : 1)
  {
  }
  const Fixed A[2], B[2], D[2];
  const int Major, Minor; ///< x-major (0) when |dx| ≥ |dy|, as the spec's slope in [−1, 1]
  const Fixed Dir;        ///< travel along the major axis, ±1

  /// The first and last major-axis pixels produced, in increasing order; false if none.
  bool Range(Fixed& lo, Fixed& hi) const
  {
    // Both tests hold from here on (StartsBefore) or up to here (EndsAfter) along the travel,
    // each first within two pixels of its end.
    Fixed first = FloorDiv(this->A[this->Major], Unit) - 2 * this->Dir;
    while (!this->StartsBefore(first))
    {
      first += this->Dir;
    }
    Fixed last = FloorDiv(this->B[this->Major], Unit) + 2 * this->Dir;
    while (!this->EndsAfter(last))
    {
      last -= this->Dir;
    }
    lo = std::min(first, last);
    hi = std::max(first, last);
    return (last - first) * this->Dir >= 0;
  }

  /// The major-axis pixels whose centres lie strictly between the ends, which the width-1
  /// quad through the ends covers, in increasing order; false when an end is level with a
  /// centre (then the rasteriser's fill rule would decide it).
  bool QuadRange(Fixed& lo, Fixed& hi) const
  {
    const Fixed first = std::min(this->A[this->Major], this->B[this->Major]) - Half;
    const Fixed last = std::max(this->A[this->Major], this->B[this->Major]) - Half;
    lo = FloorDiv(first, Unit) + 1;
    hi = -FloorDiv(-last, Unit) - 1;
    return first % Unit != 0 && last % Unit != 0;
  }

  /// Calls run(j0, j1, k) for each longest run [j0, j1) of [lo, hi] with one minor-axis pixel
  /// k, in increasing j: the line's minor coordinate at j's centre is N(j) / Den, and N grows
  /// by Step per pixel (|Step| ≤ Den: k changes by one at most).
  template <class Run>
  void Runs(Fixed lo, Fixed hi, Run&& run) const
  {
    const Fixed n = this->Numerator(lo);
    Fixed k = FloorDiv(n, this->Den), r = n - k * this->Den; // 0 ≤ r < Den
    for (Fixed j = lo; j <= hi;)
    {
      Fixed count = hi - j + 1;
      if (this->Step > 0)
      {
        count = std::min(count, (this->Den - r + this->Step - 1) / this->Step);
      }
      else if (this->Step < 0)
      {
        count = std::min(count, r / -this->Step + 1);
      }
      run(j, j + count, k);
      j += count;
      r += count * this->Step;
      k += r >= this->Den ? 1 : r < 0 ? -1 : 0;
      r -= r >= this->Den ? this->Den : r < 0 ? -this->Den : 0;
    }
  }

private:
  const Fixed Den, Step, Bias;

  static Fixed Centre(Fixed j) { return j * Unit + Half; }
  Fixed Numerator(Fixed j) const
  {
    return (this->A[this->Minor] * this->D[this->Major] +
             (Centre(j) - this->A[this->Major]) * this->D[this->Minor]) *
      this->Dir -
      this->Bias;
  }
  /// The minor-axis pixel whose diamond the line crosses at major-axis pixel j: the one the
  /// line's minor coordinate at j's centre falls in.
  Fixed MinorPixel(Fixed j) const { return FloorDiv(this->Numerator(j), this->Den); }

  /// p in the moved diamond of pixel (j, MinorPixel(j)): on its boundary only right of the
  /// centre (where moving the diamond by +ε in x takes p inside).
  bool InDiamond(const Fixed p[2], Fixed j) const
  {
    const Fixed u = p[this->Major] - Centre(j);
    if (std::abs(u) > Half)
    {
      return false;
    }
    const Fixed v = p[this->Minor] - Centre(this->MinorPixel(j)), r = std::abs(u) + std::abs(v);
    return r < Half || (r == Half && (this->Major == 0 ? u : v) > 0);
  }
  /// The segment starts before it leaves j's diamond: in it, or short of its centre (moved by
  /// +ε, which only breaks ties).
  bool StartsBefore(Fixed j) const
  {
    return (this->Dir > 0 ? this->A[this->Major] <= Centre(j) : this->A[this->Major] > Centre(j)) ||
      this->InDiamond(this->A, j);
  }
  /// The segment ends after it leaves j's diamond: outside it and past its centre.
  bool EndsAfter(Fixed j) const
  {
    return (this->Dir > 0 ? this->B[this->Major] > Centre(j) : this->B[this->Major] <= Centre(j)) &&
      !this->InDiamond(this->B, j);
  }
};

/// Window position of c on the sub-pixel grid, rounded as the rasteriser rounds its vertices.
void Snap(const glm::vec4& c, int width, int height, Fixed out[2])
{
  const float invW = 1.f / c.w;
  const float x = (c.x * invW * 0.5f + 0.5f) * float(width) * float(Unit);
  const float y = (c.y * invW * 0.5f + 0.5f) * float(height) * float(Unit);
  out[0] = static_cast<Fixed>(x + std::copysign(0.5f, x));
  out[1] = static_cast<Fixed>(y + std::copysign(0.5f, y));
}

/// The segment's attributes (and clip position) at screen parameter t along it: the clip-space
/// parameter follows from 1/w being linear on screen. Beyond an end (by up to half a pixel)
/// while w stays positive and the depth within the depth range (no near-plane clipping, no
/// fragment dropped), else the end's.
End At(const End e[2], double t)
{
  const double wa = e[0].Clip.w, wb = e[1].Clip.w;
  const double den = t * wa + (1.0 - t) * wb;
  if (den > 0.5 * std::min(wa, wb))
  {
    const End c = Lerp(e[0], e[1], static_cast<float>(t * wa / den));
    if ((t >= 0.0 && t <= 1.0) || std::abs(c.Clip.z) <= c.Clip.w)
    {
      return c;
    }
  }
  return t < 0.0 ? e[0] : e[1];
}

/// Clip position of window point (x, y) (units of 1/256 px) with the attributes of `at`, depth
/// moved by `depth`.
End Corner(const PrimitiveDraw& d, const End& at, Fixed x, Fixed y, float depth)
{
  End c = at;
  c.Clip.x = static_cast<float>((double(x) * 2.0 / (double(Unit) * d.Width) - 1.0) * c.Clip.w);
  c.Clip.y = static_cast<float>((double(y) * 2.0 / (double(Unit) * d.Height) - 1.0) * c.Clip.w);
  c.Clip.z += depth * c.Clip.w;
  return c;
}

/// Appends the runs of [lo, hi] (within the viewport) of `line` (segment e) as rectangles: they
/// meet on pixel boundaries, the first and last end a sub-pixel step beyond their outer
/// centres (the attributes are barely extrapolated); across, they span the pixels.
void AppendRuns(const PrimitiveDraw& d, const End e[2], const DiamondExit& line, Fixed lo, Fixed hi,
  float depth, std::int32_t face)
{
  const int major = line.Major, size[2] = { d.Width, d.Height };
  lo = std::max<Fixed>(lo, 0);
  hi = std::min<Fixed>(hi, size[major] - 1);
  auto boundary = [&](Fixed j) {
    return j == lo ? j * Unit + Half - 1 : j > hi ? j * Unit - Half + 1 : j * Unit;
  };
  auto corner = [&](const End& at, Fixed along, Fixed across) {
    return major == 0 ? Corner(d, at, along, across, depth) : Corner(d, at, across, along, depth);
  };
  const double length = double(line.D[major]);
  Fixed m0 = boundary(lo);
  End from = At(e, double(m0 - line.A[major]) / length);
  line.Runs(lo, hi,
    [&](Fixed /* j0 */, Fixed j1, Fixed k)
    {
      const Fixed m1 = boundary(j1);
      const End to = At(e, double(m1 - line.A[major]) / length);
      if (k >= 0 && k < size[line.Minor])
      {
        const End c[4] = { corner(from, m0, k * Unit), corner(to, m1, k * Unit),
          corner(to, m1, (k + 1) * Unit), corner(from, m0, (k + 1) * Unit) };
        AppendCorners(d.In, d.Colors.Any(), d.AlphaPass, c, face);
      }
      m0 = m1;
      from = to;
    });
}

/// Appends the width-1 quad through the snapped ends pa, pb of segment e (corners on the grid,
/// so its long edges are the line ±1/2 exactly). The rasteriser's fill rule settles centres on
/// them as the spec's perturbation does (the upper of two where an x-major line rises, else
/// the lower or the left one), once a horizontal quad is moved a sub-pixel step down (its rule
/// takes the upper there).
void AppendGridQuad(const PrimitiveDraw& d, const End e[2], const DiamondExit& line,
  const Fixed pa[2], const Fixed pb[2], float depth, std::int32_t face)
{
  const Fixed dx = line.Major == 0 ? 0 : Half, dy = line.Major == 0 ? Half : 0;
  const Fixed down = line.D[1] == 0 ? 1 : 0;
  const End c[4] = { Corner(d, e[0], pa[0] - dx, pa[1] - dy - down, depth),
    Corner(d, e[1], pb[0] - dx, pb[1] - dy - down, depth),
    Corner(d, e[1], pb[0] + dx, pb[1] + dy - down, depth),
    Corner(d, e[0], pa[0] + dx, pa[1] + dy - down, depth) };
  AppendCorners(d.In, d.Colors.Any(), d.AlphaPass, c, face);
}

/// Appends the pixels of the width-1 segment e[0] → e[1] (clipped to the rasteriser's guard
/// band first, so that the grid coordinates stay small): the quad through its ends where that
/// covers exactly them (or all but the first, then drawn alone), else each run of them in one
/// row (x-major; column, y-major) as a rectangle; attributes as the wide-line quad's.
void AppendDiamondExit(const PrimitiveDraw& d, End e[2], float depth, std::int32_t face)
{
  const float gx = 1.f + 2.f * raster::Rasterizer::GuardBandPixels / float(d.Width);
  const float gy = 1.f + 2.f * raster::Rasterizer::GuardBandPixels / float(d.Height);
  End& a = e[0];
  End& b = e[1];
  if (!ClipPlane(a, b, gx * a.Clip.w - a.Clip.x, gx * b.Clip.w - b.Clip.x) ||
    !ClipPlane(a, b, gx * a.Clip.w + a.Clip.x, gx * b.Clip.w + b.Clip.x) ||
    !ClipPlane(a, b, gy * a.Clip.w - a.Clip.y, gy * b.Clip.w - b.Clip.y) ||
    !ClipPlane(a, b, gy * a.Clip.w + a.Clip.y, gy * b.Clip.w + b.Clip.y))
  {
    return;
  }
  Fixed pa[2], pb[2];
  Snap(a.Clip, d.Width, d.Height, pa);
  Snap(b.Clip, d.Width, d.Height, pb);
  if (pa[0] == pb[0] && pa[1] == pb[1])
  {
    return; // a zero-length segment produces nothing
  }
  const DiamondExit line(pa, pb);
  Fixed lo = 0, hi = 0, quadLo = 0, quadHi = 0;
  if (!line.Range(lo, hi))
  {
    return;
  }
  // The rule differs from the quad's columns at most by the first pixel (added: the start is
  // in its diamond, past the centre) and the last (left out: the end is in its diamond).
  const Fixed first = line.Dir > 0 ? lo : hi;
  if (line.QuadRange(quadLo, quadHi) && (line.Dir > 0 ? hi == quadHi : lo == quadLo))
  {
    if (first != (line.Dir > 0 ? quadLo : quadHi))
    {
      AppendRuns(d, e, line, first, first, depth, face);
    }
    if (quadLo <= quadHi)
    {
      AppendGridQuad(d, e, line, pa, pb, depth, face);
    }
    return;
  }
  AppendRuns(d, e, line, lo, hi, depth, face);
}
} // namespace

void PrimitiveDraw::Build()
{
  VertexOutputs& out = this->In.Out;
  const std::size_t corners = 4 * this->Count;
  out.Clip.clear();
  out.CornerPoints.clear();
  out.CornerNormals.clear();
  out.FrontColors.clear();
  out.BackColors.clear();
  out.Alpha.clear();
  this->In.Triangles.clear();
  out.Clip.reserve(corners);
  out.CornerPoints.reserve(corners);
  out.CornerNormals.reserve(corners);
  out.FrontColors.reserve(this->Colors.Any() ? corners : 0);
  this->In.Triangles.reserve(2 * this->Count);
  // Pixels → NDC: 2/W per pixel; the offsets are scaled by w to stay constant on screen.
  const glm::vec2 ndcPerPixel(2.f / float(this->Width), 2.f / float(this->Height));
  const float depth = 2.f * this->DepthOffset; // window depth → NDC
  // Non-antialiased line widths are rounded (at least 1): below 1.5 the diamond-exit rule.
  const bool diamondExit = this->What == SEGMENTS && this->Size < 1.5f;
  // Ties: Mesa draws the pixels whose centres lie exactly on a point's or a horizontal line's
  // lower edge and not those on its upper edge; the rasteriser's top-left rule does the
  // opposite. One sub-pixel step down makes its choice Mesa's and moves nothing else there
  // (their edges are horizontal or vertical: every centre is a whole number of steps from them).
  const float step = -ndcPerPixel.y / float(1 << raster::Rasterizer::SubPixelBits);
  for (std::size_t i = 0; i < this->Count; ++i)
  {
    End e[2];
    if (!MakeEnds(*this, i, e))
    {
      continue;
    }
    if (this->Normals == VIEW_FACING && this->What == SEGMENTS)
    {
      e[0].Normal = e[1].Normal = ViewFacingNormal(*this, e);
    }
    if (diamondExit)
    {
      AppendDiamondExit(*this, e, depth, static_cast<std::int32_t>(i));
      continue;
    }
    // Screen direction, and the offset of the quad's sides (pixels, then NDC).
    const glm::vec2 sa = glm::vec2(e[0].Clip) / e[0].Clip.w / ndcPerPixel;
    const glm::vec2 sb = glm::vec2(e[1].Clip) / e[1].Clip.w / ndcPerPixel;
    const glm::vec2 d = sb - sa;
    const float h = 0.5f * this->Size;
    glm::vec2 along(0.f), side(0.f);
    if (this->What == POINTS)
    {
      along = glm::vec2(h, 0.f);
      side = glm::vec2(0.f, h);
    }
    else if (d.x == 0.f && d.y == 0.f)
    {
      continue; // a zero-length segment covers no pixel (the wide-line rule)
    }
    else
    {
      side = std::abs(d.x) >= std::abs(d.y) ? glm::vec2(0.f, h) : glm::vec2(h, 0.f);
    }
    const float grid = float(1 << raster::Rasterizer::SubPixelBits); // horizontal when snapped:
    const bool flat = std::nearbyint(sa.y * grid) == std::nearbyint(sb.y * grid);
    const float tie = this->What == POINTS || flat ? step : 0.f;
    AppendQuad(this->In, this->Colors.Any(), this->AlphaPass, e, side * ndcPerPixel,
      along * ndcPerPixel, tie, depth, static_cast<std::int32_t>(i));
  }
}

} // namespace pass
} // namespace phong
