#include "vtkPhongPrimitiveDraw.h"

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

/// OpenGL's near plane z = −w: false when the segment lies wholly in front of it (nearer the
/// eye); else a and b are moved onto it as needed.
bool ClipNear(End& a, End& b)
{
  const float da = a.Clip.z + a.Clip.w, db = b.Clip.z + b.Clip.w;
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
  return std::isfinite(a.Clip.w) && std::isfinite(b.Clip.w) && a.Clip.w > 0.f && b.Clip.w > 0.f;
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

/// Appends the quad of ends e (corners 0..3: start −, end −, end +, start +; points: the
/// square's corners), its sides offset by a (across) and b (along) in NDC, y moved by `tie`,
/// depth by `depth`, as two triangles counter-clockwise on screen (front facing, as OpenGL
/// treats lines and points).
void AppendQuad(DrawBuffers& in, bool colors, bool alpha, const End e[2], const glm::vec2& a,
  const glm::vec2& b, float tie, float depth, std::int32_t face)
{
  VertexOutputs& out = in.Out;
  auto corner = [&](const End& end, float s, float t)
  {
    glm::vec4 c = end.Clip;
    c.x += (s * a.x + t * b.x) * end.Clip.w;
    c.y += (s * a.y + t * b.y + tie) * end.Clip.w;
    c.z += depth * end.Clip.w;
    out.Clip.push_back(c);
    out.CornerPoints.push_back(end.Point);
    out.CornerNormals.push_back(end.Normal);
    if (colors)
    {
      out.FrontColors.push_back(end.Color);
    }
    if (alpha && colors)
    {
      out.Alpha.push_back(end.Alpha);
    }
  };
  const std::uint32_t base = static_cast<std::uint32_t>(out.Clip.size());
  corner(e[0], -1.f, -1.f);
  corner(e[1], -1.f, 1.f);
  corner(e[1], 1.f, 1.f);
  corner(e[0], 1.f, -1.f);
  const glm::vec2 p0 = glm::vec2(out.Clip[base]) / out.Clip[base].w;
  const glm::vec2 p1 = glm::vec2(out.Clip[base + 1]) / out.Clip[base + 1].w;
  const glm::vec2 p2 = glm::vec2(out.Clip[base + 2]) / out.Clip[base + 2].w;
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
      continue; // a zero-length segment covers no pixel (diamond-exit and wide-line rules)
    }
    else
    {
      side = std::abs(d.x) >= std::abs(d.y) ? glm::vec2(0.f, h) : glm::vec2(h, 0.f);
    }
    if (this->Normals == VIEW_FACING && this->What == SEGMENTS)
    {
      e[0].Normal = e[1].Normal = ViewFacingNormal(*this, e);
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
