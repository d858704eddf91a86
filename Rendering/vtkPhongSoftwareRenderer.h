// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongSoftwareRenderer
 * @brief   Draws a vtkRenderer's actors on the CPU into a float framebuffer (no OpenGL).
 *
 * Not a vtkObject: the CPU half of vtkSoftwarePhongPass, usable without a window (an offscreen
 * image for a filter, a test). For every visible vtkActor whose mapper input is vtkPolyData
 * (polygons fan-triangulated, strips decomposed) it uses the actor's matrix, its vtkProperty
 * (Ambient/Diffuse/Specular, colours, SpecularPower, Interpolation, Lighting, BackfaceProperty),
 * the mapper's scalar colours (MapScalars: point or cell colours become Ca and Cd, as VTK's
 * shader does), point normals when the data has them (else face normals, like VTK's facet
 * normals), the renderer's switched-on lights, its active camera and its background.
 *
 * Shading per actor, from its property's Interpolation (or an override):
 * - FLAT: one evaluation per face (centroid, face normal);
 * - GOURAUD: true Gouraud, evaluated per vertex, colour interpolated;
 * - PHONG: position and normal interpolated, evaluated per pixel;
 * - ADAPTIVE: per triangle, GOURAUD where a conservative bound (vtkPhongAdaptiveBound.h,
 *   docs/adaptive-shading.md) guarantees |Gouraud − Phong| ≤ AdaptiveTolerance at every point;
 *   a triangle it rejects is split into parts decided alike, whose corners are lit by Phong's
 *   per-pixel function and interpolated (vtkPhongAdaptiveRefinement.h); PHONG elsewhere (and
 *   everywhere for actors with scalar colours).
 * VTK's OpenGL2 lights "Gouraud" properties (vtkProperty's default) per fragment, so with
 * VTKCompatible they are drawn as PHONG, as VTK draws them; true per-vertex Gouraud is the
 * textbook equation's (VTKCompatible off) or ShadingOverride = GOURAUD's.
 *
 * Precision: the model-view-projection is composed in double with each mesh's centre folded
 * in, and points become floats relative to that centre once per mesh change (VTK's
 * vtkOpenGLVertexBufferObject shift); lighting runs in float relative to the eye, lights and
 * points converted from double there. A scene 1e8 from the origin, or scaled by 1e-6…1e6,
 * draws as it does at the origin. Faces touching a non-finite point are left out
 * (Report::SkippedFaces), the rest of the actor is drawn.
 * Lights with a sphere or rectangle shape (vtkPhongLightShape) are drawn as that shape in every
 * mode, exactly or, where a derived bound keeps the difference within AdaptiveTolerance, as
 * their point light (vtkPhongPassLightShapes.h; Report::ShapePointEvaluations and
 * ShapeExactEvaluations count each path); a shape that cannot be used is named in
 * Report::ShapeErrors and its light drawn as VTK draws it.
 * With the renderer's TwoSidedLighting (VTK's default) back faces are lit with the flipped
 * normal. Translucent draws (opacity < 1) are composited as VTK's default order-independent
 * pass does (vtkPhongTranslucency.h); gradient backgrounds are drawn flat.
 */
#ifndef vtkPhongSoftwareRenderer_h
#define vtkPhongSoftwareRenderer_h

#include "Rasterizer.h"                  // for phong::raster::Framebuffer
#include "phongshadingRenderingModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for messages
#include <vector> // for Report::Skipped

class vtkProp;
class vtkRenderer;

class PHONGSHADINGRENDERING_EXPORT vtkPhongSoftwareRenderer
{
public:
  enum Shading
  {
    FROM_PROPERTY = -1,
    FLAT = 0,
    GOURAUD = 1,
    PHONG = 2,
    ADAPTIVE = 3 ///< interpolated where a derived bound keeps |Gouraud − Phong| ≤
                 ///< AdaptiveTolerance (per triangle, or per part of one), else PHONG
  };

  struct Settings
  {
    bool VTKCompatible = true; ///< VTK 9.2's equation (pixel-comparable) or the textbook one
    bool CullBackFaces = false;
    /// Skip back faces where they cannot be seen: closed, outward-facing surfaces lying wholly
    /// beyond the near plane (their front faces hide them). Halves the triangles of such meshes.
    bool SkipHiddenBackFaces = true;
    int ShadingOverride = FROM_PROPERTY;
    bool BlinnPhong = false; ///< textbook equation: N·H instead of R·V
    bool Bytes = true;       ///< also keep the framebuffer's RGBA8 (for display)
    /// Also keep each pixel's face id (Framebuffer::Face: the id ADAPTIVE decides on, −1 for
    /// the background), for measurements per face.
    bool FaceIds = false;
    /// ADAPTIVE: the largest |Gouraud − Phong| allowed on a face, per channel, in the unclamped
    /// intensity's units. ≤ 0: every face per pixel (the image is PHONG's, bit for bit).
    double AdaptiveTolerance = 0.5 / 255.0;
    /// ADAPTIVE decides per triangle only where that can pay: a draw with more triangles (in
    /// drawn blocks) than this × the framebuffer's pixels is drawn per pixel without deciding
    /// (its triangles cover a few pixels each, and Gouraud's vertex lighting would cost more
    /// than it saves). Either choice is within the tolerance; this only trades time.
    double AdaptiveMaxTrianglesPerPixel = 0.125;
    /// ADAPTIVE decides only where that can pay: a sample (≤ ~1K triangles, weighted by their
    /// projected areas) estimates the share of the draw's screen area that would be
    /// interpolated and the work a decision takes (bound evaluations, interpolated parts), in
    /// per-pixel shadings, so the choice is the same on every machine. The draw is per pixel
    /// without deciding when that share is below AdaptiveMinInterpolatedShare, or when the
    /// shadings saved would be below AdaptiveMinSavingOverCost × the decision's. ≤ 0: no
    /// sample, always decide. Either choice is within the tolerance; these only trade time.
    double AdaptiveMinInterpolatedShare = 0.2;
    double AdaptiveMinSavingOverCost = 1.5;
    /// ADAPTIVE below the triangle: a rejected triangle is split into four parts, decided on
    /// their own, and rejected parts again, while each part covers at least this many pixels
    /// (vtkPhongAdaptiveRefinement.h). ≤ 0: whole triangles only.
    double AdaptiveMinPartPixels = 32;
    /// PHONG: leave out of each block of 64 triangles the lights that provably add nothing to
    /// it (spot cone missed, facing away, zero colour); the image is the same bit for bit.
    bool CullLights = true;
    /// What the caches kept between frames may hold (bytes): beyond it the entries this frame
    /// did not draw go, least recently drawn first (vtkPhongSceneCaches.h).
    std::size_t CacheLimitBytes = std::size_t(1) << 30;
  };

  /// What the last Render() drew, and what it cost.
  struct Report
  {
    int RenderedActors = 0;
    int SkippedProps = 0;             ///< Skipped.size()
    std::vector<std::string> Skipped; ///< each prop (or block) not drawn, and why
    std::string SkipReason;           ///< Skipped, joined by "; "
    /// Visible props the rasteriser does not draw (volumes, image slices, splats, …), for VTK's
    /// own passes to draw into the same frame (valid until the next Render), and why, joined.
    std::vector<vtkProp*> ForVTK;
    std::string ForVTKReason;
    std::size_t Triangles = 0, Fragments = 0;
    /// Of Triangles: those in blocks skipped whole (normal cone facing away, or outside the
    /// view frustum: not read), and
    /// those set up and binned (the rest were culled: back-facing, outside the view, or
    /// covering no pixel centre).
    std::size_t TrianglesInSkippedBlocks = 0, TrianglesRasterized = 0;
    /// The blocks of 64 triangles so skipped: normal cone facing away, or outside the view.
    std::size_t BlocksFacingAway = 0, BlocksOutsideTheView = 0;
    std::size_t Segments = 0, Points = 0; ///< lines and points drawn (as two triangles each)
    /// CullLights: light evaluations left out (fragments × lights that cannot reach them).
    std::size_t LightEvaluationsCulled = 0;
    /// Light evaluations (per pixel, per vertex or per face) whose specular term was not
    /// computed because the side's material has ks = 0.
    std::size_t SpecularTermsSkipped = 0;
    int TranslucentLayers = 0; ///< depth layers peeled, over all translucent draws
    /// HDR pixels that came out NaN (∞·0 in float: a light's intensity or attenuation, or a
    /// material's coefficient × colour, beyond ~1e12); they are drawn black. Counted only when
    /// such values are present (otherwise no float overflow can occur: 0).
    std::size_t NaNPixels = 0;
    std::size_t SkippedFaces = 0; ///< faces touching a non-finite point: left out, the rest drawn
    double SetupMs = 0;           ///< vertex stage (transform + per-vertex/face lighting)
    double RasterMs = 0;          ///< set-up, binning, rasterisation and per-pixel shading
    /// Building the per-mesh caches (triangulation, float points, normal cones); 0 when every
    /// mesh was unchanged since the last render (the cache is kept while its MTime holds).
    double PrepareMs = 0;
    /// ADAPTIVE: triangles (of drawn blocks) found within the tolerance and drawn with Gouraud's
    /// colours, those drawn per pixel, and those split into parts (the parts within the
    /// tolerance, drawn interpolated, in AdaptiveInterpolatedParts); fragments shaded each way
    /// (interpolated, per pixel); time of the decision (part of SetupMs).
    std::size_t AdaptiveGouraudTriangles = 0, AdaptivePhongTriangles = 0;
    std::size_t AdaptiveRefinedTriangles = 0, AdaptiveInterpolatedParts = 0;
    std::size_t AdaptiveGouraudPixels = 0, AdaptivePhongPixels = 0;
    double AdaptiveDecisionMs = 0;
    /// The caches after the frame: polydata with a mesh cache, the bytes kept (meshes and
    /// surfaces), entries freed with their object and entries evicted for the limit.
    std::size_t CachedMeshes = 0, CacheBytes = 0, CacheEntriesPruned = 0, CacheEntriesEvicted = 0;
    /// Shaped lights (vtkPhongLightShape) drawn by their shape, and their evaluations (per
    /// pixel, vertex or face) by the point approximation (within AdaptiveTolerance) and exact
    /// (the diffuse term at least; of those, the ones whose specular term was the point's).
    std::size_t ShapedLights = 0, ShapePointEvaluations = 0, ShapeExactEvaluations = 0;
    std::size_t ShapeSpecularPointEvaluations = 0;
    /// Shapes that cannot be used (their lights drawn as VTK draws them), and what shaped lights
    /// do not use (attenuation, cone): "light i (shape): why", joined by "; "; empty if none.
    std::string ShapeErrors, ShapesIgnore;
  };

  vtkPhongSoftwareRenderer();
  ~vtkPhongSoftwareRenderer();
  vtkPhongSoftwareRenderer(const vtkPhongSoftwareRenderer&) = delete;
  vtkPhongSoftwareRenderer& operator=(const vtkPhongSoftwareRenderer&) = delete;

  /// Renders `renderer`'s scene at width × height pixels into GetFramebuffer().
  Report Render(vtkRenderer* renderer, int width, int height, const Settings& settings);

  const phong::raster::Framebuffer& GetFramebuffer() const;
  /// The same, to be composited with other ranks' (Phong Software Image under MPI).
  phong::raster::Framebuffer& GetFramebuffer();

private:
  struct Internals;
  std::unique_ptr<Internals> I;
};

#endif
