# SPDX-License-Identifier: BSD-3-Clause
# ParaView-only: built (shared, wrapped in Python) with the top-level modules when ParaView is.
vtk_module_add_module(PhongShading::ParaViewView
  CLASSES vtkPhongSoftwareRenderView)
