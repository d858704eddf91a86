// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongImageCompositing.h"

#include "Rasterizer.h"

#include "vtkFloatArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkUnsignedCharArray.h"

#if VTK_MODULE_ENABLE_VTK_RenderingParallel
#include "vtkTreeCompositer.h"
#endif

#include <algorithm>

namespace phong
{
namespace pass
{
bool CanCompositeImages()
{
#if VTK_MODULE_ENABLE_VTK_RenderingParallel
  return true;
#else
  return false;
#endif
}

void GlobalBounds(vtkMultiProcessController* controller, double bounds[6])
{
  double lows[3] = { bounds[0], bounds[2], bounds[4] },
         highs[3] = { bounds[1], bounds[3], bounds[5] };
  if (bounds[0] > bounds[1]) // no geometry here: neutral for min / max
  {
    std::fill_n(lows, 3, 1e300);
    std::fill_n(highs, 3, -1e300);
  }
  double allLows[3], allHighs[3];
  controller->AllReduce(lows, allLows, 3, vtkCommunicator::MIN_OP);
  controller->AllReduce(highs, allHighs, 3, vtkCommunicator::MAX_OP);
  for (int k = 0; k < 3; ++k)
  {
    bounds[2 * k] = allLows[k];
    bounds[2 * k + 1] = allHighs[k];
  }
}

#if VTK_MODULE_ENABLE_VTK_RenderingParallel
void CompositeOnFirstRank(vtkMultiProcessController* controller, raster::Framebuffer& fb)
{
  const vtkIdType n = static_cast<vtkIdType>(fb.Width) * fb.Height;
  vtkNew<vtkFloatArray> color, depthForColor, colorTmp, depthTmp;
  vtkNew<vtkUnsignedCharArray> bytes, bytesTmp;
  vtkNew<vtkFloatArray> depthForBytes;
  color->SetNumberOfComponents(3);
  color->SetArray(fb.Color.data(), 3 * n, 1); // composited in place, on rank 0 the result
  depthForColor->SetNumberOfTuples(n);
  std::copy_n(fb.Depth.data(), n, depthForColor->GetPointer(0));
  depthForBytes->SetArray(fb.Depth.data(), n, 1);
  colorTmp->SetNumberOfComponents(3);
  colorTmp->SetNumberOfTuples(n);
  depthTmp->SetNumberOfTuples(n);
  vtkNew<vtkTreeCompositer> compositer;
  compositer->SetController(controller);
  compositer->SetNumberOfProcesses(controller->GetNumberOfProcesses());
  compositer->CompositeBuffer(color, depthForColor, colorTmp, depthTmp);
  if (!fb.Bytes.empty())
  {
    // The same depths again, so every pixel's bytes come from the rank its colour came from.
    bytes->SetNumberOfComponents(4);
    bytes->SetArray(fb.Bytes.data(), 4 * n, 1);
    bytesTmp->SetNumberOfComponents(4);
    bytesTmp->SetNumberOfTuples(n);
    compositer->CompositeBuffer(bytes, depthForBytes, bytesTmp, depthTmp);
  }
  else
  {
    std::copy_n(depthForColor->GetPointer(0), n, fb.Depth.data());
  }
}
#else
void CompositeOnFirstRank(vtkMultiProcessController*, raster::Framebuffer&) {}
#endif
} // namespace pass
} // namespace phong
