# The decomposition layer: the partition and the halo against brute force (one process),
# and the MPI layer under mpirun with 2 and 3 ranks, one thread a rank.
add_executable(decomposition_tests ../main.cpp test_tile_partition.cpp test_halo_plan.cpp)
target_link_libraries(decomposition_tests PRIVATE deltasph_partition Catch2::Catch2)
catch_discover_tests(decomposition_tests TEST_PREFIX "decomposition: ")

# The layer as a build without MPI has it: its sources compiled again without DELTASPH_MPI.
add_executable(decomposition_one_rank_tests ../main.cpp test_one_rank.cpp
  ${PROJECT_SOURCE_DIR}/decomposition/mpi_session.cpp
  ${PROJECT_SOURCE_DIR}/decomposition/row_exchange.cpp
  ${PROJECT_SOURCE_DIR}/decomposition/tile_reduction.cpp)
target_link_libraries(decomposition_one_rank_tests PRIVATE deltasph_partition Catch2::Catch2)
catch_discover_tests(decomposition_one_rank_tests TEST_PREFIX "decomposition, no MPI: ")

if(DELTASPH_HAVE_MPI)
  add_executable(decomposition_mpi_tests mpi_main.cpp test_distributed_pass.cpp
                                         test_distributed_rhs.cpp test_distributed_run.cpp
                                         test_distributed_bodies.cpp)
  target_link_libraries(decomposition_mpi_tests PRIVATE deltasph_decomposition deltasph_io
                                                        deltasph_geometry Catch2::Catch2)
  target_compile_definitions(decomposition_mpi_tests PRIVATE
                             DELTASPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(ranks 2 3)
    add_test(NAME "decomposition: MPI, ${ranks} ranks"
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root
                     ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:decomposition_mpi_tests>)
    set_tests_properties("decomposition: MPI, ${ranks} ranks" PROPERTIES
      TIMEOUT 300 PROCESSORS 2 ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
endif()
