set(classes
  vtkPhongImageDifference
  vtkSoftwarePhongPass)
# The CPU renderer behind the pass: plain C++, installed, not wrapped.
set(nowrap_classes
  vtkPhongSoftwareRenderer)

vtk_module_add_module(PhongShading::Rendering
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(PhongShading::Rendering PUBLIC PhongShading::Raster PRIVATE TBB::tbb)
