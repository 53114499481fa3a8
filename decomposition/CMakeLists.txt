# The domain decomposition: which rank owns which tiles of the neighbour grid and which
# cells each rank's halo holds (deltasph_partition, no MPI), and the MPI layer that moves
# particles between ranks and sums tile partials in a fixed order (deltasph_decomposition,
# the only library that calls MPI, in mpi_session.cpp alone). The pair physics, the neighbour loop and the
# integrator in src/ never call it.
add_library(deltasph_partition
  halo_plan.cpp
  order_keys.cpp
  tile_partition.cpp)
target_include_directories(deltasph_partition PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(deltasph_partition PUBLIC deltasph_core)

# Built with MPI where it is found; without, the same library for a job of one process
# (mpi_session.cpp, the one file that names MPI, picks by DELTASPH_MPI).
add_library(deltasph_decomposition
  distributed_fluid.cpp
  gathered_snapshot.cpp
  mpi_session.cpp
  row_exchange.cpp
  tile_reduction.cpp)
target_link_libraries(deltasph_decomposition PUBLIC deltasph_partition)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(deltasph_decomposition PRIVATE MPI::MPI_CXX)
  set_source_files_properties(mpi_session.cpp PROPERTIES COMPILE_DEFINITIONS DELTASPH_MPI=1)
  set(DELTASPH_HAVE_MPI ON PARENT_SCOPE) # the tests under mpirun
else()
  message(STATUS "deltasph: MPI not found, the decomposition layer runs one process")
endif()
