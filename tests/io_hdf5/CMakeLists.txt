# Tests of the HDF5 files (io/checkpoint_file, io/ledger_h5). The tests also use HDF5's C
# API themselves, to build files that are HDF5 but not ours. Catch2 and include(Catch)
# come from tests/.
find_package(HDF5 REQUIRED COMPONENTS C)

add_executable(io_hdf5_tests test_checkpoint_file.cpp test_ledger_h5.cpp) # the first defines CATCH_CONFIG_MAIN
target_link_libraries(io_hdf5_tests PRIVATE deltasph_io hdf5::hdf5 Catch2::Catch2)
catch_discover_tests(io_hdf5_tests TEST_PREFIX "io: ")
