// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongSoftwareRenderView
 * @brief   ParaView's render view, drawn by vtkSoftwarePhongPass on every rank.
 *
 * A vtkPVRenderView whose synchronized renderers are handed a vtkSoftwarePhongPass
 * (vtkPVSynchronizedRenderer::SetRenderPass, as ParaView's own render-pass views do), so the
 * view keeps everything of ParaView's Render View — representations, colour maps, lights and
 * the light kit, LOD while interacting, overlays, FXAA, screenshots, state files — and only
 * the geometry is rasterised on the CPU. In parallel each rank's pass draws only that rank's
 * piece and ParaView's compositing (IceT) combines the ranks' colour and depth: nothing is
 * gathered. What the pass does not rasterise (volumes, image slices, splats) VTK draws into
 * the same frame (see vtkSoftwarePhongPass).
 *
 * The server-manager proxy is "SoftwarePhongView" (Plugin/SoftwarePhongView.xml), labelled
 * "Render View (Software Phong)".
 *
 * @sa vtkSoftwarePhongPass vtkPVRenderView vtkPVSynchronizedRenderer
 */
#ifndef vtkPhongSoftwareRenderView_h
#define vtkPhongSoftwareRenderView_h

#include "phongshadingParaViewViewModule.h" // for export macro
#include "vtkNew.h"                         // for vtkNew
#include "vtkPVRenderView.h"

class vtkSoftwarePhongPass;

class PHONGSHADINGPARAVIEWVIEW_EXPORT vtkPhongSoftwareRenderView : public vtkPVRenderView
{
public:
  static vtkPhongSoftwareRenderView* New();
  vtkTypeMacro(vtkPhongSoftwareRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The pass every renderer of this process draws with: its settings and the last render's
  /// statistics (GetLastStatistics(), GetLastCPUTime(), ...).
  vtkSoftwarePhongPass* GetSoftwarePass();

  ///@{
  /// The pass's settings as the view's properties (Shading: -1 from each property, 0 flat,
  /// 1 Gouraud, 2 Phong, 3 adaptive). Defaults as vtkSoftwarePhongPass's: FROM_PROPERTY,
  /// VTKCompatible on, AdaptiveTolerance 0.5/255, CullLights on, CacheMemoryLimit 1024 MiB.
  void SetShading(int mode);
  int GetShading();
  void SetVTKCompatible(int on);
  void SetAdaptiveTolerance(double tolerance);
  void SetCullLights(int on);
  void SetCacheMemoryLimit(int mebibytes);
  ///@}

  ///@{
  /// This process's pass in the last render: triangles drawn (its piece, under MPI) and CPU
  /// time in milliseconds (a client that renders remotely draws nothing itself: see the
  /// rendering log below for the server's ranks).
  int GetLastNumberOfTriangles();
  double GetLastCPUTime();
  ///@}

  ///@{
  /// ParaView's renders; each process then logs its pass's statistics at ParaView's rendering
  /// verbosity (PARAVIEW_LOG_RENDERING_VERBOSITY=INFO shows them, one line per rank).
  void StillRender() override;
  void InteractiveRender() override;
  ///@}

protected:
  vtkPhongSoftwareRenderView();
  ~vtkPhongSoftwareRenderView() override;

private:
  vtkPhongSoftwareRenderView(const vtkPhongSoftwareRenderView&) = delete;
  void operator=(const vtkPhongSoftwareRenderView&) = delete;

  vtkNew<vtkSoftwarePhongPass> Pass;
};

#endif
