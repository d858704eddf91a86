// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSoftwarePhongPass
 * @brief   Renders the renderer's scene on the CPU with flat, Gouraud or per-pixel Phong shading.
 *
 * Install with renderer->SetPass(pass). The same vtkRenderer / vtkActor / vtkProperty /
 * vtkLight / vtkCamera scene then renders with our rasteriser instead of VTK's OpenGL lighting,
 * into the same window, so the two images can be compared (see vtkPhongSoftwareRenderer for
 * what is drawn and how). Structured like vtkOSPRayPass: a vtkCameraPass delegating to a
 * sequence {vtkLightsPass, the CPU render, vtkOverlayPass}; the CPU result is uploaded as a
 * colour texture (8-bit, rounded as a framebuffer would) and a depth texture and drawn with a
 * full-screen quad writing gl_FragDepth, so vtkWindowToImageFilter, vtkRegressionTestImage and
 * 2D overlays (text, scalar bars) work as usual.
 *
 * Framebuffer contract: expects the framebuffer bound and the viewport cleared to the
 * renderer's background and depth 1 by vtkCameraPass; writes colour and depth only where its
 * fragments are (inside the rectangle its triangles touched; pixels no fragment reached are
 * discarded, so the window keeps what it was cleared to: a gradient, a transparent background,
 * the layers below), with depth test GL_ALWAYS on layer 0 and GL_LEQUAL on higher layers, depth
 * writes on and blending off; drawn pixels are opaque, translucent ones over the background
 * carry their coverage as alpha. Then VTK's own opaque, translucent and volumetric passes draw
 * the props the pass does not rasterise into the same frame, the renderer's FXAA runs between
 * the surfaces and the volumes, and the overlay pass draws the 2D props. Restores depth-test,
 * depth-mask, blend, viewport and scissor state. With a hardware selector set, the pass renders
 * VTK's own geometry instead (the selection ids).
 * Deterministic: the same scene gives bit-identical images for any thread count and any GPU.
 *
 * After a render, GetHDRImage() (float RGB, unclamped) and GetDepthImage() (window depth) give
 * the CPU result as vtkImageData.
 *
 * Faces that touch a non-finite (NaN, Inf) point are skipped and the rest of the actor drawn,
 * as VTK does; one warning gives the count (again only when the count changes).
 *
 * Distributed lights: a light with a sphere or rectangle shape (vtkPhongLightShape) is drawn as
 * that shape, per pixel, per vertex and per face (docs/distributed-lights.md), by this pass
 * only: VTK's own OpenGL lighting, and the props VTK's passes draw into the pass's frame, see it
 * as a point light. Where LightShapeBound.h bounds |shape − point light| within
 * AdaptiveTolerance (shared among the shaped lights) over a 64-triangle block, or at a vertex or
 * face, the shape is evaluated as its point light; elsewhere exactly. ADAPTIVE interpolates no
 * triangle a shaped light reaches (its bound does not cover shapes): those are per pixel. A shape
 * that cannot be used (on a directional light, radius ≤ 0, parallel axes) gives an error and
 * its light is drawn as VTK draws it; a shaped light's attenuation and cone, not used, a warning
 * (each again only when what it says changes).
 *
 * @sa vtkPhongSoftwareRenderer vtkOSPRayPass vtkRenderPass
 */
#ifndef vtkSoftwarePhongPass_h
#define vtkSoftwarePhongPass_h

#include "phongshadingRenderingModule.h" // for export macro
#include "vtkRenderPass.h"

#include <memory> // for std::unique_ptr
#include <string> // for GetLastStatistics

class vtkImageData;

class PHONGSHADINGRENDERING_EXPORT vtkSoftwarePhongPass : public vtkRenderPass
{
public:
  static vtkSoftwarePhongPass* New();
  vtkTypeMacro(vtkSoftwarePhongPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ShadingOverrides
  {
    FROM_PROPERTY = -1,
    FLAT = 0,
    GOURAUD = 1,
    PHONG = 2,
    ADAPTIVE = 3
  };

  ///@{
  /// Evaluate VTK 9.2's OpenGL2 lighting equation (pixel-comparable with VTK) instead of the
  /// textbook one, and shade as VTK's OpenGL2 does: properties whose Interpolation is Gouraud
  /// (vtkProperty's default) are lit per pixel, like Phong. Off, Gouraud properties get true
  /// per-vertex Gouraud. The default value is On.
  vtkSetMacro(VTKCompatible, vtkTypeBool);
  vtkGetMacro(VTKCompatible, vtkTypeBool);
  vtkBooleanMacro(VTKCompatible, vtkTypeBool);
  ///@}

  ///@{
  /// Drop back-facing triangles. The default value is Off.
  vtkSetMacro(CullBackFaces, vtkTypeBool);
  vtkGetMacro(CullBackFaces, vtkTypeBool);
  vtkBooleanMacro(CullBackFaces, vtkTypeBool);
  ///@}

  ///@{
  /// Skip the back faces of closed, outward-facing surfaces that lie wholly beyond the near
  /// plane: their own front faces hide them, so the image is the same (up to depth ties on
  /// silhouette pixels) at about half the triangle work. The default value is On.
  vtkSetMacro(SkipHiddenBackFaces, vtkTypeBool);
  vtkGetMacro(SkipHiddenBackFaces, vtkTypeBool);
  vtkBooleanMacro(SkipHiddenBackFaces, vtkTypeBool);
  ///@}

  ///@{
  /// Per-pixel lighting (PHONG): leave out of each block of 64 triangles the lights that
  /// provably add nothing to any of its fragments (a spot cone that misses it, normals that all
  /// face away from the light, a black light); the image is the same, bit for bit. Off is for
  /// measuring what it saves. The default value is On.
  vtkSetMacro(CullLights, vtkTypeBool);
  vtkGetMacro(CullLights, vtkTypeBool);
  vtkBooleanMacro(CullLights, vtkTypeBool);
  ///@}

  ///@{
  /// Whether the rasteriser runs eight-lane AVX2 code (projection, triangle set-up, coverage
  /// of tiny triangles) rather than four-lane SSE2: chosen at run time, on where the processor
  /// has AVX2, for every pass in the process. The image is the same bit for bit either way;
  /// SetAllowAVX2(false) (or the environment variable PHONG_NO_AVX2) is for measuring it.
  static bool GetUsesAVX2();
  static void SetAllowAVX2(bool allow);
  ///@}

  ///@{
  /// Force one shading method for every actor (GOURAUD: true per-vertex Gouraud, whatever
  /// VTKCompatible says), or FROM_PROPERTY to use each property's Interpolation (with
  /// VTKCompatible, Gouraud is per pixel, as in VTK). ADAPTIVE (3): each face is drawn with
  /// Gouraud's interpolated vertex colours where a conservative, derived bound guarantees
  /// |Gouraud − Phong| ≤ AdaptiveTolerance at every point of it (for whichever equation
  /// VTKCompatible selects); a triangle it rejects is split into parts decided alike (their
  /// corners lit by the per-pixel function, then interpolated), the rest per pixel: see
  /// docs/adaptive-shading.md. Actors with scalar colours are drawn per pixel. The default
  /// value is FROM_PROPERTY.
  vtkSetClampMacro(ShadingOverride, int, FROM_PROPERTY, ADAPTIVE);
  vtkGetMacro(ShadingOverride, int);
  ///@}

  ///@{
  /// ADAPTIVE's tolerance on |Gouraud − Phong| per channel, in the unclamped intensity's units
  /// (the HDR image's). ≤ 0 draws every face per pixel: the image is PHONG's, bit for bit.
  /// Also the shaped lights' leave-out: their point approximation is taken where it is within
  /// this of the exact shape (shared among them); ≤ 0: always exact. The default value is 0.5/255.
  vtkSetMacro(AdaptiveTolerance, double);
  vtkGetMacro(AdaptiveTolerance, double);
  ///@}

  ///@{
  /// ADAPTIVE's parts: a triangle the bound rejects is split while each part covers at least
  /// this many pixels; ≤ 0 decides whole triangles only. The default value is 32.
  vtkSetMacro(AdaptiveMinPartPixels, double);
  vtkGetMacro(AdaptiveMinPartPixels, double);
  ///@}

  ///@{
  /// ADAPTIVE decides an actor only where a sample predicts that interpolating saves at least
  /// this many times the decision's work (docs/adaptive-shading.md, "Cost"); else it is drawn
  /// per pixel. 0 decides wherever the sample finds enough to interpolate. The default value
  /// is 1.5.
  vtkSetMacro(AdaptiveMinSavingOverCost, double);
  vtkGetMacro(AdaptiveMinSavingOverCost, double);
  ///@}

  ///@{
  /// ADAPTIVE's choices in the last render: triangles (of drawn blocks) drawn with Gouraud's
  /// colours, per pixel, and split into parts (and the parts interpolated); fragments
  /// interpolated and per pixel; the decision's time in milliseconds (part of LastCPUTime).
  vtkGetMacro(LastNumberOfAdaptiveGouraudTriangles, vtkIdType);
  vtkGetMacro(LastNumberOfAdaptivePhongTriangles, vtkIdType);
  vtkGetMacro(LastNumberOfAdaptiveRefinedTriangles, vtkIdType);
  vtkGetMacro(LastNumberOfAdaptiveInterpolatedParts, vtkIdType);
  vtkGetMacro(LastNumberOfAdaptiveGouraudPixels, vtkIdType);
  vtkGetMacro(LastNumberOfAdaptivePhongPixels, vtkIdType);
  vtkGetMacro(LastAdaptiveDecisionTime, double);
  ///@}

  ///@{
  /// What the pass keeps between frames for the data it drew (per polydata its triangulation,
  /// float points and normals; the surfaces of other datasets; colour facts) lives no longer
  /// than that data: freed at the next frame after the data is destroyed. Beyond that the
  /// entries a frame does not draw are kept only while all entries hold at most this many MiB,
  /// least recently drawn evicted first (what a frame draws is never evicted, so a larger scene
  /// is still drawn and kept whole). The default value is 1024 (MiB).
  vtkSetClampMacro(CacheMemoryLimit, vtkIdType, 0, VTK_ID_MAX / (1 << 20));
  vtkGetMacro(CacheMemoryLimit, vtkIdType);
  ///@}

  ///@{
  /// The caches after the last render: polydata with a mesh cache, the MiB all entries hold,
  /// entries freed because their data was destroyed, entries evicted for CacheMemoryLimit.
  vtkGetMacro(LastNumberOfCachedMeshes, vtkIdType);
  vtkGetMacro(LastCacheMemory, double);
  vtkGetMacro(LastNumberOfCacheEntriesFreed, vtkIdType);
  vtkGetMacro(LastNumberOfCacheEntriesEvicted, vtkIdType);
  ///@}

  /// The last render's unclamped RGB (3 floats per pixel), bottom row first.
  vtkImageData* GetHDRImage();
  /// The last render's window depth (1 float per pixel, 1 = background).
  vtkImageData* GetDepthImage();

  ///@{
  /// Cost of the last render: CPU time (vertex stage + rasterise and shade) and the time to
  /// upload and draw the result, in milliseconds; and how many triangles were drawn.
  /// LastPreparationTime is the part of LastCPUTime spent building per-mesh caches
  /// (triangulation, float copies, normal cones): non-zero only on a render after a mesh changed.
  vtkGetMacro(LastCPUTime, double);
  vtkGetMacro(LastPreparationTime, double);
  vtkGetMacro(LastUploadTime, double);
  vtkGetMacro(LastNumberOfTriangles, vtkIdType);
  ///@}

  ///@{
  /// What the rasteriser does not draw itself — volumes, image slices (vtkImageSlice, ParaView's
  /// slice mapper), point-Gaussian splats, actors whose mapper is neither a polydata nor a
  /// dataset mapper, 3D props that are not actors — VTK's own opaque, translucent and
  /// volumetric passes draw into the same frame after the pass's image, depth-tested against
  /// it; one warning names them (again only when the list changes). The last render's count
  /// of such props and the time VTK took to draw them, in milliseconds (not in LastCPUTime).
  vtkGetMacro(LastNumberOfPropsDrawnByVTK, int);
  vtkGetMacro(LastVTKDrawTime, double);
  ///@}

  ///@{
  /// What the last render left out, and how it drew the rest: of LastNumberOfTriangles, those
  /// in 64-triangle blocks skipped whole (normal cone facing away from the eye, or bounds
  /// outside the view frustum: not read; the blocks of each kind counted too) and
  /// those rasterised (the others culled: back-facing, outside the view, or covering no pixel
  /// centre); fragments shaded; line segments and points drawn; translucent depth layers
  /// peeled. GetLastStatistics() gives all of it (with ADAPTIVE's split) in one line.
  vtkGetMacro(LastNumberOfTrianglesInSkippedBlocks, vtkIdType);
  vtkGetMacro(LastNumberOfBlocksFacingAway, vtkIdType);
  vtkGetMacro(LastNumberOfBlocksOutsideTheView, vtkIdType);
  vtkGetMacro(LastNumberOfRasterizedTriangles, vtkIdType);
  vtkGetMacro(LastNumberOfFragments, vtkIdType);
  vtkGetMacro(LastNumberOfSegments, vtkIdType);
  vtkGetMacro(LastNumberOfPoints, vtkIdType);
  vtkGetMacro(LastNumberOfTranslucentLayers, int);
  /// Light evaluations CullLights left out: Σ over fragments of the lights skipped there.
  vtkGetMacro(LastNumberOfCulledLightEvaluations, vtkIdType);
  /// Light evaluations (per pixel, per vertex or per face) whose specular term was not computed
  /// because the side's material has ks = 0 (as vtkPhongIntensityFilter counts them).
  vtkGetMacro(LastNumberOfSkippedSpecularTerms, vtkIdType);
  /// Shaped lights (vtkPhongLightShape) drawn, and their evaluations (per pixel, vertex or face)
  /// as the point light (within AdaptiveTolerance: the leave-out) and exact (the diffuse term
  /// at least: of those, the ones whose specular term was the point light's are counted too).
  vtkGetMacro(LastNumberOfShapedLights, int);
  vtkGetMacro(LastNumberOfShapePointEvaluations, vtkIdType);
  vtkGetMacro(LastNumberOfShapeExactEvaluations, vtkIdType);
  vtkGetMacro(LastNumberOfShapeSpecularPointEvaluations, vtkIdType);
  std::string GetLastStatistics() const;
  ///@}

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /// Called by the internal sequence pass: the CPU render and the upload.
  void RenderInternal(const vtkRenderState* s);

protected:
  vtkSoftwarePhongPass();
  ~vtkSoftwarePhongPass() override;

  vtkTypeBool VTKCompatible;
  vtkTypeBool CullBackFaces;
  vtkTypeBool SkipHiddenBackFaces;
  vtkTypeBool CullLights = 1;
  int ShadingOverride;
  double LastCPUTime = 0.0;
  double LastUploadTime = 0.0;
  double LastPreparationTime = 0.0;
  double LastVTKDrawTime = 0.0;
  int LastNumberOfPropsDrawnByVTK = 0;
  vtkIdType LastNumberOfTriangles = 0;
  vtkIdType LastNumberOfTrianglesInSkippedBlocks = 0, LastNumberOfRasterizedTriangles = 0;
  vtkIdType LastNumberOfBlocksFacingAway = 0, LastNumberOfBlocksOutsideTheView = 0;
  vtkIdType LastNumberOfFragments = 0, LastNumberOfSegments = 0, LastNumberOfPoints = 0;
  int LastNumberOfTranslucentLayers = 0;
  vtkIdType LastNumberOfCulledLightEvaluations = 0, LastNumberOfSkippedSpecularTerms = 0;
  int LastNumberOfShapedLights = 0;
  vtkIdType LastNumberOfShapePointEvaluations = 0, LastNumberOfShapeExactEvaluations = 0;
  vtkIdType LastNumberOfShapeSpecularPointEvaluations = 0;
  double AdaptiveTolerance = 0.5 / 255.0;
  double AdaptiveMinPartPixels = 32;
  double AdaptiveMinSavingOverCost = 1.5;
  vtkIdType LastNumberOfAdaptiveGouraudTriangles = 0, LastNumberOfAdaptivePhongTriangles = 0;
  vtkIdType LastNumberOfAdaptiveRefinedTriangles = 0, LastNumberOfAdaptiveInterpolatedParts = 0;
  vtkIdType LastNumberOfAdaptiveGouraudPixels = 0, LastNumberOfAdaptivePhongPixels = 0;
  double LastAdaptiveDecisionTime = 0.0;
  vtkIdType CacheMemoryLimit = 1024;
  vtkIdType LastNumberOfCachedMeshes = 0, LastNumberOfCacheEntriesFreed = 0;
  vtkIdType LastNumberOfCacheEntriesEvicted = 0;
  double LastCacheMemory = 0.0;

private:
  vtkSoftwarePhongPass(const vtkSoftwarePhongPass&) = delete;
  void operator=(const vtkSoftwarePhongPass&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
