// SPDX-License-Identifier: BSD-3-Clause
/**
 * \file vtkPhongTranslucency.h
 * \brief Translucent draws of the software pass, composited as VTK 9.2 composites them by
 *        default (vtkOrderIndependentTranslucentPass; the renderer's UseDepthPeeling off).
 *
 * Private to PhongShading::Rendering (not installed). VTK draws translucent geometry after
 * the opaque, depth-tested against it without writing depth, and sums every fragment i in
 * front of the opaque surface, whatever its order (RGBA16F and R16F targets):
 *   C = Σ αᵢ·cᵢ / max(Σ αᵢ, 0.01),  T = Π (1 − αᵢ),  pixel = C·(1 − T) + opaque·T,
 * where cᵢ is the fragment's colour (unclamped), αᵢ its opacity and `opaque` the opaque image
 * as the 8-bit framebuffer holds it. The rasteriser keeps one fragment per pixel, so each
 * translucent draw is peeled: drawn once per depth layer into a scratch framebuffer, each
 * layer the nearest fragments behind the previous one (Options::PeelDepth), until a layer is
 * empty. Coincident fragments of one draw (equal depth) count once. Colours with alpha below 1
 * (a lookup table's opacity) give each fragment its own αᵢ: the same layer is drawn a second
 * time with a shader that writes the fragment's colour opacity (AlphaLayer()).
 */
#ifndef vtkPhongTranslucency_h
#define vtkPhongTranslucency_h

#include "Rasterizer.h"

#include <functional>
#include <vector>

namespace phong
{
namespace pass
{
class TranslucentLayers
{
public:
  /// Draws item k into `target` with the peel depth `peel`: its colours, or with `alphaPass`
  /// its fragments' opacities (the colours' alpha times `opacity`) in every channel.
  using Draw = std::function<void(
    std::size_t k, raster::Framebuffer& target, const float* peel, bool alphaPass, float opacity)>;
  struct Item
  {
    float Opacity = 1.f;
    bool PerFragment = false; ///< colours with alpha below 1
  };
  /// A frame's translucent items over `fb`, then blended into it. Order-independent (VTK's
  /// default): each item peeled layer by layer into the sums. Sorted (the renderer's depth
  /// peeling, vtkDualDepthPeelingPass): every item drawn per layer, the nearest fragment behind
  /// the last layer winning, each fragment blended front to back: C += T·α·c, T ·= 1 − α,
  /// pixel = C + T·opaque (exact; VTK's is exact up to twice MaximumNumberOfPeels layers).
  /// Returns the layers drawn; at most maxLayers per item (order-independent) or in all.
  int DrawAll(raster::Framebuffer& fb, const std::vector<Item>& items, bool sorted, int maxLayers,
    const Draw& draw);
  /// The items the last DrawAll() stopped peeling at maxLayers with fragments left (sorted:
  /// all of them).
  const std::vector<std::size_t>& Capped() const { return this->CappedItems; }

private:
  // The steps DrawAll() takes.
  /// Starts a frame's translucent draws over `opaque` (sizes and clears the sums).
  void Begin(const raster::Framebuffer& opaque, bool sorted);
  /// Starts peeling one draw: nothing is peeled yet.
  void BeginDraw();
  /// The scratch framebuffer for the next layer: the opaque depth, no colour.
  raster::Framebuffer& Layer();
  /// Options::PeelDepth for the next layer.
  const float* Peel() const { return this->PeelDepth.data(); }
  /// For translucent colours: the scratch framebuffer the same layer's opacities are drawn
  /// into (their value in every channel), with the same depth and peel.
  raster::Framebuffer& AlphaLayer();
  /// Adds the layer just drawn with opacity `alpha` (times the alpha layer's, per pixel, when
  /// `perFragment`) and peels it; false when it was empty.
  bool Accumulate(float alpha, bool perFragment);
  /// Blends the sums over `fb` (Color and Bytes); its depth is left as it is.
  void Composite(raster::Framebuffer& fb) const;

  const raster::Framebuffer* Opaque = nullptr;
  raster::Framebuffer Scratch, AlphaScratch;
  bool AlphaStarted = false, Sorted = false;
  std::vector<std::size_t> CappedItems;
  std::vector<float> Sum, Alpha, Transmit, PeelDepth; ///< Σαc (3 per pixel), Σα, Π(1−α)
  int MinX = 0, MinY = 0, MaxX = -1, MaxY = -1;       ///< pixels with a fragment
};

} // namespace pass
} // namespace phong

#endif
