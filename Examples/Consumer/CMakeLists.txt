# SPDX-License-Identifier: BSD-3-Clause
# A downstream project: PhongShading as an installed package.
#   cmake -S Examples/Consumer -B b -DCMAKE_PREFIX_PATH=<PhongShading prefix>   (and, for a
#   standalone-VTK PhongShading, -DVTK_DIR=<its VTK>); cmake --build b; b/shade_sphere
cmake_minimum_required(VERSION 3.16)
project(PhongShadingConsumer LANGUAGES C CXX)

find_package(PhongShading 0.1 REQUIRED)  # brings VTK (ParaView's or standalone), OpenMesh, glm, TBB
find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingCore RenderingOpenGL2)

add_executable(shade_sphere shade_sphere.cxx)
target_link_libraries(shade_sphere PRIVATE PhongShading::Filters PhongShading::Rendering
  PhongShading::Core VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS shade_sphere MODULES VTK::RenderingOpenGL2)
