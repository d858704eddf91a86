# SPDX-License-Identifier: BSD-3-Clause
# Python wrapping of the PhongShading VTK modules: a package `phongshading` next to VTK's
# `vtkmodules`, importable with PYTHONPATH=<build>/<PHONGSHADING_PYTHON_DIR>.
if (NOT TARGET VTK::WrappingPythonCore)
  message(FATAL_ERROR "PHONGSHADING_WRAP_PYTHON needs a VTK built with Python wrapping.")
endif ()
vtk_module_python_default_destination(PHONGSHADING_PYTHON_DIR)
# The folder follows the VTK found (ParaView's: lib/python3.11/site-packages; Debian's VTK 9.1:
# lib/python3/dist-packages), so say where it is.
message(STATUS "PhongShading: Python package in ${CMAKE_BINARY_DIR}/${PHONGSHADING_PYTHON_DIR} (PYTHONPATH)")
vtk_module_wrap_python(
  MODULES ${phongshading_modules}
  TARGET PhongShading::Python
  WRAPPED_MODULES phongshading_wrapped_modules
  PYTHON_PACKAGE phongshading
  MODULE_DESTINATION "${PHONGSHADING_PYTHON_DIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PhongShading"
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)
# VTK generates no __init__.py: ours re-exports every wrapped class.
configure_file("${CMAKE_CURRENT_LIST_DIR}/phongshading__init__.py"
  "${CMAKE_BINARY_DIR}/${PHONGSHADING_PYTHON_DIR}/phongshading/__init__.py" COPYONLY)
install(FILES "${CMAKE_BINARY_DIR}/${PHONGSHADING_PYTHON_DIR}/phongshading/__init__.py"
  DESTINATION "${PHONGSHADING_PYTHON_DIR}/phongshading" COMPONENT python)
