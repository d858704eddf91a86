# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

# Core tests link no VTK (TTK's examples/c++ spirit): the equation and the kernels alone.
add_executable(TestCore Cxx/TestPhongLighting.cxx Cxx/TestMeshNormals.cxx Cxx/TestRasterizer.cxx
  Cxx/TestBackFaceCones.cxx Cxx/TestProjection.cxx Cxx/TestTinyTriangles.cxx
  Cxx/TestLanes.cxx Cxx/TestBoundaryFans.cxx Cxx/TestLightCulling.cxx)
target_link_libraries(TestCore PRIVATE PhongShading::Core PhongShading::Raster OpenMeshCore TBB::tbb GTest::gtest_main)
gtest_discover_tests(TestCore TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# Distributed lights (sphere, rectangle) against a long-double quadrature of their own.
add_executable(TestLightShapes Cxx/TestLightShapes.cxx Cxx/TestLightShapeLimits.cxx
  Cxx/TestLightShapeBound.cxx)
target_link_libraries(TestLightShapes PRIVATE PhongShading::Core GTest::gtest_main)
gtest_discover_tests(TestLightShapes TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

add_executable(TestFilters Cxx/TestFilters.cxx Cxx/TestFiltersPipeline.cxx
  Cxx/TestFiltersCulling.cxx Cxx/TestFilterLightShapes.cxx)
target_link_libraries(TestFilters PRIVATE PhongShading::Filters PhongShading::Core
  VTK::FiltersSources VTK::FiltersCore VTK::FiltersGeneral VTK::CommonComputationalGeometry
  GTest::gtest_main)
gtest_discover_tests(TestFilters TEST_PREFIX "filters." DISCOVERY_TIMEOUT 60)

# The software pass: against VTK's OpenGL lighting and against baselines (renders).
add_executable(TestSoftwarePass Cxx/TestSoftwarePass.cxx)
target_link_libraries(TestSoftwarePass PRIVATE PhongShading::Rendering VTK::RenderingOpenGL2
  VTK::TestingRendering VTK::FiltersSources VTK::FiltersCore VTK::IOImage VTK::RenderingFreeType
  VTK::InteractionStyle TBB::tbb GTest::gtest_main)
target_compile_definitions(TestSoftwarePass PRIVATE
  PHONGSHADING_BASELINE_DIR="${PROJECT_SOURCE_DIR}/Data/Baseline"
  PHONGSHADING_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
vtk_module_autoinit(TARGETS TestSoftwarePass MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)
gtest_discover_tests(TestSoftwarePass TEST_PREFIX "pass." DISCOVERY_TIMEOUT 60)

# Distributed lights in the pass: per pixel against the core's reference and the filter.
add_executable(TestPassLightShapes Cxx/TestPassLightShapes.cxx)
target_link_libraries(TestPassLightShapes PRIVATE PhongShading::Rendering PhongShading::Filters
  VTK::RenderingOpenGL2 VTK::FiltersSources VTK::FiltersCore TBB::tbb GTest::gtest_main)
vtk_module_autoinit(TARGETS TestPassLightShapes MODULES VTK::RenderingOpenGL2)
gtest_discover_tests(TestPassLightShapes TEST_PREFIX "pass.shapes." DISCOVERY_TIMEOUT 60)

# What VTK draws for the pass (volumes, image slices, splats, glyphs), against VTK's own image.
add_executable(TestPassVTKProps Cxx/TestPassVTKProps.cxx)
target_link_libraries(TestPassVTKProps PRIVATE PhongShading::Rendering VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::RenderingAnnotation VTK::ImagingCore VTK::FiltersSources
  VTK::IOImage VTK::RenderingFreeType GTest::gtest_main)
vtk_module_autoinit(TARGETS TestPassVTKProps MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::RenderingFreeType)
gtest_discover_tests(TestPassVTKProps TEST_PREFIX "pass." DISCOVERY_TIMEOUT 60)

# What the pass draws besides surfaces (assemblies, datasets, composite data, scalar colouring,
# culling, no lights, lines and points), each scene against VTK's own image.
add_executable(TestPassDraws Cxx/TestPassDraws.cxx Cxx/TestCellNormals.cxx)
target_link_libraries(TestPassDraws PRIVATE PhongShading::Rendering VTK::RenderingOpenGL2
  VTK::FiltersSources VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::IOImage
  VTK::RenderingFreeType VTK::InteractionStyle GTest::gtest_main)
vtk_module_autoinit(TARGETS TestPassDraws MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)
gtest_discover_tests(TestPassDraws TEST_PREFIX "pass.draws." DISCOVERY_TIMEOUT 60)

# Long sessions: the caches die with their data, never serve new data at a dead object's
# address, stay within the byte limit; two passes in two windows draw as each alone.
add_executable(TestPassCaches Cxx/TestPassCaches.cxx)
target_link_libraries(TestPassCaches PRIVATE PhongShading::Rendering PhongShading::Filters
  VTK::RenderingOpenGL2 VTK::FiltersSources VTK::FiltersCore VTK::IOImage VTK::InteractionStyle
  GTest::gtest_main)
vtk_module_autoinit(TARGETS TestPassCaches MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
gtest_discover_tests(TestPassCaches TEST_PREFIX "caches." DISCOVERY_TIMEOUT 60)

# The pass far from the origin and at extreme scales, VTK's per-fragment "Gouraud", non-finite
# points (the renderer on a window-less vtkRenderer; the pass's warning when there is X).
add_executable(TestPassPrecision Cxx/TestPassPrecision.cxx Cxx/TestLinePixels.cxx)
target_link_libraries(TestPassPrecision PRIVATE PhongShading::Rendering VTK::RenderingOpenGL2
  VTK::FiltersSources VTK::FiltersCore VTK::InteractionStyle TBB::tbb GTest::gtest_main)
vtk_module_autoinit(TARGETS TestPassPrecision MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
gtest_discover_tests(TestPassPrecision TEST_PREFIX "pass." DISCOVERY_TIMEOUT 60)

# ADAPTIVE's bound against the true |Gouraud - Phong| of one triangle (long double, VTK-free),
# and the geometry of its parts.
add_executable(TestAdaptiveBound Cxx/TestAdaptiveBound.cxx)
target_include_directories(TestAdaptiveBound PRIVATE ${PROJECT_SOURCE_DIR}/Rendering
  ${PROJECT_SOURCE_DIR}/Rendering/Core)
target_link_libraries(TestAdaptiveBound PRIVATE PhongShading::Core PhongShading::Raster TBB::tbb
  GTest::gtest_main)
gtest_discover_tests(TestAdaptiveBound TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# ADAPTIVE shading against PHONG over random scenes (window-less renderer; the pass with X).
add_executable(TestAdaptiveShading Cxx/TestAdaptiveShading.cxx)
target_link_libraries(TestAdaptiveShading PRIVATE PhongShading::Rendering VTK::RenderingOpenGL2
  VTK::FiltersSources VTK::InteractionStyle TBB::tbb GTest::gtest_main)
vtk_module_autoinit(TARGETS TestAdaptiveShading MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
gtest_discover_tests(TestAdaptiveShading TEST_PREFIX "pass." DISCOVERY_TIMEOUT 60)

# The extreme-case suite: the core in double against long double, the float pass against the
# double core, each within its bound from conditioning; writes the table (docs/extreme-cases.md).
add_executable(TestExtremeCases Cxx/TestExtremeCore.cxx Cxx/TestExtremePass.cxx Cxx/TestExtremeMain.cxx)
target_link_libraries(TestExtremeCases PRIVATE PhongShading::Rendering PhongShading::Core
  VTK::RenderingOpenGL2 VTK::InteractionStyle TBB::tbb GTest::gtest)
vtk_module_autoinit(TARGETS TestExtremeCases MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
gtest_discover_tests(TestExtremeCases TEST_PREFIX "extreme." DISCOVERY_TIMEOUT 60 PROPERTIES
  ENVIRONMENT "PHONGSHADING_EXTREME_TABLE=${CMAKE_BINARY_DIR}/Testing/Temporary/extreme-cases.md")

# Bad input at every C++ entry point (filters, image filter, pass): an error or a defined result;
# writes the matrix (docs/bad-input.md).
add_executable(TestBadInput Cxx/TestBadInput.cxx)
target_link_libraries(TestBadInput PRIVATE PhongShading::Rendering PhongShading::Filters
  PhongShading::Core VTK::RenderingOpenGL2 VTK::FiltersSources VTK::FiltersCore
  VTK::FiltersGeneral VTK::CommonComputationalGeometry VTK::InteractionStyle GTest::gtest)
vtk_module_autoinit(TARGETS TestBadInput MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
gtest_discover_tests(TestBadInput TEST_PREFIX "badinput." DISCOVERY_TIMEOUT 60 PROPERTIES
  ENVIRONMENT "PHONGSHADING_BAD_INPUT_TABLE=${CMAKE_BINARY_DIR}/Testing/Temporary/bad-input.md")

if (PHONGSHADING_WRAP_PYTHON)
  find_program(PHONGSHADING_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME python.unittest
    COMMAND ${PHONGSHADING_SYSTEM_PYTHON} -m unittest -v test_filters test_pass
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/Python)
  set_tests_properties(python.unittest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PHONGSHADING_PYTHON_DIR};PHONGSHADING_DATA=${PROJECT_SOURCE_DIR}/Data")
endif ()

# Every Python block of the README and docs/ runs as written (pvpython for paraview.simple).
if (PHONGSHADING_WRAP_PYTHON)
  find_program(PHONGSHADING_PVPYTHON_README pvpython)
  add_test(NAME docs.readme
    COMMAND ${PHONGSHADING_SYSTEM_PYTHON} -m unittest -v test_readme
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/Python)
  set_tests_properties(docs.readme PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PHONGSHADING_SOURCE=${PROJECT_SOURCE_DIR};PHONGSHADING_BUILD=${CMAKE_BINARY_DIR};PHONGSHADING_PYTHONPATH=${CMAKE_BINARY_DIR}/${PHONGSHADING_PYTHON_DIR};PVPYTHON=$<$<BOOL:${PHONGSHADING_PVPYTHON_README}>:${PHONGSHADING_PVPYTHON_README}>")
endif ()

add_subdirectory(Benchmark)

# The main job end to end: the report on a tiny sweep, a mesh file, the options and bad input
# (renders: the test command runs ctest under xvfb-run). Debian's python3 for vtkmodules.
find_program(PHONGSHADING_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME app.report
  COMMAND ${PHONGSHADING_SYSTEM_PYTHON3} -m unittest -v test_report
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/Report)
set_tests_properties(app.report PROPERTIES TIMEOUT 600 ENVIRONMENT
  "PHONGSHADE=$<TARGET_FILE:phongshade>;REPORT_TMP=${CMAKE_BINARY_DIR}/Testing/Temporary/report")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/Testing/Temporary/report)

# The report's VTK-free parts: the ray-cast truth and the image metrics.
add_executable(TestReport Cxx/TestAnalyticTruth.cxx Cxx/TestAnalyticTorus.cxx Cxx/TestImageMetrics.cxx
  Cxx/TestAreaTruth.cxx)
target_link_libraries(TestReport PRIVATE phongshade_truth GTest::gtest_main)
gtest_discover_tests(TestReport TEST_PREFIX "report." DISCOVERY_TIMEOUT 60)

# ParaView: the plugin from pvpython, pvbatch (render, MPI) and the GUI.
if (PHONGSHADING_USE_PARAVIEW AND PHONGSHADING_WRAP_PYTHON)
  find_program(PHONGSHADING_PVPYTHON pvpython REQUIRED)
  find_program(PHONGSHADING_PVBATCH pvbatch REQUIRED)
  find_program(PHONGSHADING_PARAVIEW paraview)
  find_program(PHONGSHADING_MPIRUN mpirun)
  find_program(PHONGSHADING_PVSERVER pvserver)
  set(pv_dir "${CMAKE_CURRENT_SOURCE_DIR}/ParaView")
  set(pv_env "PYTHONPATH=${CMAKE_BINARY_DIR}/${PHONGSHADING_PYTHON_DIR}")
  add_test(NAME paraview.pvpython
    COMMAND ${PHONGSHADING_PVPYTHON} ${pv_dir}/test_plugin.py $<TARGET_FILE:PhongShading>)
  add_test(NAME paraview.pvbatch.render
    COMMAND ${PHONGSHADING_PVBATCH} ${pv_dir}/render_plugin.py $<TARGET_FILE:PhongShading>
      ${PROJECT_SOURCE_DIR}/Data/Baseline/ParaView_PhongIntensity.png
      ${CMAKE_BINARY_DIR}/Testing/Temporary/ParaView_PhongIntensity.png)
  set_tests_properties(paraview.pvpython paraview.pvbatch.render PROPERTIES ENVIRONMENT "${pv_env}")
  # The Software Phong view against ParaView's Render View (serial), then composited over 2 and
  # 3 ranks against the serial images (below, with MPI).
  set(view_images ${CMAKE_BINARY_DIR}/Testing/Temporary/view)
  file(MAKE_DIRECTORY ${view_images})
  add_test(NAME paraview.view.serial
    COMMAND ${PHONGSHADING_PVBATCH} ${pv_dir}/view_vs_renderview.py $<TARGET_FILE:PhongShading>)
  # run.sh bench's view benchmark, small (it prints its tables; a smoke run, no timing asserted).
  add_test(NAME paraview.bench.view
    COMMAND ${PHONGSHADING_PVBATCH} ${PROJECT_SOURCE_DIR}/Testing/Benchmark/bench_view.py
      $<TARGET_FILE:PhongShading> --triangles 20000 --frames 3 --size 320x240)
  set_tests_properties(paraview.bench.view PROPERTIES ENVIRONMENT "${pv_env}")
  set_tests_properties(paraview.view.serial PROPERTIES FIXTURES_SETUP view_serial
    ENVIRONMENT "${pv_env};PHONGSHADING_VIEW_IMAGES=${view_images}")
  if (PHONGSHADING_PARAVIEW)
    add_test(NAME paraview.gui
      COMMAND ${pv_dir}/run_gui.sh ${PHONGSHADING_PARAVIEW} $<TARGET_FILE_DIR:PhongShading>
        ${pv_dir}/gui_test.py ${CMAKE_BINARY_DIR}/Testing/Temporary/gui)
    # The Software Phong view in the GUI: split with a Render View, cameras linked, a state
    # file saved and loaded (its split screenshot is docs/software-phong-view.png).
    add_test(NAME paraview.gui.view
      COMMAND ${pv_dir}/run_gui.sh ${PHONGSHADING_PARAVIEW} $<TARGET_FILE_DIR:PhongShading>
        ${pv_dir}/gui_view_test.py ${CMAKE_BINARY_DIR}/Testing/Temporary/gui-view)
    set_tests_properties(paraview.gui.view PROPERTIES ENVIRONMENT "${pv_env}")
  endif ()
  if (PHONGSHADING_MPIRUN AND PHONGSHADING_PVSERVER)
    # As root, OpenMPI wants --allow-run-as-root; two ranks on two cores may need --oversubscribe.
    # paraview.mpi.ghosts: a ghost-aware source (no exchange); paraview.mpi.pipelines: ParaView's
    # own pipelines, no ghost cells (boundary exchange), and Phong Software Image.
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/Testing/Temporary/mpi)
    foreach (ranks IN ITEMS 2 3)
      add_test(NAME paraview.mpi.ghosts.np${ranks}
        COMMAND ${PHONGSHADING_MPIRUN} --allow-run-as-root --oversubscribe -np ${ranks} -x PYTHONPATH
          ${PHONGSHADING_PVBATCH} --mpi ${pv_dir}/mpi_plugin.py $<TARGET_FILE:PhongShading>)
      add_test(NAME paraview.mpi.pipelines.np${ranks}
        COMMAND ${PHONGSHADING_MPIRUN} --allow-run-as-root --oversubscribe -np ${ranks} -x PYTHONPATH
          ${PHONGSHADING_PVBATCH} --mpi ${pv_dir}/mpi_pipelines.py $<TARGET_FILE:PhongShading>
          ${CMAKE_BINARY_DIR}/Testing/Temporary/mpi)
      set_tests_properties(paraview.mpi.ghosts.np${ranks} paraview.mpi.pipelines.np${ranks}
        PROPERTIES ENVIRONMENT "${pv_env}" TIMEOUT 300 PROCESSORS ${ranks})
      add_test(NAME paraview.view.mpi.np${ranks}
        COMMAND ${PHONGSHADING_MPIRUN} --allow-run-as-root --oversubscribe -np ${ranks} -x PYTHONPATH
          -x PHONGSHADING_VIEW_IMAGES ${PHONGSHADING_PVBATCH} --mpi ${pv_dir}/view_vs_renderview.py
          $<TARGET_FILE:PhongShading> ${view_images})
      # pvserver under MPI with a pvpython client (loopback): each server rank's piece.
      add_test(NAME paraview.view.cs.np${ranks}
        COMMAND ${pv_dir}/run_client_server.sh ${PHONGSHADING_MPIRUN} ${ranks}
          ${PHONGSHADING_PVSERVER} ${PHONGSHADING_PVPYTHON} ${pv_dir}/view_client_server.py
          $<TARGET_FILE:PhongShading> ${view_images})
      set_tests_properties(paraview.view.mpi.np${ranks} paraview.view.cs.np${ranks}
        PROPERTIES FIXTURES_REQUIRED view_serial
        ENVIRONMENT "${pv_env};PHONGSHADING_VIEW_IMAGES=${view_images}" TIMEOUT 300
        PROCESSORS ${ranks})
    endforeach ()
  endif ()
  # Two ParaView processes started together on one X server sometimes fail to connect to it
  # ("bad X server connection", 4 of 8 runs of these two tests side by side under load; never
  # with the C++ render tests): ParaView's tests run one at a time. (Run one at a time, each is
  # often the X server's only client: run.sh starts Xvfb with -noreset, since a client that
  # connects while the server resets after its last client fails the same way.)
  get_property(pv_tests DIRECTORY PROPERTY TESTS)
  list(FILTER pv_tests INCLUDE REGEX "^(paraview\\.|docs\\.readme$)")
  set_tests_properties(${pv_tests} PROPERTIES RESOURCE_LOCK paraview)
endif ()

# Soak (Testing/Soak/README.md), short: a new dataset every frame with camera, light, colouring
# and shading changes, resident memory after the warm-up may grow at most 5%: the pass, Phong
# Software Image and the intensity filter (soak.vtk), the Software Phong view in pvbatch
# (soak.view.pvbatch) and in `mpirun -np 2 pvserver` with a pvpython client (soak.view.cs).
# run.sh soak runs them for 10,000 frames each.
if (PHONGSHADING_WRAP_PYTHON)
  set(soak_dir "${CMAKE_CURRENT_SOURCE_DIR}/Soak")
  set(soak_env "PYTHONPATH=${CMAKE_BINARY_DIR}/${PHONGSHADING_PYTHON_DIR}")
  add_test(NAME soak.vtk
    COMMAND ${PHONGSHADING_SYSTEM_PYTHON3} ${soak_dir}/soak_vtk.py --frames 200)
  set_tests_properties(soak.vtk PROPERTIES ENVIRONMENT "${soak_env}" TIMEOUT 300 LABELS soak)
  if (PHONGSHADING_USE_PARAVIEW)
    add_test(NAME soak.view.pvbatch
      COMMAND ${PHONGSHADING_PVBATCH} ${soak_dir}/soak_view.py $<TARGET_FILE:PhongShading>
        --frames 200)
    set(soak_tests soak.view.pvbatch)
    if (PHONGSHADING_MPIRUN AND PHONGSHADING_PVSERVER)
      add_test(NAME soak.view.cs
        COMMAND ${soak_dir}/run_soak_cs.sh ${PHONGSHADING_MPIRUN} 2 ${PHONGSHADING_PVSERVER}
          ${PHONGSHADING_PVPYTHON} $<TARGET_FILE:PhongShading> --frames 120)
      list(APPEND soak_tests soak.view.cs)
      set_tests_properties(soak.view.cs PROPERTIES PROCESSORS 2)
    endif ()
    # One ParaView process at a time on the X server (as the paraview.* tests above).
    set_tests_properties(${soak_tests} PROPERTIES ENVIRONMENT "${soak_env}" TIMEOUT 300
      LABELS soak RESOURCE_LOCK paraview)
  endif ()
endif ()

# Installed, away from the build tree: cmake --install into a temporary prefix (install.tree)
# and the Debian package extracted into a temporary root (install.deb, ParaView builds): the
# installed phongshade, Python package and plugin (pvpython and the GUI), and Examples/Consumer
# built against the installed CMake package. Testing/Install/check_install.sh says what is run.
find_program(PHONGSHADING_PVPYTHON pvpython)
find_program(PHONGSHADING_PARAVIEW paraview)
find_program(PHONGSHADING_DPKG_DEB dpkg-deb)
set(install_env
  "CMAKE=${CMAKE_COMMAND}" "CPACK=${CMAKE_CPACK_COMMAND}" "BUILD_TYPE=${CMAKE_BUILD_TYPE}"
  "USE_PARAVIEW=${PHONGSHADING_USE_PARAVIEW}" "WRAP_PYTHON=${PHONGSHADING_WRAP_PYTHON}"
  "LIBDIR=${CMAKE_INSTALL_LIBDIR}" "PYTHON_DIR=${PHONGSHADING_PYTHON_DIR}"
  "PLUGIN_DIR=${CMAKE_INSTALL_LIBDIR}/paraview-plugins/PhongShading"
  "PVPYTHON=${PHONGSHADING_PVPYTHON}" "PARAVIEW=$<$<BOOL:${PHONGSHADING_PARAVIEW}>:${PHONGSHADING_PARAVIEW}>"
  "VTK_DIR=${VTK_DIR}" "CXX_FLAGS=${CMAKE_CXX_FLAGS}")
add_test(NAME install.tree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/Install/check_install.sh tree ${CMAKE_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/Testing/Temporary/install-tree)
set_tests_properties(install.tree PROPERTIES ENVIRONMENT "${install_env}" TIMEOUT 900)
if (PHONGSHADING_USE_PARAVIEW AND PHONGSHADING_WRAP_PYTHON AND PHONGSHADING_DPKG_DEB)
  add_test(NAME install.deb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/Install/check_install.sh deb ${CMAKE_BINARY_DIR}
      ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/Testing/Temporary/install-deb)
  set_tests_properties(install.deb PROPERTIES ENVIRONMENT "${install_env}" TIMEOUT 900)
endif ()

# libFuzzer targets, in a separate clang configuration (Testing/Fuzz/CMakeLists.txt says how).
option(PHONGSHADING_FUZZ "Build the libFuzzer targets (clang)" OFF)
if (PHONGSHADING_FUZZ)
  add_subdirectory(Fuzz)
endif ()
