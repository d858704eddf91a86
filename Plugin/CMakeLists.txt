# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: server-manager XML describing the PhongShading VTK filters (the modules
# are built by the top-level vtk_module_build and only wrapped here), and the "Phong Colors"
# representation (Representation/, ParaView-only, built into the plugin library).
# Property blocks shared by several proxies are written once and substituted at configure
# time (TTK's ${DEBUG_WIDGETS} pattern).
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/LightProperties.xml" PHONG_LIGHT_PROPERTIES)
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/MaterialProperties.xml" PHONG_MATERIAL_PROPERTIES)
set(xmls "${CMAKE_CURRENT_SOURCE_DIR}/PhongNormals.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/PhongColorRepresentation.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/SoftwarePhongView.xml")
foreach (proxy IN ITEMS PhongIntensity PhongSoftwareImage)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${proxy}.xml.in"
    "${CMAKE_CURRENT_BINARY_DIR}/${proxy}.xml" @ONLY)
  list(APPEND xmls "${CMAKE_CURRENT_BINARY_DIR}/${proxy}.xml")
endforeach ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/LightProperties.xml" "${CMAKE_CURRENT_SOURCE_DIR}/MaterialProperties.xml")

# The representation's module, compiled into the plugin (FORCE_STATIC, NO_INSTALL). Its own
# vtk_module_build: the PhongShading package name is the top-level modules'. (The view's
# module, View/, is built with the top-level modules: shared and wrapped in Python.)
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  REQUEST_MODULES PhongShading::ParaViewRepresentation
  PROVIDES_MODULES phongshading_representation_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES ${phongshading_representation_modules}
  PACKAGE PhongShadingParaViewRepresentation
  INSTALL_HEADERS OFF)

paraview_add_plugin(PhongShading
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  MODULES PhongShading::Filters PhongShading::Rendering PhongShading::ParaViewRepresentation
    PhongShading::ParaViewView
  SERVER_MANAGER_XML ${xmls}
  XML_DOCUMENTATION OFF)
# Relocatable: paraview_plugin_build gives $ORIGIN/../.. (<prefix>/lib/paraview-plugins/
# PhongShading -> <prefix>/lib). The .deb moves the plugin to ParaView's own plugin folder
# (/usr/lib/<multiarch>/paraview-5.11/plugins/PhongShading) and keeps only $ORIGIN/../../../..
# (cmake/PhongShadingDebLayout.cmake), so the run path has room for both.
set_property(TARGET PhongShading APPEND PROPERTY INSTALL_RPATH "$ORIGIN/../../../..")
