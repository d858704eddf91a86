# Benchmarks print tables; the ctest entry only runs the smallest size once (a smoke test).
add_executable(BenchNormals BenchNormals.cxx)
target_link_libraries(BenchNormals PRIVATE PhongShading::Filters VTK::FiltersCore
  VTK::FiltersSources OpenMeshCore TBB::tbb)
add_test(NAME benchmark.normals.smoke COMMAND BenchNormals --quick)
