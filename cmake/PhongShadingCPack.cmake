# The Debian package: cpack -G DEB (run.sh package) in a ParaView build makes
# phongshading_<version>_amd64.deb for Debian 12 (ParaView 5.11, Python 3.11). The install tree
# is the one `cmake --install` writes, under /usr; PhongShadingDebLayout.cmake then moves the
# Python package and the plugin to where Debian's python3 and ParaView look for them.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "phongshading")
set(CPACK_PACKAGE_VENDOR "PhongShading")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Phong lighting for VTK and ParaView")
set(CPACK_PACKAGE_DESCRIPTION "VTK filters (OpenMesh normals; flat and Gouraud Phong
intensities), a software Phong render pass for any VTK scene, the ParaView 5.11
plugin (Phong Normals, Phong Intensity, Phong Software Image and the Phong
Colors representation), the Python package phongshading, the phongshade
error-against-run-time report, and the headers and CMake package
(find_package(PhongShading)) to build against them.")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(PHONGSHADING_DEB_MAINTAINER "PhongShading maintainers <maintainers@phongshading.invalid>"
  CACHE STRING "Maintainer field of the .deb")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${PHONGSHADING_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# Library dependencies from dpkg-shlibdeps: libopenmesh1, libtbb12, libx11-6, libc6, libstdc++6,
# libgcc-s1, and paraview pinned to the release built against (Debian's shlibs for ParaView).
# Added: this Python minor release (the extension modules are built for it), python3-paraview.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
# The ldconfig trigger (the libraries are in /usr/lib); byte-compile the Python package on
# install, clean it on removal (py3compile/py3clean, as dh_python3 would).
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_LIST_DIR}/deb/triggers"
  "${CMAKE_CURRENT_LIST_DIR}/deb/postinst" "${CMAKE_CURRENT_LIST_DIR}/deb/prerm")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(phongshading_deb_depends)
if (PHONGSHADING_WRAP_PYTHON AND PHONGSHADING_PYTHON_DIR MATCHES "python([0-9]+)\\.([0-9]+)")
  math(EXPR phongshading_py_minor_next "${CMAKE_MATCH_2} + 1")
  list(APPEND phongshading_deb_depends "python3 (>= ${CMAKE_MATCH_1}.${CMAKE_MATCH_2}~)"
    "python3 (<< ${CMAKE_MATCH_1}.${phongshading_py_minor_next})")
endif ()
if (PHONGSHADING_USE_PARAVIEW) # its vtkmodules, for the Python package
  list(APPEND phongshading_deb_depends "python3-paraview")
endif ()
string(REPLACE ";" ", " CPACK_DEBIAN_PACKAGE_DEPENDS "${phongshading_deb_depends}")

# Where the .deb puts what `cmake --install` puts under <prefix>/lib (see the layout script).
if (NOT CMAKE_LIBRARY_ARCHITECTURE)
  set(CMAKE_LIBRARY_ARCHITECTURE "x86_64-linux-gnu")
endif ()
set(CPACK_PHONGSHADING_PYTHON_DIR "${PHONGSHADING_PYTHON_DIR}")
set(CPACK_PHONGSHADING_DEB_PYTHON_DIR "lib/python3/dist-packages")
set(CPACK_PHONGSHADING_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/paraview-plugins/PhongShading")
set(CPACK_PHONGSHADING_DEB_PLUGIN_DIR
  "lib/${CMAKE_LIBRARY_ARCHITECTURE}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/PhongShading")
set(CPACK_PHONGSHADING_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
set(CPACK_PHONGSHADING_VERSION "${PROJECT_VERSION}")
set(CPACK_PRE_BUILD_SCRIPTS "${CMAKE_CURRENT_LIST_DIR}/PhongShadingDebLayout.cmake")
include(CPack)
