# The main job: phongshade [mesh] -o folder
add_executable(phongshade phongshade.cxx PhongErrorStudy.cxx)
target_link_libraries(phongshade PRIVATE PhongShading::Filters PhongShading::Rendering
  PhongShading::Core
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::CommonComputationalGeometry
  VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS phongshade MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS phongshade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
