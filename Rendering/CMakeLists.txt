# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkPhongImageDifference
  vtkPhongOffscreenWindows
  vtkPhongSoftwareImageFilter
  vtkSoftwarePhongPass)
# The CPU renderer behind the pass: plain C++, installed, not wrapped.
set(nowrap_classes
  vtkPhongSoftwareRenderer)

# Internal to the CPU renderer: the caches kept between frames and the shading of a draw (not installed).
set(private_headers
  vtkPhongActorDraw.h
  vtkPhongAdaptiveBound.h
  vtkPhongAdaptiveRefinement.h
  vtkPhongDrawList.h
  vtkPhongFrameLights.h
  vtkPhongImageCompositing.h
  vtkPhongBlockLights.h
  vtkPhongMeshCache.h
  vtkPhongObjectCache.h
  vtkPhongPassLightShapes.h
  vtkPhongPassShading.h
  vtkPhongPrimitiveDraw.h
  vtkPhongSceneCaches.h
  vtkPhongSurfaceEdges.h
  vtkPhongSurfaceSetup.h
  vtkPhongTranslucency.h)

vtk_module_add_module(PhongShading::Rendering
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  SOURCES vtkPhongActorDraw.cxx vtkPhongAdaptiveDecision.cxx vtkPhongDrawList.cxx vtkPhongMeshCache.cxx
    vtkPhongPrimitiveDraw.cxx vtkPhongTranslucency.cxx vtkPhongBlockLights.cxx
    vtkPhongSurfaceEdges.cxx vtkPhongSurfaceSetup.cxx vtkPhongImageCompositing.cxx vtkPhongSceneCaches.cxx
    vtkPhongFrameLights.cxx vtkPhongPassLightShapes.cxx vtkSoftwarePhongPassPrint.cxx
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(PhongShading::Rendering PUBLIC PhongShading::Raster PRIVATE TBB::tbb)
# Installed next to libphongshadingFilters, which it needs: VTK >= 9.2 gives module libraries the
# run path $ORIGIN, 9.1 none (installed outside the linker's path, Filters would not be found).
vtk_module_set_properties(PhongShading::Rendering INSTALL_RPATH "$ORIGIN")
find_package(X11 QUIET)
if (X11_FOUND)
  vtk_module_link(PhongShading::Rendering PRIVATE X11::X11)
endif ()
