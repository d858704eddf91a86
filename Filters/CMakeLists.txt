set(classes
  vtkOpenMeshNormals
  vtkPhongIntensityFilter)
# Plain C++ helpers shared with Rendering: installed, not wrapped.
set(nowrap_classes
  vtkPhongFaceSet
  vtkPhongScene)

vtk_module_add_module(PhongShading::Filters
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(PhongShading::Filters PUBLIC PhongShading::Core PRIVATE TBB::tbb)
