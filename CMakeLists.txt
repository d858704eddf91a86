# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(PhongShading VERSION 0.1.0 DESCRIPTION "Phong lighting for VTK and ParaView" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Two ways to find VTK, same sources: ParaView's bundled VTK (default, also builds the plugin)
# or a standalone VTK >= 9.1 without ParaView.
option(PHONGSHADING_USE_PARAVIEW "Build against ParaView (its VTK) and build the plugin" ON)
option(PHONGSHADING_WRAP_PYTHON "Wrap the VTK modules for Python" ON)
option(BUILD_TESTING "Build the tests" ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(OpenMesh REQUIRED)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)

set(phongshading_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms ParallelCore
  CommonComputationalGeometry FiltersCore FiltersSources FiltersGeneral FiltersGeometry
  FiltersModeling
  IOXML IOLegacy IOPLY IOGeometry IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle TestingRendering
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2 RenderingAnnotation
  ImagingCore RenderingVolume RenderingVolumeOpenGL2)
if (PHONGSHADING_USE_PARAVIEW)
  # Without components ParaView looks for Qt; RemotingCore is enough for the module API.
  find_package(ParaView REQUIRED COMPONENTS RemotingCore)
endif ()
# Resolves to ParaView's VTK when ParaView was found (needed for the X11/GLEW targets).
find_package(VTK 9.1 REQUIRED COMPONENTS ${phongshading_vtk_components}
  OPTIONAL_COMPONENTS WrappingPythonCore Python RenderingParallel)
message(STATUS "PhongShading: VTK ${VTK_VERSION} from ${VTK_DIR}")

# Install components (the Debian packages, cmake/PhongShadingCPack.cmake): the VTK-free static
# cores go with the headers and the CMake package ("development").
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME development)
add_subdirectory(Filters/Core)
add_subdirectory(Rendering/Core)
unset(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME)

set(BUILD_SHARED_LIBS ON) # VTK modules are shared so Python and the plugin can load them
vtk_module_find_modules(phongshading_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
set(phongshading_requested PhongShading::Filters PhongShading::Rendering)
if (PHONGSHADING_USE_PARAVIEW)
  # The Software Phong render view: a vtkPVRenderView, so ParaView-only; shared and wrapped
  # like the others, so that Python sees view.GetClientSideObject().GetSoftwarePass().
  list(APPEND phongshading_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/View/vtk.module")
  list(APPEND phongshading_requested PhongShading::ParaViewView)
endif ()
vtk_module_scan(
  MODULE_FILES ${phongshading_module_files}
  REQUEST_MODULES ${phongshading_requested}
  PROVIDES_MODULES phongshading_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${phongshading_modules}
  INSTALL_EXPORT PhongShading
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/PhongShading"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PhongShading"
  BUILD_WITH_KITS OFF
  ENABLE_WRAPPING ON
  # 0.x: a minor release may break the ABI, so the SONAME carries major.minor
  # (libphongshadingFilters.so.0.1, ...; the Debian package libphongshading0.1).
  VERSION "${PROJECT_VERSION}"
  SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")

if (PHONGSHADING_WRAP_PYTHON)
  include(cmake/PhongShadingPython.cmake)
endif ()

if (PHONGSHADING_USE_PARAVIEW)
  # The ParaView plugin wraps the modules built above; its XML only describes them.
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS phongshading_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${phongshading_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-plugins"
    PLUGINS_COMPONENT plugin
    DISABLE_XML_DOCUMENTATION ON)
endif ()

# Installed: the CMake package (find_package(PhongShading)) and the Debian package (cpack -G DEB).
include(cmake/PhongShadingPackage.cmake)
include(cmake/PhongShadingCPack.cmake)

set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME phongshade) # the report program's package
add_subdirectory(Apps)
unset(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME)

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
