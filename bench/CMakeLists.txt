# Benchmarks: print figures, assert nothing.
add_executable(deltasph-bench deltasph_bench.cpp case_bench.cpp)
target_link_libraries(deltasph-bench PRIVATE deltasph_io deltasph_geometry deltasph_core)
if(TARGET deltasph_decomposition)
  target_link_libraries(deltasph-bench PRIVATE deltasph_decomposition)
  target_compile_definitions(deltasph-bench PRIVATE DELTASPH_MPI=1)
endif()
