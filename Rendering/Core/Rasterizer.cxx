#include "Rasterizer.h"

#include "PhongLighting.h" // for phong::toByte

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace phong
{
namespace raster
{

void Framebuffer::resize(int width, int height, const Planes& planes)
{
  const std::size_t n0 = static_cast<std::size_t>(width) * height;
  const std::size_t bytes = planes.Bytes ? 4 * n0 : 0, faces = planes.Faces ? n0 : 0;
  if (width != this->Width || height != this->Height || bytes != this->Bytes.size() ||
    faces != this->Face.size())
  {
    this->Cleared = false; // new storage: the next clear() must cover everything
  }
  this->Width = width;
  this->Height = height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  this->Color.resize(3 * n);
  this->Depth.resize(n);
  this->Face.resize(faces);
  this->Hits.assign(planes.Hits ? n : 0, 0);
  this->Bytes.resize(bytes);
}

void Framebuffer::clear(const glm::vec3& background)
{
  // Outside the last touched rectangle the buffers still hold this background: clear only
  // that rectangle when nothing else changed (memory traffic ∝ what was drawn).
  const bool hits = !this->Hits.empty();
  const bool partial = this->Cleared && !hits && background == this->Background;
  const int y0 = partial ? this->MinY : 0, y1 = partial ? this->MaxY : this->Height - 1;
  const int x0 = partial ? this->MinX : 0, x1 = partial ? this->MaxX : this->Width - 1;
  this->MinX = this->MinY = 0;
  this->MaxX = this->MaxY = -1;
  this->Background = background;
  this->Cleared = true;
  const bool bytes = !this->Bytes.empty(), faces = !this->Face.empty();
  const std::uint8_t bg[4] = { phong::toByte(background.x), phong::toByte(background.y),
    phong::toByte(background.z), 255 };
  if (x0 > x1 || y0 > y1)
  {
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(y0, y1 + 1, 16), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
    {
      const std::size_t b = static_cast<std::size_t>(y) * this->Width;
      for (std::size_t i = b + x0; i <= b + x1; ++i)
      {
        this->Color[3 * i] = background.x;
        this->Color[3 * i + 1] = background.y;
        this->Color[3 * i + 2] = background.z;
        this->Depth[i] = 1.0f;
        if (faces)
        {
          this->Face[i] = -1;
        }
        if (bytes)
        {
          std::copy(bg, bg + 4, &this->Bytes[4 * i]);
        }
        if (hits)
        {
          this->Hits[i] = 0;
        }
      }
    }
  });
}

namespace
{
/// Outcode against the view frustum (OpenGL clip space): a bit per plane the vertex is outside.
int outcode(const glm::vec4& c)
{
  return (c.x < -c.w) | (c.x > c.w) << 1 | (c.y < -c.w) << 2 | (c.y > c.w) << 3 | (c.z < -c.w) << 4 |
    (c.z > c.w) << 5;
}

/// Sutherland–Hodgman against one plane, `distance` ≥ 0 inside; the source-vertex weights
/// interpolate linearly, as positions do.
template <typename Distance>
void clipPolygon(std::vector<Rasterizer::ClippedVertex>& poly, std::vector<Rasterizer::ClippedVertex>& scratch,
  Distance distance)
{
  scratch.clear();
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const Rasterizer::ClippedVertex& a = poly[i];
    const Rasterizer::ClippedVertex& b = poly[(i + 1) % poly.size()];
    const float da = distance(a.Clip), db = distance(b.Clip);
    if (da >= 0)
    {
      scratch.push_back(a);
    }
    if ((da >= 0) != (db >= 0))
    {
      const float t = da / (da - db);
      Rasterizer::ClippedVertex v{ a.Clip + t * (b.Clip - a.Clip), {}, a.Source };
      for (int j = 0; j < 3; ++j)
      {
        v.Weight[j] = a.Weight[j] + t * (b.Weight[j] - a.Weight[j]);
      }
      scratch.push_back(v);
    }
  }
  poly.swap(scratch);
}
} // namespace

void Rasterizer::setup(const Framebuffer& fb, const std::vector<glm::vec4>& clip,
  const std::vector<Triangle>& triangles, const Options& options)
{
  this->TilesX = (fb.Width + TileSize - 1) / TileSize;
  this->TilesY = (fb.Height + TileSize - 1) / TileSize;
  const std::size_t nTiles = static_cast<std::size_t>(this->TilesX) * this->TilesY;
  const std::size_t n = triangles.size();
  // The chunking depends on the triangle count only, never on the number of threads.
  const std::size_t nChunks = std::min<std::size_t>(64, n / 8192 + 1);
  this->Chunks.resize(nChunks);
  const std::uint32_t nVertices = static_cast<std::uint32_t>(clip.size());
  const float W = static_cast<float>(fb.Width), H = static_cast<float>(fb.Height);
  const float gx = 1.0f + 2.0f * GuardBandPixels / W, gy = 1.0f + 2.0f * GuardBandPixels / H;
  const std::int64_t step = std::int64_t(1) << SubPixelBits, half = step / 2;

  // Window coordinates of a clip-space vertex: NDC, viewport, snap to 8 sub-pixel bits.
  auto flags = [&](const glm::vec4& c) {
    const bool clip = !(c.z >= -c.w && std::fabs(c.x) <= gx * c.w && std::fabs(c.y) <= gy * c.w);
    return static_cast<std::uint8_t>(outcode(c) | (clip ? NeedsClip : 0));
  };
  auto project = [&](const glm::vec4& c) {
    Screen v;
    if (!(c.w > 0.0f))
    {
      v.X = v.Y = 0;
      v.Z = v.InvW = 0.0f;
      return v; // behind the eye: only the clipper's new vertices are drawn
    }
    v.InvW = 1.0f / c.w;
    // Round half away from zero (std::lround's rule), inline: lround is a library call.
    auto snap = [](float f) { return static_cast<std::int32_t>(f + (f >= 0.0f ? 0.5f : -0.5f)); };
    v.X = snap((c.x * v.InvW * 0.5f + 0.5f) * W * step);
    v.Y = snap((c.y * v.InvW * 0.5f + 0.5f) * H * step);
    v.Z = c.z * v.InvW * 0.5f + 0.5f;
    return v;
  };
  this->Projected.resize(clip.size());
  this->Flags.resize(clip.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, clip.size(), 8192),
    [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
      {
        this->Projected[i] = project(clip[i]);
        this->Flags[i] = flags(clip[i]);
      }
    });

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nChunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<ClippedVertex> poly, scratch;
    for (std::size_t c = r.begin(); c != r.end(); ++c)
    {
      Chunk& chunk = this->Chunks[c];
      chunk.Triangles.clear();
      chunk.Extra.clear();
      chunk.ExtraScreen.clear();
      chunk.Clipped = 0;
      chunk.MinX = fb.Width;
      chunk.MinY = fb.Height;
      chunk.MaxX = chunk.MaxY = -1;
      chunk.Bins.resize(nTiles);
      for (auto& bin : chunk.Bins)
      {
        bin.clear();
      }
      auto screen = [&](std::uint32_t i) -> const Screen& {
        return i < nVertices ? this->Projected[i] : chunk.ExtraScreen[i - nVertices];
      };
      // Facing, culling, bounding box and binning of one triangle of projected vertices.
      auto emit = [&](std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, std::int32_t face) {
        const Screen &a = screen(i0), &b = screen(i1), &d = screen(i2);
        const std::int64_t area = detail::edge(a.X, a.Y, b.X, b.Y, d.X, d.Y);
        if (area == 0 || (area < 0 && options.CullBackFaces))
        {
          return; // covers no sample, or culled
        }
        Setup s;
        s.Front = area > 0;
        s.Index[0] = i0;
        s.Index[1] = s.Front ? i1 : i2; // counter-clockwise for the edge functions
        s.Index[2] = s.Front ? i2 : i1;
        s.Face = face;
        // Pixels whose centre can be inside: ceil((min − ½)/1) … floor((max − ½)/1).
        const std::int64_t minX = std::min({ a.X, b.X, d.X }), maxX = std::max({ a.X, b.X, d.X });
        const std::int64_t minY = std::min({ a.Y, b.Y, d.Y }), maxY = std::max({ a.Y, b.Y, d.Y });
        // Floor and ceiling of v / 2^SubPixelBits: arithmetic shifts round towards −∞.
        auto floorDiv = [](std::int64_t v) { return v >> SubPixelBits; };
        auto ceilDiv = [](std::int64_t v) { return (v + (std::int64_t(1) << SubPixelBits) - 1) >> SubPixelBits; };
        const std::int64_t x0 = std::max<std::int64_t>(0, ceilDiv(minX - half));
        const std::int64_t x1 = std::min<std::int64_t>(fb.Width - 1, floorDiv(maxX - half));
        const std::int64_t y0 = std::max<std::int64_t>(0, ceilDiv(minY - half));
        const std::int64_t y1 = std::min<std::int64_t>(fb.Height - 1, floorDiv(maxY - half));
        if (x0 > x1 || y0 > y1)
        {
          return;
        }
        s.MinX = static_cast<std::int16_t>(x0);
        s.MaxX = static_cast<std::int16_t>(x1);
        s.MinY = static_cast<std::int16_t>(y0);
        s.MaxY = static_cast<std::int16_t>(y1);
        const std::uint32_t id = static_cast<std::uint32_t>(chunk.Triangles.size());
        if (id >= TileBuffers::IndexMask)
        {
          return; // beyond 2^26 triangles in one chunk (> 4·10^9 in a draw): not drawn
        }
        chunk.Triangles.push_back(s);
        chunk.MinX = std::min<int>(chunk.MinX, static_cast<int>(x0));
        chunk.MinY = std::min<int>(chunk.MinY, static_cast<int>(y0));
        chunk.MaxX = std::max<int>(chunk.MaxX, static_cast<int>(x1));
        chunk.MaxY = std::max<int>(chunk.MaxY, static_cast<int>(y1));
        for (int ty = static_cast<int>(y0) / TileSize; ty <= static_cast<int>(y1) / TileSize; ++ty)
        {
          for (int tx = static_cast<int>(x0) / TileSize; tx <= static_cast<int>(x1) / TileSize; ++tx)
          {
            chunk.Bins[static_cast<std::size_t>(ty) * this->TilesX + tx].push_back(id);
          }
        }
      };

      const std::size_t begin = n * c / nChunks, end = n * (c + 1) / nChunks;
      for (std::size_t t = begin; t < end; ++t)
      {
        const Triangle& tri = triangles[t];
        const std::uint8_t fa = this->Flags[tri.Index[0]], fb_ = this->Flags[tri.Index[1]],
                           fd = this->Flags[tri.Index[2]];
        if (fa & fb_ & fd & ~NeedsClip)
        {
          continue; // entirely outside one frustum plane
        }
        if (!((fa | fb_ | fd) & NeedsClip))
        {
          emit(tri.Index[0], tri.Index[1], tri.Index[2], tri.Face);
          continue;
        }
        // Crosses the near plane (or leaves the guard band): clip in homogeneous space,
        // where positions and vertex weights are linear, then fan-triangulate.
        ++chunk.Clipped;
        const std::uint32_t source = static_cast<std::uint32_t>(t);
        poly.assign({ { clip[tri.Index[0]], { 1, 0, 0 }, source }, { clip[tri.Index[1]], { 0, 1, 0 }, source },
          { clip[tri.Index[2]], { 0, 0, 1 }, source } });
        clipPolygon(poly, scratch, [](const glm::vec4& p) { return p.z + p.w; });
        clipPolygon(poly, scratch, [&](const glm::vec4& p) { return gx * p.w - p.x; });
        clipPolygon(poly, scratch, [&](const glm::vec4& p) { return gx * p.w + p.x; });
        clipPolygon(poly, scratch, [&](const glm::vec4& p) { return gy * p.w - p.y; });
        clipPolygon(poly, scratch, [&](const glm::vec4& p) { return gy * p.w + p.y; });
        if (poly.size() < 3)
        {
          continue;
        }
        const std::uint32_t first = nVertices + static_cast<std::uint32_t>(chunk.Extra.size());
        for (const ClippedVertex& v : poly)
        {
          chunk.Extra.push_back(v);
          chunk.ExtraScreen.push_back(project(v.Clip)); // inside the clip planes now
        }
        for (std::uint32_t k = 1; k + 1 < poly.size(); ++k)
        {
          emit(first, first + k, first + k + 1, tri.Face);
        }
      }
    }
  });
}

std::size_t Rasterizer::rasterizeTile(Framebuffer& fb, int tile, TileBuffers& tb, const Options& options) const
{
  const int tx0 = (tile % this->TilesX) * TileSize, ty0 = (tile / this->TilesX) * TileSize;
  const int tx1 = std::min(tx0 + TileSize, fb.Width) - 1, ty1 = std::min(ty0 + TileSize, fb.Height) - 1;
  tb.X0 = tx0;
  tb.Y0 = ty0;
  tb.MinX = tx1 + 1;
  tb.MinY = ty1 + 1;
  tb.MaxX = tb.MaxY = -1;
  const auto binned = [tile](const Chunk& c) { return !c.Bins[static_cast<std::size_t>(tile)].empty(); };
  if (std::none_of(this->Chunks.begin(), this->Chunks.end(), binned))
  {
    return 0;
  }
  const std::size_t n = static_cast<std::size_t>(TileSize) * TileSize;
  tb.Depth.resize(n);
  tb.L0.resize(n);
  tb.L1.resize(n);
  tb.Ref.resize(n);
  for (int y = ty0; y <= ty1; ++y) // this draw starts from the frame's depth, with no fragments
  {
    const std::size_t row = static_cast<std::size_t>(y - ty0) * TileSize;
    std::copy_n(&fb.Depth[static_cast<std::size_t>(y) * fb.Width + tx0], tx1 - tx0 + 1, &tb.Depth[row]);
    std::fill_n(&tb.Ref[row], tx1 - tx0 + 1, TileBuffers::None);
  }
  const std::uint32_t nVertices = static_cast<std::uint32_t>(this->Projected.size());
  const std::int64_t step = std::int64_t(1) << SubPixelBits, half = step / 2;
  std::size_t count = 0;
  for (std::size_t c = 0; c < this->Chunks.size(); ++c) // submission order: deterministic depth ties
  {
    const Chunk& chunk = this->Chunks[c];
    for (std::uint32_t t : chunk.Bins[static_cast<std::size_t>(tile)])
    {
      const Setup& s = chunk.Triangles[t];
      const int x0 = std::max<int>(s.MinX, tx0), x1 = std::min<int>(s.MaxX, tx1);
      const int y0 = std::max<int>(s.MinY, ty0), y1 = std::min<int>(s.MaxY, ty1);
      if (x0 > x1 || y0 > y1)
      {
        continue;
      }
      const Screen* q[3];
      for (int k = 0; k < 3; ++k)
      {
        q[k] = s.Index[k] < nVertices ? &this->Projected[s.Index[k]] : &chunk.ExtraScreen[s.Index[k] - nVertices];
      }
      const std::uint32_t ref = static_cast<std::uint32_t>(c) << TileBuffers::IndexBits | t;
      const float Z[3] = { q[0]->Z, q[1]->Z, q[2]->Z };
      const std::int64_t X0 = q[0]->X, Y0 = q[0]->Y, X1 = q[1]->X, Y1 = q[1]->Y, X2 = q[2]->X, Y2 = q[2]->Y;
      const std::int64_t b0 = detail::fillBias(X1, Y1, X2, Y2);
      const std::int64_t b1 = detail::fillBias(X2, Y2, X0, Y0);
      const std::int64_t b2 = detail::fillBias(X0, Y0, X1, Y1);
      const std::int64_t d0 = -(Y2 - Y1) * step, d1 = -(Y0 - Y2) * step, d2 = -(Y1 - Y0) * step;
      float invArea = 0.0f; // only once a sample is covered: many small triangles cover none
      bool visible = false;
      for (int y = y0; y <= y1; ++y)
      {
        const std::int64_t py = y * step + half, px0 = x0 * step + half; // pixel centres
        // Edge functions at the row's first sample, then stepped by one pixel.
        std::int64_t e0 = detail::edge(X1, Y1, X2, Y2, px0, py) + b0;
        std::int64_t e1 = detail::edge(X2, Y2, X0, Y0, px0, py) + b1;
        std::int64_t e2 = detail::edge(X0, Y0, X1, Y1, px0, py) + b2;
        const std::size_t row = static_cast<std::size_t>(y - ty0) * TileSize - tx0;
        for (int x = x0; x <= x1; ++x, e0 += d0, e1 += d1, e2 += d2)
        {
          if ((e0 | e1 | e2) < 0)
          {
            continue; // outside (or on an edge the fill rule gives to the neighbour)
          }
          if (options.CountHits)
          {
            ++fb.Hits[static_cast<std::size_t>(y) * fb.Width + x];
          }
          if (invArea == 0.0f)
          {
            invArea = 1.0f / static_cast<float>(detail::edge(X0, Y0, X1, Y1, X2, Y2)); // > 0
          }
          // Screen-space barycentrics (bias removed), then depth, affine in screen space.
          const float l0 = static_cast<float>(e0 - b0) * invArea;
          const float l1 = static_cast<float>(e1 - b1) * invArea;
          const float l2 = 1.0f - l0 - l1;
          const float z = l0 * Z[0] + l1 * Z[1] + l2 * Z[2];
          const std::size_t i = row + x;
          if (z < 0.0f || z > 1.0f || (options.DepthTest && z > tb.Depth[i]))
          {
            continue; // beyond the far plane, or hidden (LEQUAL passes ties)
          }
          tb.Depth[i] = z;
          tb.Ref[i] = ref;
          tb.L0[i] = l0;
          tb.L1[i] = l1;
          visible = true;
          ++count;
        }
      }
      if (visible)
      {
        tb.MinX = std::min(tb.MinX, x0);
        tb.MinY = std::min(tb.MinY, y0);
        tb.MaxX = std::max(tb.MaxX, x1);
        tb.MaxY = std::max(tb.MaxY, y1);
      }
    }
  }
  return count;
}

} // namespace raster
} // namespace phong
