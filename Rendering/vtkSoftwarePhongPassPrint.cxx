// SPDX-License-Identifier: BSD-3-Clause
// vtkSoftwarePhongPass's statistics line and PrintSelf (the pass's own state, no rendering).
#include "vtkSoftwarePhongPass.h"

#include <sstream>

std::string vtkSoftwarePhongPass::GetLastStatistics() const
{
  std::ostringstream s;
  s << this->LastNumberOfTriangles << " triangles: " << this->LastNumberOfTrianglesInSkippedBlocks
    << " in blocks not read (" << this->LastNumberOfBlocksFacingAway << " blocks facing away, "
    << this->LastNumberOfBlocksOutsideTheView << " outside the view), "
    << this->LastNumberOfTriangles - this->LastNumberOfTrianglesInSkippedBlocks -
      this->LastNumberOfRasterizedTriangles
    << " culled (back-facing, outside the view or between pixel centres), "
    << this->LastNumberOfRasterizedTriangles << " rasterised; " << this->LastNumberOfFragments
    << " fragments shaded, " << this->LastNumberOfCulledLightEvaluations
    << " light evaluations left out (lights that cannot reach a block), "
    << this->LastNumberOfSkippedSpecularTerms << " specular terms (ks = 0)";
  if (this->LastNumberOfShapedLights > 0)
  {
    s << "; " << this->LastNumberOfShapedLights
      << " shaped lights (drawn by this pass only): " << this->LastNumberOfShapePointEvaluations
      << " evaluations as their point light (within " << this->AdaptiveTolerance << "), "
      << this->LastNumberOfShapeExactEvaluations << " exact ("
      << this->LastNumberOfShapeSpecularPointEvaluations << " of them with the point light's "
      << "specular term)";
  }
  if (this->LastNumberOfAdaptiveGouraudTriangles + this->LastNumberOfAdaptivePhongTriangles +
      this->LastNumberOfAdaptiveRefinedTriangles >
    0)
  {
    s << " (adaptive: " << this->LastNumberOfAdaptiveGouraudPixels << " interpolated, "
      << this->LastNumberOfAdaptivePhongPixels << " per pixel; "
      << this->LastNumberOfAdaptiveGouraudTriangles << " triangles within the tolerance, "
      << this->LastNumberOfAdaptiveRefinedTriangles << " split into parts ("
      << this->LastNumberOfAdaptiveInterpolatedParts << " parts within it), "
      << this->LastNumberOfAdaptivePhongTriangles << " not)";
  }
  s << "; " << this->LastNumberOfSegments << " segments, " << this->LastNumberOfPoints
    << " points, " << this->LastNumberOfTranslucentLayers
    << " translucent layers; cache: " << this->LastNumberOfCachedMeshes << " meshes, "
    << this->LastCacheMemory << " MiB (" << this->LastNumberOfCacheEntriesFreed
    << " entries freed with their data, " << this->LastNumberOfCacheEntriesEvicted << " evicted)";
  return s.str();
}

void vtkSoftwarePhongPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* modes[] = { "FromProperty", "Flat", "Gouraud", "Phong", "Adaptive" };
  os << indent << "VTKCompatible: " << (this->VTKCompatible ? "On" : "Off") << "\n";
  os << indent << "CullBackFaces: " << (this->CullBackFaces ? "On" : "Off") << "\n";
  os << indent << "SkipHiddenBackFaces: " << (this->SkipHiddenBackFaces ? "On" : "Off") << "\n";
  os << indent << "CullLights: " << (this->CullLights ? "On" : "Off") << "\n";
  os << indent << "UsesAVX2: " << (GetUsesAVX2() ? "Yes" : "No (SSE2 lanes)") << "\n";
  os << indent << "ShadingOverride: " << modes[this->ShadingOverride + 1] << "\n";
  os << indent << "LastCPUTime: " << this->LastCPUTime << " ms\n";
  os << indent << "LastUploadTime: " << this->LastUploadTime << " ms\n";
  os << indent << "LastPreparationTime: " << this->LastPreparationTime << " ms\n";
  os << indent << "LastNumberOfTriangles: " << this->LastNumberOfTriangles << "\n";
  os << indent << "LastNumberOfPropsDrawnByVTK: " << this->LastNumberOfPropsDrawnByVTK << "\n";
  os << indent << "LastVTKDrawTime: " << this->LastVTKDrawTime << " ms\n";
  os << indent << "AdaptiveTolerance: " << this->AdaptiveTolerance << "\n";
  os << indent << "AdaptiveMinPartPixels: " << this->AdaptiveMinPartPixels << "\n";
  os << indent << "AdaptiveMinSavingOverCost: " << this->AdaptiveMinSavingOverCost << "\n";
  os << indent << "CacheMemoryLimit: " << this->CacheMemoryLimit << " MiB\n";
  os << indent
     << "LastNumberOfAdaptiveGouraudTriangles: " << this->LastNumberOfAdaptiveGouraudTriangles
     << "\n";
  os << indent << "LastNumberOfAdaptivePhongTriangles: " << this->LastNumberOfAdaptivePhongTriangles
     << "\n";
  os << indent
     << "LastNumberOfAdaptiveRefinedTriangles: " << this->LastNumberOfAdaptiveRefinedTriangles
     << "\n";
  os << indent
     << "LastNumberOfAdaptiveInterpolatedParts: " << this->LastNumberOfAdaptiveInterpolatedParts
     << "\n";
  os << indent << "LastNumberOfAdaptiveGouraudPixels: " << this->LastNumberOfAdaptiveGouraudPixels
     << "\n";
  os << indent << "LastNumberOfAdaptivePhongPixels: " << this->LastNumberOfAdaptivePhongPixels
     << "\n";
  os << indent
     << "LightShapes: sphere and rectangle lights (vtkPhongLightShape) are drawn by this pass "
        "only; VTK's own OpenGL lighting, and the props VTK's passes draw here, see point lights\n";
  os << indent << "LastNumberOfShapedLights: " << this->LastNumberOfShapedLights << "\n";
  os << indent << "LastNumberOfShapePointEvaluations: " << this->LastNumberOfShapePointEvaluations
     << "\n";
  os << indent << "LastNumberOfShapeExactEvaluations: " << this->LastNumberOfShapeExactEvaluations
     << "\n";
  os << indent << "LastNumberOfShapeSpecularPointEvaluations: "
     << this->LastNumberOfShapeSpecularPointEvaluations << "\n";
}
