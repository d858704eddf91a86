# SPDX-License-Identifier: BSD-3-Clause
# The Debian packages: cpack -G DEB (run.sh package) in a ParaView build makes one .deb per
# install component, split as Debian splits VTK and ParaView (libvtk9.1 / libvtk9-dev /
# python3-vtk9 / paraview), for Debian 12 (ParaView 5.11, Python 3.11):
#   libphongshading0.1            runtime      the shared libraries (SONAME libphongshading*.so.0.1)
#   libphongshading-dev           development  headers, CMake package, static cores, VTK hierarchy
#                                              files, the unversioned .so links
#   python3-phongshading          python       the Python package phongshading
#   paraview-plugin-phongshading  plugin       the plugin, in ParaView's own plugin folder
#   phongshade                    phongshade   the report program and phongshade(1)
# The staged trees are what `cmake --install --component` writes under /usr;
# PhongShadingDebLayout.cmake then moves them to Debian's folders (multiarch libraries, the
# Python package in dist-packages, the plugin beside ParaView's) and adds the documentation.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "phongshading") # the source package
set(CPACK_PACKAGE_VENDOR "PhongShading")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Phong lighting for VTK and ParaView")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING IGNORE) # one package per component
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT") # <package>_<version>_<arch>.deb
set(PHONGSHADING_DEB_MAINTAINER "PhongShading maintainers <maintainers@phongshading.invalid>"
  CACHE STRING "Maintainer field of the .debs")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${PHONGSHADING_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SOURCE "phongshading")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

# The library package is named after the SONAMEs' common stem and version (Policy 8.1).
set(phongshading_soversion "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
set(phongshading_lib_package "libphongshading${phongshading_soversion}")
set(phongshading_lib_depends "${phongshading_lib_package} (= ${PROJECT_VERSION})")

# Library dependencies from dpkg-shlibdeps (libc6, libstdc++6, libgcc-s1, libtbb12, and paraview
# pinned to the release built against, from Debian's shlibs for ParaView), searching this
# build's lib/ for the project's own libraries; those have no shlibs entry until
# libphongshading0.1 is installed, so each package names it explicitly.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# The library package: CPack's shlibs/shlibdeps pass would also add postinst/postrm scripts that
# call ldconfig (lintian: maintscript-calls-ldconfig). Its shlibs file and its Depends are made
# by the layout script instead (the same dpkg-shlibdeps), and ldconfig runs through the
# ldconfig trigger, as debhelper does it.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS OFF)
set(phongshading_deb_control "${CMAKE_BINARY_DIR}/CMakeFiles/PhongShadingDeb")
file(MAKE_DIRECTORY "${phongshading_deb_control}")
set(CPACK_PHONGSHADING_DEB_SHLIBS "${phongshading_deb_control}/shlibs")
file(WRITE "${CPACK_PHONGSHADING_DEB_SHLIBS}" "") # written by the layout script

set(CPACK_COMPONENTS_ALL runtime development phongshade)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME "${phongshading_lib_package}")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION "libs")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_LIST_DIR}/deb/triggers"
  "${CPACK_PHONGSHADING_DEB_SHLIBS}")
# The paragraph every package's long description opens with (then what that package holds).
set(phongshading_deb_about "PhongShading computes Phong lighting for VTK: OpenMesh vertex normals,
flat and Gouraud Phong intensities as cell or point colours, and a
software Phong render pass for any VTK scene.
.")
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY} - shared libraries
${phongshading_deb_about}
This package contains the shared libraries: the VTK modules
PhongShading::Filters and PhongShading::Rendering, and ParaView's
Software Phong render view.")

# The CMake package finds what the libraries were built with: ParaView (its VTK), OpenMesh,
# glm, TBB, and VTK's own dependencies (GLEW; MPI for the parallel compositer).
set(phongshading_dev_depends "${phongshading_lib_depends}" libopenmesh-dev libglm-dev libtbb-dev
  libglew-dev)
if (PHONGSHADING_USE_PARAVIEW)
  list(APPEND phongshading_dev_depends paraview-dev)
endif ()
if (TARGET VTK::RenderingParallel)
  list(APPEND phongshading_dev_depends libopenmpi-dev)
endif ()
string(REPLACE ";" ", " CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "${phongshading_dev_depends}")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME "libphongshading-dev")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION "libdevel")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY} - development files
${phongshading_deb_about}
This package contains the headers, the CMake package
(find_package(PhongShading) gives PhongShading::Filters, ::Rendering,
::Core and ::Raster), the static VTK-free cores, the VTK wrapping
hierarchy files and the links to the shared libraries.")

if (PHONGSHADING_WRAP_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
  # The extension modules are built for this Python minor release, over ParaView's vtkmodules.
  set(phongshading_python_depends "${phongshading_lib_depends}")
  if (PHONGSHADING_PYTHON_DIR MATCHES "python([0-9]+)\\.([0-9]+)")
    math(EXPR phongshading_py_minor_next "${CMAKE_MATCH_2} + 1")
    list(APPEND phongshading_python_depends "python3 (>= ${CMAKE_MATCH_1}.${CMAKE_MATCH_2}~)"
      "python3 (<< ${CMAKE_MATCH_1}.${phongshading_py_minor_next})")
  endif ()
  if (PHONGSHADING_USE_PARAVIEW)
    list(APPEND phongshading_python_depends python3-paraview)
  endif ()
  string(REPLACE ";" ", " CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "${phongshading_python_depends}")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME "python3-phongshading")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION "python")
  # Byte-compiled on install, cleaned on removal (py3compile/py3clean, as dh_python3 does).
  set(CPACK_DEBIAN_PYTHON_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_LIST_DIR}/deb/postinst"
    "${CMAKE_CURRENT_LIST_DIR}/deb/prerm")
  set(CPACK_DEBIAN_PYTHON_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY} - Python 3 package
${phongshading_deb_about}
This package contains the Python 3 package phongshading (import
phongshading): the PhongShading VTK classes, wrapped beside ParaView's
vtkmodules.")
endif ()

if (PHONGSHADING_USE_PARAVIEW)
  list(APPEND CPACK_COMPONENTS_ALL plugin)
  set(CPACK_DEBIAN_PLUGIN_PACKAGE_NAME "paraview-plugin-phongshading")
  set(CPACK_DEBIAN_PLUGIN_PACKAGE_SECTION "science")
  set(CPACK_DEBIAN_PLUGIN_PACKAGE_DEPENDS "${phongshading_lib_depends}")
  set(CPACK_DEBIAN_PLUGIN_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY} - ParaView plugin
${phongshading_deb_about}
This package contains the plugin PhongShading for ParaView ${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}: the
Phong Normals, Phong Intensity and Phong Software Image filters, the
Phong Colors representation and the Software Phong render view.")
endif ()

set(CPACK_DEBIAN_PHONGSHADE_PACKAGE_NAME "phongshade")
set(CPACK_DEBIAN_PHONGSHADE_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PHONGSHADE_PACKAGE_DEPENDS "${phongshading_lib_depends}")
set(CPACK_DEBIAN_PHONGSHADE_DESCRIPTION "Phong shading error-against-run-time report
phongshade renders a built-in scene (a sphere and a torus, two lights)
or a mesh with every shading method of PhongShading and of VTK over a
sweep of tessellation levels, compares each image pixel by pixel with
the analytic ray-cast truth, and writes the report (Markdown, CSV and
figures).")

# What the layout script needs to know: where things are staged and where Debian wants them.
if (NOT CMAKE_LIBRARY_ARCHITECTURE)
  set(CMAKE_LIBRARY_ARCHITECTURE "x86_64-linux-gnu")
endif ()
set(CPACK_PHONGSHADING_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
set(CPACK_PHONGSHADING_MULTIARCH "${CMAKE_LIBRARY_ARCHITECTURE}")
set(CPACK_PHONGSHADING_PYTHON_DIR "${PHONGSHADING_PYTHON_DIR}")
set(CPACK_PHONGSHADING_DEB_PYTHON_DIR "lib/python3/dist-packages")
set(CPACK_PHONGSHADING_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/paraview-plugins/PhongShading")
set(CPACK_PHONGSHADING_DEB_PLUGIN_DIR
  "lib/${CMAKE_LIBRARY_ARCHITECTURE}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/PhongShading")
set(CPACK_PHONGSHADING_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
set(CPACK_PHONGSHADING_VERSION "${PROJECT_VERSION}")
set(CPACK_PHONGSHADING_LIB_PACKAGE "${phongshading_lib_package}")
set(CPACK_PRE_BUILD_SCRIPTS "${CMAKE_CURRENT_LIST_DIR}/PhongShadingDebLayout.cmake")
include(CPack)
