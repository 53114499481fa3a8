# The domain decomposition: which rank owns which tiles of the neighbour grid and which
# cells each rank's halo holds (deltasph_partition, no MPI), and the MPI layer that moves
# particles between ranks and sums tile partials in a fixed order (deltasph_decomposition,
# the only library that calls MPI). The pair physics, the neighbour loop and the
# integrator in src/ never call it.
add_library(deltasph_partition
  halo_plan.cpp
  order_keys.cpp
  tile_partition.cpp)
target_include_directories(deltasph_partition PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(deltasph_partition PUBLIC deltasph_core)

find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(deltasph_decomposition
    distributed_fluid.cpp
    gathered_snapshot.cpp
    mpi_session.cpp
    row_exchange.cpp
    tile_reduction.cpp)
  target_link_libraries(deltasph_decomposition PUBLIC deltasph_partition PRIVATE MPI::MPI_CXX)
else()
  message(STATUS "deltasph: MPI not found, the decomposition layer is built without it")
endif()
