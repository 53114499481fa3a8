# Tests of the .vtu/.pvd output (io/particle_output, io/vtk_series): VTK's own XML reader
# reads the files back, hence VTK here too. Catch2 and include(Catch) come from tests/.
find_package(MPI REQUIRED COMPONENTS C) # Debian's VTK::mpi links MPI::MPI_C
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

add_executable(io_vtk_tests test_particle_output.cpp test_vtu_pieces.cpp) # the first defines CATCH_CONFIG_MAIN
target_link_libraries(io_vtk_tests PRIVATE
  deltasph_io Catch2::Catch2 VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
catch_discover_tests(io_vtk_tests TEST_PREFIX "io: ")

# The end-to-end tests' comparison of particle frames whatever their pieces (tests/app).
add_executable(vtu_rows vtu_rows.cpp)
target_link_libraries(vtu_rows PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
