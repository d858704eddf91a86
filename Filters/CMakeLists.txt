# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkOpenMeshNormals
  vtkPhongIntensityFilter
  vtkPhongLightShape)
# Plain C++ helpers shared with Rendering (and the MPI boundary exchange): installed, not wrapped.
# vtkPhongLightingParameters: the material and light parameters both Phong filters declare
# (its macros, which the wrappers expand where the filters' headers use them).
set(nowrap_classes
  vtkPhongBoundaryExchange
  vtkPhongFaceSet
  vtkPhongLightingParameters
  vtkPhongLightSelection
  vtkPhongScene)
# The intensity filter's geometry cache and kernel: not installed.
set(private_classes
  vtkPhongIntensityGeometry
  vtkPhongIntensityKernel)

# vtkPhongIntensityShapes.cxx: the kernel's shaped lights, apart from its point-only loop.
vtk_module_add_module(PhongShading::Filters
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES vtkPhongIntensityShapes.cxx)
vtk_module_link(PhongShading::Filters PUBLIC PhongShading::Core PRIVATE TBB::tbb)

# vtkAlgorithm::SetContainerAlgorithm and CheckAbort came after VTK 9.2.0 (ParaView 5.11's VTK
# has them, Debian's 9.1 does not): test the VTK we build against rather than its version.
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)
cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_LIBRARIES VTK::CommonExecutionModel)
check_cxx_source_compiles([=[
#include "vtkAlgorithm.h"
int main()
{
  vtkAlgorithm* a = vtkAlgorithm::New();
  a->SetContainerAlgorithm(a);
  const bool aborted = a->CheckAbort();
  a->Delete();
  return aborted ? 1 : 0;
}
]=] PHONGSHADING_HAS_CONTAINER_ALGORITHM)
cmake_pop_check_state()
if (PHONGSHADING_HAS_CONTAINER_ALGORITHM)
  vtk_module_definitions(PhongShading::Filters PRIVATE PHONGSHADING_HAS_CONTAINER_ALGORITHM)
endif ()
