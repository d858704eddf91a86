# SPDX-License-Identifier: BSD-3-Clause
# Built into the plugin library itself: ParaView-only code, nothing of it is installed. The
# representation (server side) and its proxy (client side: the display's colouring follows it).
vtk_module_add_module(PhongShading::ParaViewRepresentation
  FORCE_STATIC NO_INSTALL
  CLASSES vtkPhongColorRepresentation vtkSMPhongColorRepresentationProxy)
