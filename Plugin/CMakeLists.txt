# The ParaView plugin: server-manager XML describing the PhongShading VTK filters (no logic
# here; the modules are built by the top-level vtk_module_build and only wrapped here).
# Property blocks shared by several proxies are written once and substituted at configure
# time (TTK's ${DEBUG_WIDGETS} pattern).
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/LightProperties.xml" PHONG_LIGHT_PROPERTIES)
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/MaterialProperties.xml" PHONG_MATERIAL_PROPERTIES)
set(xmls "${CMAKE_CURRENT_SOURCE_DIR}/PhongNormals.xml")
foreach (proxy IN ITEMS PhongIntensity PhongSoftwareImage)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${proxy}.xml.in"
    "${CMAKE_CURRENT_BINARY_DIR}/${proxy}.xml" @ONLY)
  list(APPEND xmls "${CMAKE_CURRENT_BINARY_DIR}/${proxy}.xml")
endforeach ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/LightProperties.xml" "${CMAKE_CURRENT_SOURCE_DIR}/MaterialProperties.xml")

paraview_add_plugin(PhongShading
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES PhongShading::Filters PhongShading::Rendering
  SERVER_MANAGER_XML ${xmls}
  XML_DOCUMENTATION OFF)
