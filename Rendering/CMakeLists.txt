set(classes
  vtkPhongImageDifference)

vtk_module_add_module(PhongShading::Rendering
  CLASSES ${classes})

