// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongTranslucency.h"

#include "PhongLighting.h" // phong::toByte

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong
{
namespace pass
{
namespace
{
/// Undoes what the last layer drew in `s`: the opaque depth, no colour (NaN).
void Restore(raster::Framebuffer& s, const raster::Framebuffer& opaque)
{
  for (int y = std::max(s.MinY, 0); y <= s.MaxY; ++y)
  {
    const std::size_t row = static_cast<std::size_t>(y) * s.Width;
    const int x0 = std::max(s.MinX, 0), n = s.MaxX - x0 + 1;
    std::copy_n(&opaque.Depth[row + x0], n, &s.Depth[row + x0]);
    std::fill_n(&s.Color[3 * (row + x0)], 3 * n, std::numeric_limits<float>::quiet_NaN());
  }
  s.MinX = s.MinY = 0;
  s.MaxX = s.MaxY = -1;
}

void Start(raster::Framebuffer& s, const raster::Framebuffer& opaque)
{
  s.resize(opaque.Width, opaque.Height);
  std::copy(opaque.Depth.begin(), opaque.Depth.end(), s.Depth.begin());
  std::fill(s.Color.begin(), s.Color.end(), std::numeric_limits<float>::quiet_NaN());
  s.MinX = s.MinY = 0;
  s.MaxX = s.MaxY = -1;
}
} // namespace

int TranslucentLayers::DrawAll(raster::Framebuffer& fb, const std::vector<Item>& items, bool sorted,
  int maxLayers, const Draw& draw)
{
  fb.finishClear(); // the opaque image and depth, complete
  this->Begin(fb, sorted);
  this->CappedItems.clear();
  int layers = 0;
  if (sorted)
  {
    this->BeginDraw();
    for (; layers < maxLayers; ++layers)
    {
      raster::Framebuffer& colour = this->Layer();
      for (std::size_t k = 0; k < items.size(); ++k)
      {
        draw(k, colour, this->Peel(), false, 1.f);
      }
      raster::Framebuffer& alpha = this->AlphaLayer(); // the same winners, their opacities
      for (std::size_t k = 0; k < items.size(); ++k)
      {
        draw(k, alpha, this->Peel(), true, items[k].Opacity);
      }
      if (!this->Accumulate(1.f, true))
      {
        break;
      }
    }
    for (std::size_t k = 0; layers == maxLayers && k < items.size(); ++k)
    {
      this->CappedItems.push_back(k);
    }
  }
  for (std::size_t k = 0; !sorted && k < items.size(); ++k)
  {
    this->BeginDraw();
    const float opacity = std::max(items[k].Opacity, 0.f);
    int layer = 0;
    for (; layer < maxLayers; ++layer, ++layers)
    {
      draw(k, this->Layer(), this->Peel(), false, 1.f);
      if (items[k].PerFragment)
      {
        draw(k, this->AlphaLayer(), this->Peel(), true, 1.f);
      }
      if (!this->Accumulate(opacity, items[k].PerFragment))
      {
        break;
      }
    }
    if (layer == maxLayers)
    {
      this->CappedItems.push_back(k);
    }
  }
  this->Composite(fb);
  return layers;
}

void TranslucentLayers::Begin(const raster::Framebuffer& opaque, bool sorted)
{
  this->Opaque = &opaque;
  this->Sorted = sorted;
  const std::size_t n = static_cast<std::size_t>(opaque.Width) * opaque.Height;
  // The scratch starts as "no fragment" everywhere; each layer then restores only what the
  // previous one touched (Layer()), not the whole framebuffer. The alpha scratch on first use.
  Start(this->Scratch, opaque);
  this->AlphaStarted = false;
  this->Sum.assign(3 * n, 0.f);
  this->Alpha.assign(n, 0.f);
  this->Transmit.assign(n, 1.f);
  this->PeelDepth.resize(n);
  this->MinX = this->MinY = 0;
  this->MaxX = this->MaxY = -1;
}

void TranslucentLayers::BeginDraw()
{
  std::fill(this->PeelDepth.begin(), this->PeelDepth.end(), -1.f);
}

raster::Framebuffer& TranslucentLayers::AlphaLayer()
{
  if (!this->AlphaStarted)
  {
    Start(this->AlphaScratch, *this->Opaque);
    this->AlphaStarted = true;
  }
  Restore(this->AlphaScratch, *this->Opaque);
  return this->AlphaScratch;
}

raster::Framebuffer& TranslucentLayers::Layer()
{
  Restore(this->Scratch, *this->Opaque);
  return this->Scratch;
}

bool TranslucentLayers::Accumulate(float opacity, bool perFragment)
{
  const raster::Framebuffer& s = this->Scratch;
  bool any = false;
  for (int y = std::max(s.MinY, 0); y <= s.MaxY; ++y)
  {
    for (int x = std::max(s.MinX, 0); x <= s.MaxX; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * s.Width + x;
      if (std::isnan(s.Color[3 * i]))
      {
        continue; // no fragment of this layer here
      }
      // (The alpha layer drew the same fragments: the same geometry, depth and peel.)
      const float a = perFragment ? this->AlphaScratch.Color[3 * i] : 1.f;
      const float alpha = opacity * (std::isnan(a) ? 1.f : std::clamp(a, 0.f, 1.f));
      // Order-independent: Σαc, Σα, Π(1 − α). Sorted (front to back): Σ T·α·c, Π(1 − α).
      const float weight = this->Sorted ? this->Transmit[i] * alpha : alpha;
      for (int k = 0; k < 3; ++k)
      {
        this->Sum[3 * i + k] += weight * s.Color[3 * i + k];
      }
      this->Alpha[i] += alpha;
      this->Transmit[i] *= 1.f - alpha;
      this->PeelDepth[i] = s.Depth[i];
      any = true;
    }
  }
  if (any)
  {
    const bool first = this->MinX > this->MaxX;
    this->MinX = first ? s.MinX : std::min(this->MinX, s.MinX);
    this->MinY = first ? s.MinY : std::min(this->MinY, s.MinY);
    this->MaxX = first ? s.MaxX : std::max(this->MaxX, s.MaxX);
    this->MaxY = first ? s.MaxY : std::max(this->MaxY, s.MaxY);
  }
  return any;
}

void TranslucentLayers::Composite(raster::Framebuffer& fb) const
{
  for (int y = std::max(this->MinY, 0); y <= this->MaxY; ++y)
  {
    for (int x = std::max(this->MinX, 0); x <= this->MaxX; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * fb.Width + x;
      if (this->Alpha[i] == 0.f)
      {
        continue;
      }
      const float t = this->Transmit[i], norm = 1.f / std::max(this->Alpha[i], 0.01f);
      for (int k = 0; k < 3; ++k)
      {
        // The opaque colour as the 8-bit framebuffer the final blend reads holds it.
        const float dst = fb.Bytes.empty() ? std::clamp(fb.Color[3 * i + k], 0.f, 1.f)
                                           : fb.Bytes[4 * i + k] / 255.f;
        const float c = this->Sorted ? this->Sum[3 * i + k] + dst * t
                                     : this->Sum[3 * i + k] * norm * (1.f - t) + dst * t;
        fb.Color[3 * i + k] = c;
        if (!fb.Bytes.empty())
        {
          fb.Bytes[4 * i + k] = phong::toByte(c);
        }
      }
      if (!fb.Bytes.empty())
      {
        // Coverage as a framebuffer's alpha blend keeps it, 1 − (1 − a)·t: opaque where a
        // surface lies beneath, 1 − t over the background (0 there: nothing drawn yet). IceT's
        // ordered (blend) compositing needs it so: each rank's translucent pixels are
        // premultiplied over its black background, with their own coverage.
        const float below = fb.Bytes[4 * i + 3] / 255.f;
        fb.Bytes[4 * i + 3] = phong::toByte(1.f - (1.f - below) * t);
      }
    }
  }
  if (this->MinX <= this->MaxX) // the touched rectangle grows by the translucent pixels
  {
    const bool empty = fb.MinX > fb.MaxX;
    fb.MinX = empty ? this->MinX : std::min(fb.MinX, this->MinX);
    fb.MinY = empty ? this->MinY : std::min(fb.MinY, this->MinY);
    fb.MaxX = empty ? this->MaxX : std::max(fb.MaxX, this->MaxX);
    fb.MaxY = empty ? this->MaxY : std::max(fb.MaxY, this->MaxY);
  }
}

} // namespace pass
} // namespace phong
