# SPDX-License-Identifier: BSD-3-Clause
# The VTK-free rasteriser: projection, triangle set-up, clipping and binning (Rasterizer.cxx),
# the tile loop (TileCoverage.cxx) and the templated shading of a tile (RasterizerTile.h).
add_library(PhongShadingRaster STATIC Framebuffer.cxx Rasterizer.cxx TileCoverage.cxx Projection.cxx
  ProjectionAVX2.cxx BackFaceCones.cxx
  LightCulling.cxx)
add_library(PhongShading::Raster ALIAS PhongShadingRaster)
# Installed (export set PhongShading) as PhongShading::Raster.
set_target_properties(PhongShadingRaster PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME Raster)
target_include_directories(PhongShadingRaster PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/PhongShading>)
target_compile_features(PhongShadingRaster PUBLIC cxx_std_17)
target_link_libraries(PhongShadingRaster PUBLIC PhongShading::Core glm::glm TBB::tbb)
install(FILES Rasterizer.h RasterizerTile.h BackFaceCones.h LightCulling.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/PhongShading)
install(TARGETS PhongShadingRaster EXPORT PhongShading ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
