# SPDX-License-Identifier: BSD-3-Clause
# The VTK-free core: the Phong equation (header-only, GLM) and the OpenMesh normals kernels.
add_library(PhongShadingCore STATIC MeshNormals.cxx BoundaryFans.cxx)
add_library(PhongShading::Core ALIAS PhongShadingCore)
# Installed (export set PhongShading) as PhongShading::Core.
set_target_properties(PhongShadingCore PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME Core)
target_include_directories(PhongShadingCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/PhongShading>)
target_compile_features(PhongShadingCore PUBLIC cxx_std_17)
# OpenMesh's headers use M_PI and friends; its CMake package sets no definitions.
target_compile_definitions(PhongShadingCore PUBLIC _USE_MATH_DEFINES)
target_link_libraries(PhongShadingCore PUBLIC glm::glm PRIVATE OpenMeshCore TBB::tbb)
install(FILES PhongLighting.h Lanes.h MeshNormals.h BoundaryFans.h LightShapes.h
  LightShapeGeometry.h LightShapeQuadrature.h LightShapeBound.h LightShapeRegions.h
  LightShapeMoments.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/PhongShading)
install(TARGETS PhongShadingCore EXPORT PhongShading ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
