# SPDX-License-Identifier: BSD-3-Clause
# The main job: phongshade [mesh] [options] -o folder (the error-against-run-time report).
# The VTK-free parts (the ray-cast truth, the image metrics) are a library of their own so the
# core tests can link them without VTK.
# The area scene's truth (ReportAreaTruth) states its error against the independent long-double
# reference of the shape integrals, a header of the tests (Testing/Cxx/LightShapesReference.h).
add_library(phongshade_truth STATIC Report/AnalyticTruth.cxx Report/ImageMetrics.cxx
  Report/ReportAreaTruth.cxx)
target_include_directories(phongshade_truth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Report)
target_include_directories(phongshade_truth PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Cxx)
target_link_libraries(phongshade_truth PUBLIC PhongShading::Core TBB::tbb)
set_target_properties(phongshade_truth PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(phongshade phongshade.cxx Report/PhongReport.cxx Report/ReportRun.cxx
  Report/ReportScene.cxx Report/ReportMethods.cxx Report/ReportEdges.cxx Report/ReportMesh.cxx
  Report/ReportWriter.cxx Report/ReportFigures.cxx Report/ReportFigureKit.cxx Report/ReportPlot.cxx
  Report/ReportAreaScene.cxx Report/ReportReference.cxx)
target_link_libraries(phongshade PRIVATE phongshade_truth PhongShading::Filters PhongShading::Rendering
  PhongShading::Core
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::CommonComputationalGeometry
  VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry VTK::IOImage
  VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  VTK::RenderingAnnotation VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)
vtk_module_autoinit(TARGETS phongshade MODULES VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2
  VTK::RenderingFreeType VTK::InteractionStyle)
# Relocatable: the installed phongshade finds the project's libraries from any prefix.
set_target_properties(phongshade PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS phongshade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
