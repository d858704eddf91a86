// SPDX-License-Identifier: BSD-3-Clause
// Framebuffer: its planes, and the lazy clear that the draw's tiles carry out (Rasterizer.h).
#include "Rasterizer.h"

#include "PhongLighting.h" // for phong::toByte

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>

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
  // Outside the last touched rectangle (and a clear still pending) the buffers still hold this
  // background: only that needs clearing when nothing else changed.
  const bool partial = this->Cleared && background == this->Background;
  if (!partial)
  {
    this->PendingX0 = this->PendingY0 = 0;
    this->PendingX1 = this->Width - 1;
    this->PendingY1 = this->Height - 1;
  }
  else if (this->MinX <= this->MaxX)
  {
    const bool pending = this->clearIsPending();
    this->PendingX0 = pending ? std::min(this->PendingX0, this->MinX) : this->MinX;
    this->PendingY0 = pending ? std::min(this->PendingY0, this->MinY) : this->MinY;
    this->PendingX1 = pending ? std::max(this->PendingX1, this->MaxX) : this->MaxX;
    this->PendingY1 = pending ? std::max(this->PendingY1, this->MaxY) : this->MaxY;
  }
  this->MinX = this->MinY = 0;
  this->MaxX = this->MaxY = -1;
  this->Background = background;
  this->Cleared = true;
  std::fill(this->Hits.begin(), this->Hits.end(), std::uint16_t(0)); // tests only: at once
}

void Framebuffer::finishClear()
{
  if (!this->clearIsPending())
  {
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(this->PendingY0, this->PendingY1 + 1, 16),
    [&](const tbb::blocked_range<int>& rows)
    { this->clearPart(0, rows.begin(), this->Width - 1, rows.end() - 1); });
  this->clearCompleted();
}

void Framebuffer::clearPart(int x0, int y0, int x1, int y1)
{
  x0 = std::max(x0, this->PendingX0);
  y0 = std::max(y0, this->PendingY0);
  x1 = std::min(x1, this->PendingX1);
  y1 = std::min(y1, this->PendingY1);
  if (x0 > x1 || y0 > y1)
  {
    return;
  }
  const glm::vec3 bg = this->Background;
  // Alpha 0 marks "no fragment here": the pass's quad keeps whatever the window was cleared to
  // there (a gradient, a transparent background, IceT's empty pixels); drawn pixels get 255.
  const std::uint8_t bytes[4] = { phong::toByte(bg.x), phong::toByte(bg.y), phong::toByte(bg.z),
    0 };
  std::uint32_t word; // the four bytes as one word, so a row fills with word stores
  std::memcpy(&word, bytes, sizeof(word));
  const std::size_t n = static_cast<std::size_t>(x1 - x0 + 1);
  for (int y = y0; y <= y1; ++y)
  {
    // Plane by plane, a run per row: loops the compiler turns into wide stores.
    const std::size_t b = static_cast<std::size_t>(y) * this->Width + x0;
    float* color = &this->Color[3 * b];
    for (std::size_t i = 0; i < n; ++i)
    {
      color[3 * i] = bg.x;
      color[3 * i + 1] = bg.y;
      color[3 * i + 2] = bg.z;
    }
    std::fill_n(&this->Depth[b], n, 1.0f);
    if (!this->Face.empty())
    {
      std::fill_n(&this->Face[b], n, -1);
    }
    if (!this->Bytes.empty())
    {
      std::uint8_t* out = &this->Bytes[4 * b];
      for (std::size_t i = 0; i < n; ++i)
      {
        std::memcpy(out + 4 * i, &word, sizeof(word));
      }
    }
  }
}

} // namespace raster
} // namespace phong
