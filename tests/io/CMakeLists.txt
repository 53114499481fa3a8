add_executable(io_tests ../main.cpp test_case_file.cpp test_motion_table.cpp test_csv_table.cpp
                        test_schema_defaults.cpp)
target_link_libraries(io_tests PRIVATE deltasph_io Catch2::Catch2)
catch_discover_tests(io_tests TEST_PREFIX "io: ")
