# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks print tables; the ctest entry only runs the smallest size once (a smoke test).
add_executable(BenchNormals BenchNormals.cxx)
target_link_libraries(BenchNormals PRIVATE PhongShading::Filters VTK::FiltersCore
  VTK::FiltersSources OpenMeshCore TBB::tbb)
add_test(NAME benchmark.normals.smoke COMMAND BenchNormals --quick)

add_executable(BenchRender BenchRender.cxx)
target_include_directories(BenchRender PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Cxx) # TerrainScene.h
target_link_libraries(BenchRender PRIVATE PhongShading::Rendering VTK::RenderingOpenGL2
  VTK::FiltersSources VTK::FiltersCore VTK::InteractionStyle TBB::tbb)
vtk_module_autoinit(TARGETS BenchRender MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
add_test(NAME benchmark.render.smoke COMMAND BenchRender --quick)

# ADAPTIVE vs PHONG vs GOURAUD per tolerance (the report's scene, ReportScene.cxx compiled in, a
# 1M-triangle sphere and a coarse scene; window-less).
add_executable(BenchAdaptive BenchAdaptive.cxx BenchAdaptiveScenes.cxx
  ${PROJECT_SOURCE_DIR}/Apps/Report/ReportScene.cxx ${PROJECT_SOURCE_DIR}/Apps/Report/ReportAreaScene.cxx)
target_include_directories(BenchAdaptive PRIVATE ${PROJECT_SOURCE_DIR}/Apps/Report)
target_link_libraries(BenchAdaptive PRIVATE phongshade_truth PhongShading::Filters PhongShading::Rendering
  PhongShading::Core VTK::RenderingOpenGL2 VTK::FiltersSources VTK::FiltersGeneral VTK::FiltersCore
  VTK::InteractionStyle TBB::tbb)
vtk_module_autoinit(TARGETS BenchAdaptive MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
add_test(NAME benchmark.adaptive.smoke COMMAND BenchAdaptive --quick)

# Distributed lights: the core's cost per evaluation, and a 1M-triangle frame with a rectangle or
# sphere light against a point light (window-less).
add_executable(BenchLightShapes BenchLightShapes.cxx)
target_link_libraries(BenchLightShapes PRIVATE PhongShading::Rendering PhongShading::Filters
  PhongShading::Core VTK::RenderingOpenGL2 VTK::FiltersSources TBB::tbb)
vtk_module_autoinit(TARGETS BenchLightShapes MODULES VTK::RenderingOpenGL2)
add_test(NAME benchmark.lightshapes.smoke COMMAND BenchLightShapes --quick)
