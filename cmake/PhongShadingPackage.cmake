# SPDX-License-Identifier: BSD-3-Clause
# The installed CMake package: PhongShadingConfig.cmake (finds VTK or ParaView as this build
# did, OpenMesh, glm, TBB; includes the targets vtk_module_build exported) and its version file.
include(CMakePackageConfigHelpers)
set(phongshading_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/PhongShading")
set(phongshading_package_dir "${CMAKE_BINARY_DIR}/CMakeFiles/PhongShadingPackage") # install only
if (PHONGSHADING_USE_PARAVIEW)
  set(phongshading_config_vtk_from "ParaView ${ParaView_VERSION} and its VTK ${VTK_VERSION}")
else ()
  set(phongshading_config_vtk_from "VTK ${VTK_VERSION}")
endif ()
# The VTK components the installed libraries link: the rendering module's optional compositer
# too when this VTK has it (its MPI dependencies are then found by VTK's own config).
set(phongshading_config_vtk_components
  CommonCore CommonDataModel CommonMath CommonExecutionModel RenderingCore RenderingOpenGL2
  ParallelCore)
if (TARGET VTK::RenderingParallel)
  list(APPEND phongshading_config_vtk_components RenderingParallel)
endif ()
list(JOIN phongshading_config_vtk_components " " phongshading_config_vtk_components)
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/PhongShadingConfig.cmake.in"
  "${phongshading_package_dir}/PhongShadingConfig.cmake"
  INSTALL_DESTINATION "${phongshading_cmake_destination}")
# 0.x: a minor version may change the API.
write_basic_package_version_file(
  "${phongshading_package_dir}/PhongShadingConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${phongshading_package_dir}/PhongShadingConfig.cmake"
  "${phongshading_package_dir}/PhongShadingConfigVersion.cmake"
  DESTINATION "${phongshading_cmake_destination}" COMPONENT development)
