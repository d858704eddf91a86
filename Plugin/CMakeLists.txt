# The ParaView plugin: server-manager XML describing the PhongShading VTK filters (no logic
# here; the modules are built by the top-level vtk_module_build and only wrapped here).
paraview_add_plugin(PhongShading
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES PhongShading::Filters PhongShading::Rendering
  SERVER_MANAGER_XML PhongNormals.xml PhongIntensity.xml
  XML_DOCUMENTATION OFF)
