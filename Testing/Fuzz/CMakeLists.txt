# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets (clang only; Testing/Fuzz/README.md): configure the project with
#   -DCMAKE_CXX_COMPILER=clang++-14 -DPHONGSHADING_FUZZ=ON
#   -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
# so the project's own code is instrumented (VTK's libraries, built with GCC, are not), and
# build the targets FuzzShade FuzzLightShapes FuzzRasterizer FuzzPolyData. run.sh test does, with a short run
# of each over its seed corpus (corpus/<target>/).
set(fuzz_sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
set(fuzz_testing_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Cxx") # the shared references

add_executable(FuzzShade FuzzShade.cxx)
target_link_libraries(FuzzShade PRIVATE PhongShading::Core)

add_executable(FuzzRasterizer FuzzRasterizer.cxx)
target_link_libraries(FuzzRasterizer PRIVATE PhongShading::Raster TBB::tbb)

add_executable(FuzzLightShapes FuzzLightShapes.cxx)
target_link_libraries(FuzzLightShapes PRIVATE PhongShading::Core)

add_executable(FuzzPolyData FuzzPolyData.cxx)
target_link_libraries(FuzzPolyData PRIVATE PhongShading::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel)

foreach (target IN ITEMS FuzzShade FuzzLightShapes FuzzRasterizer FuzzPolyData)
  target_include_directories(${target} PRIVATE ${fuzz_testing_dir})
  target_compile_options(${target} PRIVATE ${fuzz_sanitizers})
  target_link_options(${target} PRIVATE ${fuzz_sanitizers})
endforeach ()
