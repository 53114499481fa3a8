find_package(Catch2 2 REQUIRED)
include(Catch)

# Unit tests of the core: fast, and also built under the sanitizers.
add_executable(core_tests
  main.cpp
  test_kernel.cpp
  test_neighbour_grid.cpp
  test_pair_terms.cpp
  test_fluid_ledger.cpp)
target_link_libraries(core_tests PRIVATE deltasph_core Catch2::Catch2)
catch_discover_tests(core_tests TEST_PREFIX "core: ")

# Physics verification against analytic solutions: slower, not built under the sanitizers.
if(NOT DELTASPH_SANITIZE)
  add_executable(physics_tests main.cpp test_taylor_green.cpp)
  target_link_libraries(physics_tests PRIVATE deltasph_core Catch2::Catch2)
  catch_discover_tests(physics_tests TEST_PREFIX "physics: " PROPERTIES TIMEOUT 1200)
endif()

if(NOT DELTASPH_CORE_ONLY)
  foreach(sub io geometry render app)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
      add_subdirectory(${sub})
    endif()
  endforeach()
endif()
