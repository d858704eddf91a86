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
  const int per = this->What == SEGMENTS ? 2 : 1;
  // Pixels → NDC: 2/W per pixel; the offsets are scaled by w to stay constant on screen.
  const glm::vec2 ndcPerPixel(2.f / float(this->Width), 2.f / float(this->Height));
  const float depth = 2.f * this->DepthOffset; // window depth → NDC
  // Ties: Mesa draws the pixels whose centres lie exactly on a point's or a horizontal line's
  // lower edge and not those on its upper edge; the rasteriser's top-left rule does the
  // opposite. One sub-pixel step down makes its choice Mesa's and moves nothing else there
  // (their edges are horizontal or vertical: every centre is a whole number of steps from them).
  const float step = -ndcPerPixel.y / float(1 << raster::Rasterizer::SubPixelBits);
  const glm::dmat3 model(this->T.Model);
  const glm::dmat3 toObjectNormal = glm::transpose(model); // inverse of the normal matrix
  for (std::size_t i = 0; i < this->Count; ++i)
  {
    const vtkIdType cell = this->CellIds ? this->CellIds[i]
      : this->FaceIds ? this->Mesh.CellOf[static_cast<std::size_t>(this->FaceIds[i])]
                      : -1;
    End e[2];
    for (int k = 0; k < per; ++k)
    {
      const std::uint32_t id = this->Ids[per * i + k];
      const Vec3& p = this->Mesh.Points[id];
      e[k].Clip = this->T.ToClip * glm::vec4(p, 1.f);
      e[k].Point = p;
      e[k].Normal = this->Normals == POINT_NORMALS ? this->Mesh.Normals[id] : Vec3(0.f, 0.f, 1.f);
      const vtkIdType colorId = this->Colors.CellFlag == 1 ? cell : static_cast<vtkIdType>(id);
      e[k].Color = this->Colors(colorId);
      e[k].Alpha = this->AlphaPass ? this->Colors.Alpha(colorId) : 1.f;
    }
    if (this->What == POINTS)
    {
      e[1] = e[0];
    }
    else if (!ClipNear(e[0], e[1]))
    {
      continue;
    }
    if (this->What == POINTS && !(e[0].Clip.z + e[0].Clip.w >= 0.f && e[0].Clip.w > 0.f))
    {
      continue; // OpenGL clips a point whose centre is outside the near plane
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
      // VTK's wireframe normal (vtkOpenGLPolyDataMapper, no normals): with the line's view
      // direction l, cross((l.y, −l.x, 0), l): perpendicular to l, facing the viewer.
      const glm::dvec3 l = this->ViewRotation * (model * glm::dvec3(e[1].Point - e[0].Point));
      glm::dvec3 n(-l.x * l.z, -l.y * l.z, l.x * l.x + l.y * l.y);
      n = glm::length(n) > 0.0 ? glm::normalize(n) : glm::dvec3(0, 0, 1);
      const Vec3 object(toObjectNormal * (glm::transpose(this->ViewRotation) * n));
      e[0].Normal = e[1].Normal = object;
    }
    const glm::vec2 a = side * ndcPerPixel, b = along * ndcPerPixel;
    const float grid = float(1 << raster::Rasterizer::SubPixelBits); // horizontal when snapped:
    const bool flat = std::nearbyint(sa.y * grid) == std::nearbyint(sb.y * grid);
    const float tie = this->What == POINTS || flat ? step : 0.f;
    auto corner = [&](const End& end, float s, float t)
    {
      glm::vec4 c = end.Clip;
      c.x += (s * a.x + t * b.x) * end.Clip.w;
      c.y += (s * a.y + t * b.y + tie) * end.Clip.w;
      c.z += depth * end.Clip.w;
      out.Clip.push_back(c);
      out.CornerPoints.push_back(end.Point);
      out.CornerNormals.push_back(end.Normal);
      if (this->Colors.Any())
      {
        out.FrontColors.push_back(end.Color);
      }
      if (this->AlphaPass && this->Colors.Any())
      {
        out.Alpha.push_back(end.Alpha);
      }
    };
    // Corners 0..3: start −, end −, end +, start + (points: the square's corners).
    const std::uint32_t base = static_cast<std::uint32_t>(out.Clip.size());
    corner(e[0], -1.f, -1.f);
    corner(e[1], -1.f, 1.f);
    corner(e[1], 1.f, 1.f);
    corner(e[0], 1.f, -1.f);
    // Counter-clockwise on screen: front facing, as OpenGL treats lines and points.
    const glm::vec2 p0 = glm::vec2(out.Clip[base]) / out.Clip[base].w;
    const glm::vec2 p1 = glm::vec2(out.Clip[base + 1]) / out.Clip[base + 1].w;
    const glm::vec2 p2 = glm::vec2(out.Clip[base + 2]) / out.Clip[base + 2].w;
    const bool ccw = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x) > 0.f;
    const std::int32_t face = static_cast<std::int32_t>(i);
    if (ccw)
    {
      this->In.Triangles.push_back({ { base, base + 1, base + 2 }, face });
      this->In.Triangles.push_back({ { base, base + 2, base + 3 }, face });
    }
    else
    {
      this->In.Triangles.push_back({ { base, base + 2, base + 1 }, face });
      this->In.Triangles.push_back({ { base, base + 3, base + 2 }, face });
    }
  }
}

} // namespace pass
} // namespace phong
