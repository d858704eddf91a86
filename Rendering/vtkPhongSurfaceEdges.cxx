// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSurfaceEdges.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{
namespace pass
{
void SurfaceEdges::Widen(std::vector<glm::vec4>& clip, const std::vector<std::int32_t>& faceOf,
  int width, int height, double lineWidth, const glm::vec3& color)
{
  this->W = static_cast<float>(width);
  this->H = static_cast<float>(height);
  this->Width = static_cast<float>(std::max(lineWidth, 1.1)); // VTK's floor
  this->Color = color;
  this->Clip = clip.data();
  const std::size_t nt = faceOf.size();
  this->Equations.resize(3 * nt);
  const glm::vec2 dims(this->W, this->H);
  const float w = this->Width;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nt, 4096),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t t = r.begin(); t != r.end(); ++t)
      {
        glm::vec4* c = &clip[3 * t];
        glm::vec4* eq = &this->Equations[3 * t];
        glm::vec2 pos[4];
        bool front = true;
        for (int k = 0; k < 3; ++k)
        {
          front = front && c[k].w > 0.f && std::isfinite(c[k].w);
          pos[k] = (glm::vec2(c[k]) / c[k].w * 0.5f + 0.5f) * dims;
        }
        pos[3] = pos[0];
        const glm::vec2 a = pos[1] - pos[0], b = pos[2] - pos[0];
        const float cross = a.x * b.y - a.y * b.x;
        if (!front || !(cross != 0.f) || !std::isfinite(cross))
        {
          // Behind the eye or no area: drawn as it is, without edges.
          std::fill(eq, eq + 3, glm::vec4(0.f, 0.f, std::numeric_limits<float>::max(), 0.f));
          continue;
        }
        const float ccw = cross > 0.f ? 1.f : -1.f;
        // VTK's fan: the first triangle of a face owns its edge 0, the last its edge 2.
        const bool first = t == 0 || faceOf[t - 1] != faceOf[t];
        const bool last = t + 1 == nt || faceOf[t + 1] != faceOf[t];
        const bool diagonal[3] = { !first, false, !last };
        for (int i = 0; i < 3; ++i)
        {
          glm::vec2 n = glm::normalize(pos[i + 1] - pos[i]);
          n = ccw * glm::vec2(-n.y, n.x);
          eq[i] = glm::vec4(n.x, n.y, diagonal[i] ? w : 0.f, -glm::dot(pos[i], n));
        }
        const glm::vec2 offsets[3] = {
          -0.5f * glm::normalize(glm::vec2(eq[2]) + glm::vec2(eq[0])) * w / dims,
          -0.5f * glm::normalize(glm::vec2(eq[0]) + glm::vec2(eq[1])) * w / dims,
          -0.5f * glm::normalize(glm::vec2(eq[1]) + glm::vec2(eq[2])) * w / dims,
        };
        for (int k = 0; k < 3; ++k)
        {
          c[k].x += offsets[k].x * c[k].w;
          c[k].y += offsets[k].y * c[k].w;
        }
      }
    });
}

float SurfaceEdges::Mix(const raster::Fragment& f) const
{
  const glm::vec4 c = f.Weight[0] * this->Clip[f.Index[0]] + f.Weight[1] * this->Clip[f.Index[1]] +
    f.Weight[2] * this->Clip[f.Index[2]];
  if (!(c.w > 0.f))
  {
    return 0.f;
  }
  const float x = (c.x / c.w * 0.5f + 0.5f) * this->W, y = (c.y / c.w * 0.5f + 0.5f) * this->H;
  const glm::vec4* eq = &this->Equations[3 * static_cast<std::size_t>(f.Face)];
  float nearest = std::numeric_limits<float>::max();
  for (int i = 0; i < 3; ++i)
  {
    const float d = eq[i].x * x + eq[i].y * y + eq[i].w;
    if (!(d < -0.5f && eq[i].z > 0.f)) // (beyond a diagonal VTK discards: not emulated)
    {
      nearest = std::min(nearest, d + eq[i].z);
    }
  }
  return std::clamp(0.5f + 0.5f * this->Width - nearest, 0.f, 1.f);
}
} // namespace pass
} // namespace phong
