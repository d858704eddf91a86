# Built into the plugin library itself: ParaView-only code, nothing of it is installed.
vtk_module_add_module(PhongShading::ParaViewRepresentation
  FORCE_STATIC NO_INSTALL
  CLASSES vtkPhongColorRepresentation)
