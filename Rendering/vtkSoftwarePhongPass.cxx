// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSoftwarePhongPass.h"

#include "PhongLighting.h"
#include "Rasterizer.h"
#include "vtkPhongSoftwareRenderer.h"

#include "vtkCameraPass.h"
#include "vtkFXAAOptions.h"
#include "vtkFloatArray.h"
#include "vtkFrameBufferObjectBase.h"
#include "vtkImageData.h"
#include "vtkLightsPass.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLFXAAFilter.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOverlayPass.h"
#include "vtkPointData.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTranslucentPass.h"
#include "vtkVolumetricPass.h"
#include "vtk_glew.h"

#include <chrono>
#include <sstream>
#include <vector>

/// The sequence's middle pass: hands the render state back to the owning vtkSoftwarePhongPass
/// (the same arrangement as vtkOSPRayPass's internals).
class vtkSoftwarePhongPassDelegate : public vtkRenderPass
{
public:
  static vtkSoftwarePhongPassDelegate* New();
  vtkTypeMacro(vtkSoftwarePhongPassDelegate, vtkRenderPass);
  void Render(const vtkRenderState* s) override { this->Owner->RenderInternal(s); }
  vtkSoftwarePhongPass* Owner = nullptr;
  void SetRenderedProps(int n) { this->NumberOfRenderedProps = n; }
};
vtkStandardNewMacro(vtkSoftwarePhongPassDelegate);

/// Hardware selection (vtkHardwareSelector, ParaView's selection tools): the ids are drawn by
/// VTK's own geometry render, as vtkDefaultPass draws them, so a rubber band selects exactly
/// the cells and points VTK's rendering of the scene would.
class vtkSoftwarePhongPassSelection : public vtkRenderPass
{
public:
  static vtkSoftwarePhongPassSelection* New();
  vtkTypeMacro(vtkSoftwarePhongPassSelection, vtkRenderPass);
  void Render(const vtkRenderState* s) override
  {
    vtkRenderer* ren = s->GetRenderer();
    this->UpdateLightGeometry(ren);
    this->UpdateLights(ren);
    this->UpdateGeometry(ren, s->GetFrameBuffer());
    this->NumberOfRenderedProps = s->GetPropArrayCount();
  }
};
vtkStandardNewMacro(vtkSoftwarePhongPassSelection);

struct vtkSoftwarePhongPass::vtkInternals
{
  vtkNew<vtkCameraPass> CameraPass;
  vtkNew<vtkCameraPass> SelectionCameraPass;
  vtkNew<vtkSoftwarePhongPassSelection> Selection;
  vtkNew<vtkSequencePass> Sequence;
  vtkNew<vtkLightsPass> Lights;
  vtkNew<vtkSoftwarePhongPassDelegate> Delegate;
  vtkNew<vtkOverlayPass> Overlay;
  vtkNew<vtkRenderPassCollection> Passes;
  // VTK's own passes, for the props the rasteriser leaves to VTK.
  vtkNew<vtkOpaquePass> VTKOpaque;
  vtkNew<vtkTranslucentPass> VTKTranslucent;
  vtkNew<vtkVolumetricPass> VTKVolumetric;
  vtkNew<vtkOpenGLFXAAFilter> FXAA;

  vtkPhongSoftwareRenderer Software;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkNew<vtkTextureObject> ColorTexture, DepthTexture;
  vtkNew<vtkImageData> HDR, Depth;
  std::string WarnedSkips;            ///< the list the last skipped-props warning gave
  std::string WarnedForVTK;           ///< the list the last drawn-by-VTK warning gave
  std::size_t WarnedSkippedFaces = 0; ///< the count the last warning gave
  std::size_t WarnedNaNPixels = 0;
  std::string WarnedShapeErrors, WarnedShapesIgnore; ///< what the last shape messages said

  void KeepStatistics(vtkSoftwarePhongPass& pass, const vtkPhongSoftwareRenderer::Report& report);
  void WarnOnce(vtkSoftwarePhongPass& pass, const vtkPhongSoftwareRenderer::Report& report);
  void WarnShapes(vtkSoftwarePhongPass& pass, const vtkPhongSoftwareRenderer::Report& report);
  bool Present(vtkSoftwarePhongPass& pass, vtkRenderer* ren, int x, int y, int width, int height);
  int RenderWithVTK(const vtkRenderState* s, const std::vector<vtkProp*>& props);
  void ApplyFXAA(vtkRenderer* ren);

  /// The full-screen quad: colour from one texture, gl_FragDepth from the other.
  void InitQuad(vtkOpenGLRenderWindow* window)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(
      fs, "//VTK::FSQ::Decl", "uniform sampler2D colorTexture;\nuniform sampler2D depthTexture;\n");
    // Pixels no fragment reached (alpha 0) keep what the window was cleared to: the
    // renderer's background, gradient or transparency, the layers below this one, or, under
    // ParaView's IceT, the empty (0, 0, 0, 0) pixels it composites; drawn ones are opaque.
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl",
      "vec4 color = texture(colorTexture, texCoord);\n"
      "if (color.a == 0.0) { discard; }\n"
      "gl_FragData[0] = color;\n"
      "gl_FragDepth = texture(depthTexture, texCoord).r;\n");
    this->Quad.reset(new vtkOpenGLQuadHelper(
      window, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
    for (vtkTextureObject* t : { this->ColorTexture.Get(), this->DepthTexture.Get() })
    {
      t->SetContext(window);
      t->SetMinificationFilter(vtkTextureObject::Nearest);
      t->SetMagnificationFilter(vtkTextureObject::Nearest);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
    }
  }
};

vtkStandardNewMacro(vtkSoftwarePhongPass);

namespace
{
/// 2D props (text, scalar bars) build their images in RenderOpaqueGeometry and draw them in
/// RenderOverlay; the overlay pass only does the latter, so prepare them here.
void Prepare2DProps(vtkRenderer* ren)
{
  vtkCollectionSimpleIterator it;
  ren->GetViewProps()->InitTraversal(it);
  while (vtkProp* prop = ren->GetViewProps()->GetNextProp(it))
  {
    if (prop->GetVisibility() && prop->IsA("vtkActor2D"))
    {
      prop->RenderOpaqueGeometry(ren);
    }
  }
}
}

vtkSoftwarePhongPass::vtkSoftwarePhongPass()
  : VTKCompatible(1)
  , CullBackFaces(0)
  , SkipHiddenBackFaces(1)
  , ShadingOverride(FROM_PROPERTY)
  , Internals(new vtkInternals)
{
  vtkInternals& in = *this->Internals;
  in.Delegate->Owner = this;
  in.Passes->AddItem(in.Lights);
  in.Passes->AddItem(in.Delegate);
  in.Passes->AddItem(in.Overlay);
  in.Sequence->SetPasses(in.Passes);
  in.CameraPass->SetDelegatePass(in.Sequence);
  in.SelectionCameraPass->SetDelegatePass(in.Selection);
}

vtkSoftwarePhongPass::~vtkSoftwarePhongPass() = default;

void vtkSoftwarePhongPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  vtkCameraPass* camera = s->GetRenderer()->GetSelector() ? this->Internals->SelectionCameraPass
                                                          : this->Internals->CameraPass;
  camera->Render(s);
  this->NumberOfRenderedProps = camera->GetNumberOfRenderedProps();
}

void vtkSoftwarePhongPass::RenderInternal(const vtkRenderState* s)
{
  vtkInternals& in = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  int width = 0, height = 0, x = 0, y = 0;
  if (vtkFrameBufferObjectBase* fbo = s->GetFrameBuffer())
  {
    fbo->GetLastSize(width, height);
  }
  else
  {
    ren->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  }
  if (width <= 0 || height <= 0)
  {
    return;
  }

  // The CPU half.
  vtkPhongSoftwareRenderer::Settings settings;
  settings.VTKCompatible = this->VTKCompatible != 0;
  settings.CullBackFaces = this->CullBackFaces != 0;
  settings.SkipHiddenBackFaces = this->SkipHiddenBackFaces != 0;
  settings.CullLights = this->CullLights != 0;
  settings.ShadingOverride = this->ShadingOverride;
  settings.AdaptiveTolerance = this->AdaptiveTolerance;
  settings.AdaptiveMinPartPixels = this->AdaptiveMinPartPixels;
  settings.AdaptiveMinSavingOverCost = this->AdaptiveMinSavingOverCost;
  settings.CacheLimitBytes = static_cast<std::size_t>(this->CacheMemoryLimit) << 20;
  const auto start = std::chrono::steady_clock::now();
  const vtkPhongSoftwareRenderer::Report report = in.Software.Render(ren, width, height, settings);
  // Everything the CPU does for the image (clear, vertex stage, rasterise, shade), not the upload.
  this->LastCPUTime =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  in.KeepStatistics(*this, report);
  in.WarnOnce(*this, report);

  const auto t0 = std::chrono::steady_clock::now();
  if (in.Present(*this, ren, x, y, width, height))
  {
    this->LastUploadTime =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  const auto t1 = std::chrono::steady_clock::now();
  const int byVTK = in.RenderWithVTK(s, report.ForVTK); // FXAA inside, before the volumes
  this->LastVTKDrawTime =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  this->LastNumberOfPropsDrawnByVTK = static_cast<int>(report.ForVTK.size());
  in.Delegate->SetRenderedProps(report.RenderedActors + byVTK);
  Prepare2DProps(ren);
}

void vtkSoftwarePhongPass::vtkInternals::KeepStatistics(
  vtkSoftwarePhongPass& pass, const vtkPhongSoftwareRenderer::Report& report)
{
  pass.LastPreparationTime = report.PrepareMs;
  pass.LastNumberOfTriangles = static_cast<vtkIdType>(report.Triangles);
  pass.LastNumberOfTrianglesInSkippedBlocks =
    static_cast<vtkIdType>(report.TrianglesInSkippedBlocks);
  pass.LastNumberOfRasterizedTriangles = static_cast<vtkIdType>(report.TrianglesRasterized);
  pass.LastNumberOfBlocksFacingAway = static_cast<vtkIdType>(report.BlocksFacingAway);
  pass.LastNumberOfBlocksOutsideTheView = static_cast<vtkIdType>(report.BlocksOutsideTheView);
  pass.LastNumberOfFragments = static_cast<vtkIdType>(report.Fragments);
  pass.LastNumberOfSegments = static_cast<vtkIdType>(report.Segments);
  pass.LastNumberOfPoints = static_cast<vtkIdType>(report.Points);
  pass.LastNumberOfTranslucentLayers = report.TranslucentLayers;
  pass.LastNumberOfCulledLightEvaluations = static_cast<vtkIdType>(report.LightEvaluationsCulled);
  pass.LastNumberOfSkippedSpecularTerms = static_cast<vtkIdType>(report.SpecularTermsSkipped);
  pass.LastNumberOfShapedLights = static_cast<int>(report.ShapedLights);
  pass.LastNumberOfShapePointEvaluations = static_cast<vtkIdType>(report.ShapePointEvaluations);
  pass.LastNumberOfShapeExactEvaluations = static_cast<vtkIdType>(report.ShapeExactEvaluations);
  pass.LastNumberOfShapeSpecularPointEvaluations =
    static_cast<vtkIdType>(report.ShapeSpecularPointEvaluations);
  pass.LastNumberOfAdaptiveGouraudTriangles =
    static_cast<vtkIdType>(report.AdaptiveGouraudTriangles);
  pass.LastNumberOfAdaptivePhongTriangles = static_cast<vtkIdType>(report.AdaptivePhongTriangles);
  pass.LastNumberOfAdaptiveRefinedTriangles =
    static_cast<vtkIdType>(report.AdaptiveRefinedTriangles);
  pass.LastNumberOfAdaptiveInterpolatedParts =
    static_cast<vtkIdType>(report.AdaptiveInterpolatedParts);
  pass.LastNumberOfAdaptiveGouraudPixels = static_cast<vtkIdType>(report.AdaptiveGouraudPixels);
  pass.LastNumberOfAdaptivePhongPixels = static_cast<vtkIdType>(report.AdaptivePhongPixels);
  pass.LastAdaptiveDecisionTime = report.AdaptiveDecisionMs;
  pass.LastNumberOfCachedMeshes = static_cast<vtkIdType>(report.CachedMeshes);
  pass.LastCacheMemory = double(report.CacheBytes) / double(1 << 20);
  pass.LastNumberOfCacheEntriesFreed = static_cast<vtkIdType>(report.CacheEntriesPruned);
  pass.LastNumberOfCacheEntriesEvicted = static_cast<vtkIdType>(report.CacheEntriesEvicted);
}

/// The props the rasteriser leaves to VTK (volumes, image slices, splats, …), drawn by VTK's
/// own passes into the frame the quad has just written, colour and depth, so that they are
/// depth-tested against the pass's surfaces (and a volume's rays stop at them) as in VTK's
/// own frame. Returns the number of props VTK's passes report as rendered.
int vtkSoftwarePhongPass::vtkInternals::RenderWithVTK(
  const vtkRenderState* s, const std::vector<vtkProp*>& props)
{
  if (props.empty())
  {
    this->ApplyFXAA(s->GetRenderer());
    return 0;
  }
  vtkRenderState state(s->GetRenderer());
  state.SetPropArrayAndCount(const_cast<vtkProp**>(props.data()), static_cast<int>(props.size()));
  state.SetFrameBuffer(s->GetFrameBuffer());
  state.SetRequiredKeys(s->GetRequiredKeys());
  int rendered = 0;
  for (vtkRenderPass* p : { static_cast<vtkRenderPass*>(this->VTKOpaque.Get()),
         static_cast<vtkRenderPass*>(this->VTKTranslucent.Get()) })
  {
    p->Render(&state);
    rendered += p->GetNumberOfRenderedProps();
  }
  this->ApplyFXAA(s->GetRenderer());
  this->VTKVolumetric->Render(&state);
  return rendered + this->VTKVolumetric->GetNumberOfRenderedProps();
}

/// The renderer's FXAA (ParaView's Render View turns it on), where VTK's own geometry render
/// runs it: after the opaque and translucent surfaces, before volumes and overlays (volumes
/// need no antialiasing, text already is).
void vtkSoftwarePhongPass::vtkInternals::ApplyFXAA(vtkRenderer* ren)
{
  auto* gl = vtkOpenGLRenderer::SafeDownCast(ren);
  if (!gl || !ren->GetUseFXAA())
  {
    return;
  }
  if (vtkFXAAOptions* options = ren->GetFXAAOptions())
  {
    this->FXAA->UpdateConfiguration(options);
  }
  this->FXAA->Execute(gl);
}

/// One warning naming every prop left out and why, one for faces at non-finite points, one for
/// NaN pixels: each again only when what it says changes (an interactive render would
/// otherwise repeat them every frame).
void vtkSoftwarePhongPass::vtkInternals::WarnOnce(
  vtkSoftwarePhongPass& pass, const vtkPhongSoftwareRenderer::Report& report)
{
  vtkInternals& in = *this;
  if (report.SkippedProps && report.SkipReason != in.WarnedSkips)
  {
    // One warning naming every prop left out and why; again only when that list changes
    // (an interactive render would otherwise repeat it every frame).
    vtkWarningWithObjectMacro(&pass,
      "Left out of the image (drawn by neither the pass nor VTK): " << report.SkipReason << ".");
  }
  in.WarnedSkips = report.SkipReason;
  if (!report.ForVTKReason.empty() && report.ForVTKReason != in.WarnedForVTK)
  {
    vtkWarningWithObjectMacro(&pass,
      "Drawn by VTK's own passes into the pass's frame (depth-tested against it), not by the "
      "pass: "
        << report.ForVTKReason
        << (report.ShapedLights ? " (VTK lights them with point lights: it draws no light shape)"
                                : "")
        << ".");
  }
  in.WarnedForVTK = report.ForVTKReason;
  if (report.SkippedFaces != in.WarnedSkippedFaces && report.SkippedFaces)
  {
    vtkWarningWithObjectMacro(&pass,
      "Skipped " << report.SkippedFaces << " face(s) touching a non-finite (NaN or Inf) "
                 << "point; the rest is drawn. (Warned again only if the count changes.)");
  }
  in.WarnedSkippedFaces = report.SkippedFaces;
  if (report.NaNPixels && report.NaNPixels != in.WarnedNaNPixels)
  {
    vtkWarningWithObjectMacro(
      &pass, << report.NaNPixels << " pixel(s) came out NaN and are drawn black: the "
             << "lighting overflows float (a light's intensity or attenuation, or a "
             << "material's coefficient × colour, beyond ~1e12); use smaller values.");
  }
  in.WarnedNaNPixels = report.NaNPixels;
  in.WarnShapes(pass, report);
}

/// Shapes the pass cannot use (an error: the light is drawn without its shape) and what shaped
/// lights do not use, each again only when what it says changes.
void vtkSoftwarePhongPass::vtkInternals::WarnShapes(
  vtkSoftwarePhongPass& pass, const vtkPhongSoftwareRenderer::Report& report)
{
  if (!report.ShapeErrors.empty() && report.ShapeErrors != this->WarnedShapeErrors)
  {
    vtkErrorWithObjectMacro(
      &pass, "Light shape(s) the pass cannot use: " << report.ShapeErrors << ".");
  }
  this->WarnedShapeErrors = report.ShapeErrors;
  if (!report.ShapesIgnore.empty() && report.ShapesIgnore != this->WarnedShapesIgnore)
  {
    vtkWarningWithObjectMacro(&pass, "Shaped light(s): " << report.ShapesIgnore << ".");
  }
  this->WarnedShapesIgnore = report.ShapesIgnore;
}

/// Upload: the colour bytes (rounded as an 8-bit framebuffer stores them, so the window holds
/// exactly our bytes) and the depth as float, drawn by the quad into the viewport; false when
/// nothing was drawn or it cannot be shown.
bool vtkSoftwarePhongPass::vtkInternals::Present(
  vtkSoftwarePhongPass& pass, vtkRenderer* ren, int x, int y, int width, int height)
{
  vtkInternals& in = *this;
  const phong::raster::Framebuffer& fb = in.Software.GetFramebuffer();
  // Only the rectangle the draws touched differs from the background vtkCameraPass already
  // cleared to (same colour, depth 1): upload and draw just that. The bytes were written by the
  // fragments themselves (Framebuffer::Bytes).
  const unsigned char* rgba = fb.Bytes.data();
  const int rx0 = fb.MinX, ry0 = fb.MinY, rw = fb.MaxX - fb.MinX + 1, rh = fb.MaxY - fb.MinY + 1;
  if (rw <= 0 || rh <= 0)
  {
    pass.LastUploadTime = 0.0;
    return false; // nothing drawn: the background vtkCameraPass cleared to is the image
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    vtkErrorWithObjectMacro(
      &pass, "vtkSoftwarePhongPass needs an OpenGL render window to show its image.");
    return false;
  }
  if (!in.Quad)
  {
    in.InitQuad(window);
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(in.Quad->Program);
  }
  if (!in.Quad->Program || !in.Quad->Program->GetCompiled())
  {
    vtkErrorWithObjectMacro(
      &pass, "Could not build the shader program that shows the software image.");
    return false;
  }
  if (in.ColorTexture->GetHandle() && static_cast<int>(in.ColorTexture->GetWidth()) == width &&
    static_cast<int>(in.ColorTexture->GetHeight()) == height)
  {
    // Same size as last frame: overwrite the touched rectangle instead of reallocating.
    glPixelStorei(GL_UNPACK_ROW_LENGTH, width);
    in.ColorTexture->Bind();
    glTexSubImage2D(GL_TEXTURE_2D, 0, rx0, ry0, rw, rh, GL_RGBA, GL_UNSIGNED_BYTE,
      rgba + 4 * (static_cast<std::size_t>(ry0) * width + rx0));
    in.DepthTexture->Bind();
    glTexSubImage2D(GL_TEXTURE_2D, 0, rx0, ry0, rw, rh, GL_DEPTH_COMPONENT, GL_FLOAT,
      fb.Depth.data() + static_cast<std::size_t>(ry0) * width + rx0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  }
  else
  {
    // New size: the whole image once (untouched pixels hold the background's bytes).
    in.ColorTexture->Create2DFromRaw(
      width, height, 4, VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(rgba));
    in.DepthTexture->CreateDepthFromRaw(
      width, height, vtkTextureObject::Float32, VTK_FLOAT, const_cast<float*>(fb.Depth.data()));
  }
  in.ColorTexture->Activate();
  in.DepthTexture->Activate();
  in.Quad->Program->SetUniformi("colorTexture", in.ColorTexture->GetTextureUnit());
  in.Quad->Program->SetUniformi("depthTexture", in.DepthTexture->GetTextureUnit());
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorBoxSaver(state);
  state->vtkglViewport(x, y, width, height);
  // The quad still spans the viewport (texture coordinates), the scissor keeps it to the rectangle.
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(state, GL_SCISSOR_TEST);
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(x + rx0, y + ry0, rw, rh);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
  state->vtkglDepthMask(GL_TRUE); // the depth must be written: VTK's props and IceT read it
  state->vtkglDepthFunc(ren->GetLayer() == 0 ? GL_ALWAYS : GL_LEQUAL);
  in.Quad->Render();
  in.DepthTexture->Deactivate();
  in.ColorTexture->Deactivate();
  return true;
}

namespace
{
/// A framebuffer plane as vtkImageData (one float array, bottom row first).
void FillImage(vtkImageData* image, const phong::raster::Framebuffer& fb, const char* name,
  int components, const std::vector<float>& values)
{
  image->Initialize();
  image->SetDimensions(fb.Width, fb.Height, 1);
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(fb.Width) * fb.Height);
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  image->GetPointData()->SetScalars(array);
}
}

vtkImageData* vtkSoftwarePhongPass::GetHDRImage()
{
  const phong::raster::Framebuffer& fb = this->Internals->Software.GetFramebuffer();
  FillImage(this->Internals->HDR, fb, "PhongIntensity", 3, fb.Color);
  return this->Internals->HDR;
}

vtkImageData* vtkSoftwarePhongPass::GetDepthImage()
{
  const phong::raster::Framebuffer& fb = this->Internals->Software.GetFramebuffer();
  FillImage(this->Internals->Depth, fb, "Depth", 1, fb.Depth);
  return this->Internals->Depth;
}

void vtkSoftwarePhongPass::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& in = *this->Internals;
  in.VTKOpaque->ReleaseGraphicsResources(w);
  in.VTKTranslucent->ReleaseGraphicsResources(w);
  in.VTKVolumetric->ReleaseGraphicsResources(w);
  in.SelectionCameraPass->ReleaseGraphicsResources(w);
  in.FXAA->ReleaseGraphicsResources();
  in.CameraPass->ReleaseGraphicsResources(w);
  if (in.Quad)
  {
    in.Quad->ReleaseGraphicsResources(w);
    in.Quad.reset();
  }
  in.ColorTexture->ReleaseGraphicsResources(w);
  in.DepthTexture->ReleaseGraphicsResources(w);
}

bool vtkSoftwarePhongPass::GetUsesAVX2()
{
  return phong::raster::Rasterizer::UsesAVX2();
}

void vtkSoftwarePhongPass::SetAllowAVX2(bool allow)
{
  phong::raster::Rasterizer::AllowAVX2(allow);
}
