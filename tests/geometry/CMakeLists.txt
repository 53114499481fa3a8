# Unit tests of geometry/: outlines, body nodes, fluid lattice, ghosts and refused inputs.
# Test data (polygon and STL files) is read from data/; binary STLs are written by the tests.
add_executable(geometry_tests
  main.cpp
  test_body_nodes.cpp
  test_lattice_ghosts.cpp
  test_malformed_inputs.cpp
  test_outlines.cpp
  test_scene_timing.cpp
  test_wall_ghosts.cpp)
target_link_libraries(geometry_tests PRIVATE deltasph_geometry Catch2::Catch2)
target_compile_definitions(geometry_tests PRIVATE
  GEOMETRY_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GEOMETRY_SHAPES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../cases/shapes")
catch_discover_tests(geometry_tests TEST_PREFIX "geometry: ")
