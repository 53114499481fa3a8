# Benchmarks: print figures, assert nothing.
add_executable(deltasph-bench deltasph_bench.cpp case_bench.cpp)
target_link_libraries(deltasph-bench PRIVATE deltasph_run_case deltasph_io deltasph_geometry
                                             deltasph_core)
target_link_libraries(deltasph-bench PRIVATE deltasph_decomposition)
