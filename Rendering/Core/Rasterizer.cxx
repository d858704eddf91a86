#include "Rasterizer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace phong
{
namespace raster
{

void Framebuffer::resize(int width, int height, bool countHits)
{
  this->Width = width;
  this->Height = height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  this->Color.resize(3 * n);
  this->Depth.resize(n);
  this->Face.resize(n);
  this->Hits.assign(countHits ? n : 0, 0);
}

void Framebuffer::clear(const glm::vec3& background)
{
  for (std::size_t i = 0; i < this->Depth.size(); ++i)
  {
    this->Color[3 * i] = background.x;
    this->Color[3 * i + 1] = background.y;
    this->Color[3 * i + 2] = background.z;
  }
  std::fill(this->Depth.begin(), this->Depth.end(), 1.0f);
  std::fill(this->Face.begin(), this->Face.end(), -1);
  std::fill(this->Hits.begin(), this->Hits.end(), 0);
}

namespace
{
/// Outcode against the view frustum (OpenGL clip space): a bit per plane the vertex is outside.
int outcode(const glm::vec4& c)
{
  return (c.x < -c.w) | (c.x > c.w) << 1 | (c.y < -c.w) << 2 | (c.y > c.w) << 3 | (c.z < -c.w) << 4 |
    (c.z > c.w) << 5;
}

/// Sutherland–Hodgman against one plane, `distance` ≥ 0 inside; varyings interpolate linearly.
template <typename Distance>
void clipPolygon(std::vector<ClipVertex>& poly, std::vector<ClipVertex>& scratch, Distance distance)
{
  scratch.clear();
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const ClipVertex& a = poly[i];
    const ClipVertex& b = poly[(i + 1) % poly.size()];
    const float da = distance(a.Clip), db = distance(b.Clip);
    if (da >= 0)
    {
      scratch.push_back(a);
    }
    if ((da >= 0) != (db >= 0))
    {
      const float t = da / (da - db);
      scratch.push_back({ a.Clip + t * (b.Clip - a.Clip), lerp(a.V, b.V, t) });
    }
  }
  poly.swap(scratch);
}
} // namespace

void Rasterizer::setup(const Framebuffer& fb, const std::vector<ClipVertex>& vertices,
  const std::vector<Triangle>& triangles, const Options& options)
{
  this->TilesX = (fb.Width + TileSize - 1) / TileSize;
  this->TilesY = (fb.Height + TileSize - 1) / TileSize;
  const std::size_t nTiles = static_cast<std::size_t>(this->TilesX) * this->TilesY;
  const std::size_t n = triangles.size();
  // The chunking depends on the triangle count only, never on the number of threads.
  const std::size_t nChunks = std::min<std::size_t>(64, n / 8192 + 1);
  this->Chunks.resize(nChunks);
  const std::uint32_t nVertices = static_cast<std::uint32_t>(vertices.size());
  const float W = static_cast<float>(fb.Width), H = static_cast<float>(fb.Height);
  const float gx = 1.0f + 2.0f * GuardBandPixels / W, gy = 1.0f + 2.0f * GuardBandPixels / H;
  const std::int64_t step = std::int64_t(1) << SubPixelBits, half = step / 2;

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nChunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<ClipVertex> poly, scratch;
    for (std::size_t c = r.begin(); c != r.end(); ++c)
    {
      Chunk& chunk = this->Chunks[c];
      chunk.Triangles.clear();
      chunk.Extra.clear();
      chunk.Clipped = 0;
      chunk.Bins.resize(nTiles);
      for (auto& bin : chunk.Bins)
      {
        bin.clear();
      }
      auto vertex = [&](std::uint32_t i) -> const ClipVertex& {
        return i < nVertices ? vertices[i] : chunk.Extra[i - nVertices];
      };
      // Window coordinates, facing, culling, bounding box and binning of one triangle.
      auto emit = [&](std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, std::int32_t face) {
        Setup s;
        const std::uint32_t idx[3] = { i0, i1, i2 };
        for (int k = 0; k < 3; ++k)
        {
          const glm::vec4& clip = vertex(idx[k]).Clip;
          const float invW = 1.0f / clip.w;
          const float sx = (clip.x * invW * 0.5f + 0.5f) * W; // NDC → window
          const float sy = (clip.y * invW * 0.5f + 0.5f) * H;
          s.X[k] = static_cast<std::int32_t>(std::lround(sx * step)); // snap: 8 sub-pixel bits
          s.Y[k] = static_cast<std::int32_t>(std::lround(sy * step));
          s.Z[k] = clip.z * invW * 0.5f + 0.5f;
          s.InvW[k] = invW;
          s.Index[k] = idx[k];
        }
        const std::int64_t area = detail::edge(s.X[0], s.Y[0], s.X[1], s.Y[1], s.X[2], s.Y[2]);
        if (area == 0)
        {
          return; // degenerate on screen: covers no sample
        }
        s.Front = area > 0;
        if (!s.Front)
        {
          if (options.CullBackFaces)
          {
            return;
          }
          std::swap(s.X[1], s.X[2]); // make it counter-clockwise for the edge functions
          std::swap(s.Y[1], s.Y[2]);
          std::swap(s.Z[1], s.Z[2]);
          std::swap(s.InvW[1], s.InvW[2]);
          std::swap(s.Index[1], s.Index[2]);
        }
        s.Face = face;
        // Pixels whose centre can be inside: ceil((min − ½)/1) … floor((max − ½)/1).
        const std::int64_t minX = std::min({ s.X[0], s.X[1], s.X[2] }), maxX = std::max({ s.X[0], s.X[1], s.X[2] });
        const std::int64_t minY = std::min({ s.Y[0], s.Y[1], s.Y[2] }), maxY = std::max({ s.Y[0], s.Y[1], s.Y[2] });
        auto ceilDiv = [&](std::int64_t a) { return a >= 0 ? (a + step - 1) / step : -((-a) / step); };
        auto floorDiv = [&](std::int64_t a) { return a >= 0 ? a / step : -((-a + step - 1) / step); };
        s.MinX = static_cast<std::int32_t>(std::max<std::int64_t>(0, ceilDiv(minX - half)));
        s.MaxX = static_cast<std::int32_t>(std::min<std::int64_t>(fb.Width - 1, floorDiv(maxX - half)));
        s.MinY = static_cast<std::int32_t>(std::max<std::int64_t>(0, ceilDiv(minY - half)));
        s.MaxY = static_cast<std::int32_t>(std::min<std::int64_t>(fb.Height - 1, floorDiv(maxY - half)));
        if (s.MinX > s.MaxX || s.MinY > s.MaxY)
        {
          return;
        }
        const std::uint32_t id = static_cast<std::uint32_t>(chunk.Triangles.size());
        chunk.Triangles.push_back(s);
        for (int ty = s.MinY / TileSize; ty <= s.MaxY / TileSize; ++ty)
        {
          for (int tx = s.MinX / TileSize; tx <= s.MaxX / TileSize; ++tx)
          {
            chunk.Bins[static_cast<std::size_t>(ty) * this->TilesX + tx].push_back(id);
          }
        }
      };

      const std::size_t begin = n * c / nChunks, end = n * (c + 1) / nChunks;
      for (std::size_t t = begin; t < end; ++t)
      {
        const Triangle& tri = triangles[t];
        const glm::vec4& a = vertices[tri.Index[0]].Clip;
        const glm::vec4& b = vertices[tri.Index[1]].Clip;
        const glm::vec4& d = vertices[tri.Index[2]].Clip;
        if (outcode(a) & outcode(b) & outcode(d))
        {
          continue; // entirely outside one frustum plane
        }
        auto inside = [&](const glm::vec4& p) {
          return p.z >= -p.w && std::fabs(p.x) <= gx * p.w && std::fabs(p.y) <= gy * p.w;
        };
        if (inside(a) && inside(b) && inside(d))
        {
          emit(tri.Index[0], tri.Index[1], tri.Index[2], tri.Face);
          continue;
        }
        // Crosses the near plane (or leaves the guard band): clip in homogeneous space,
        // where varyings are linear, then fan-triangulate.
        ++chunk.Clipped;
        poly.assign({ vertices[tri.Index[0]], vertices[tri.Index[1]], vertices[tri.Index[2]] });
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
        chunk.Extra.insert(chunk.Extra.end(), poly.begin(), poly.end());
        for (std::uint32_t k = 1; k + 1 < poly.size(); ++k)
        {
          emit(first, first + k, first + k + 1, tri.Face);
        }
      }
    }
  });
}

} // namespace raster
} // namespace phong
