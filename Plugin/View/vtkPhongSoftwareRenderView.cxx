// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSoftwareRenderView.h"

#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkPVLogger.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkSoftwarePhongPass.h"

vtkStandardNewMacro(vtkPhongSoftwareRenderView);

vtkPhongSoftwareRenderView::vtkPhongSoftwareRenderView()
{
  // vtkPVSynchronizedRenderer (made by vtkPVRenderView's constructor) puts the pass where this
  // process renders: behind ParaView's camera pass (serial, client), or inside IceT's
  // composite pass (MPI ranks), which then composites what each rank's pass drew, colour and
  // depth. ParaView's own render-pass views set theirs the same way.
  this->SynchronizedRenderers->SetRenderPass(this->Pass);
}

vtkPhongSoftwareRenderView::~vtkPhongSoftwareRenderView() = default;

vtkSoftwarePhongPass* vtkPhongSoftwareRenderView::GetSoftwarePass()
{
  return this->Pass;
}

void vtkPhongSoftwareRenderView::SetShading(int mode)
{
  if (mode != this->Pass->GetShadingOverride())
  {
    this->Pass->SetShadingOverride(mode);
    this->Modified();
  }
}

int vtkPhongSoftwareRenderView::GetShading()
{
  return this->Pass->GetShadingOverride();
}

void vtkPhongSoftwareRenderView::SetVTKCompatible(int on)
{
  this->Pass->SetVTKCompatible(on != 0);
}

void vtkPhongSoftwareRenderView::SetAdaptiveTolerance(double tolerance)
{
  this->Pass->SetAdaptiveTolerance(tolerance);
}

void vtkPhongSoftwareRenderView::SetCullLights(int on)
{
  this->Pass->SetCullLights(on != 0);
}

void vtkPhongSoftwareRenderView::SetCacheMemoryLimit(int mebibytes)
{
  this->Pass->SetCacheMemoryLimit(mebibytes);
}

int vtkPhongSoftwareRenderView::GetLastNumberOfTriangles()
{
  return static_cast<int>(this->Pass->GetLastNumberOfTriangles());
}

double vtkPhongSoftwareRenderView::GetLastCPUTime()
{
  return this->Pass->GetLastCPUTime();
}

namespace
{
void LogStatistics(vtkSoftwarePhongPass* pass, const char* kind)
{
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(),
    "Software Phong %s render: %lld triangles, pass CPU %.2f ms, upload %.2f ms, %d prop(s) "
    "drawn by VTK",
    kind, static_cast<long long>(pass->GetLastNumberOfTriangles()), pass->GetLastCPUTime(),
    pass->GetLastUploadTime(), pass->GetLastNumberOfPropsDrawnByVTK());
}
}

void vtkPhongSoftwareRenderView::StillRender()
{
  this->Superclass::StillRender();
  LogStatistics(this->Pass, "still");
}

void vtkPhongSoftwareRenderView::InteractiveRender()
{
  this->Superclass::InteractiveRender();
  LogStatistics(this->Pass, "interactive");
}

void vtkPhongSoftwareRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SoftwarePass:\n";
  this->Pass->PrintSelf(os, indent.GetNextIndent());
}
