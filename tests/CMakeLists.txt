find_package(Catch2 2 REQUIRED)
include(Catch)

# Unit tests of the core: fast, and also built under the sanitizers.
add_executable(core_tests
  main.cpp
  test_kernel.cpp
  test_neighbour_grid.cpp
  test_neighbour_loop.cpp
  test_pair_terms.cpp
  test_fluid_ledger.cpp
  test_body_motion.cpp
  test_free_motion.cpp
  test_vorticity.cpp
  test_trackers.cpp
  test_snapshot.cpp
  test_ghost_extension.cpp
  test_ghost_neumann.cpp
  test_ghost_density.cpp
  test_body_clearance.cpp
  test_force_statistics.cpp
  test_shedding_cycle.cpp
  test_probe_readings.cpp
  test_body_swing.cpp
  test_morison.cpp
  test_surface_stress.cpp
  test_instruction_sets.cpp
  test_wall_transport.cpp
  test_open_boundaries.cpp
  test_richardson.cpp)
target_link_libraries(core_tests PRIVATE deltasph_core Catch2::Catch2)
catch_discover_tests(core_tests TEST_PREFIX "core: ")

# Physics verification against analytic solutions: slower, not built under the sanitizers.
if(NOT DELTASPH_SANITIZE)
  add_executable(physics_tests main.cpp test_taylor_green.cpp test_probes.cpp)
  target_link_libraries(physics_tests PRIVATE deltasph_core Catch2::Catch2)
  # The long runs use both cores (OpenMP); two of them side by side under ctest -j2 spin
  # against each other, so each takes the whole machine.
  catch_discover_tests(physics_tests TEST_PREFIX "physics: " PROPERTIES TIMEOUT 1200 PROCESSORS 2)
endif()

# Boundary physics: ghosts from geometry/, so not in the core-only build.
if(NOT DELTASPH_SANITIZE AND NOT DELTASPH_CORE_ONLY)
  add_executable(boundary_tests main.cpp test_boundaries.cpp test_boundary_forces.cpp
                                test_cylinder_case.cpp test_thread_determinism.cpp
                                test_ledger_boundaries.cpp test_paper_cases.cpp
                                test_initial_scene.cpp test_background_pressure.cpp
                                test_open_channel.cpp test_wall_shear.cpp
                                test_wall_transport_bodies.cpp test_free_bodies.cpp)
  target_link_libraries(boundary_tests PRIVATE deltasph_io deltasph_geometry deltasph_core
                                               Catch2::Catch2)
  target_compile_definitions(boundary_tests PRIVATE DELTASPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(boundary_tests TEST_PREFIX "boundary: " PROPERTIES TIMEOUT 1200 PROCESSORS 2)
endif()

# The libraries' layers as their include lines show them: core < geometry, io, render,
# decomposition < app, bench.
add_test(NAME "layers: every include runs down a layer, the outside libraries stay in theirs"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers.sh ${PROJECT_SOURCE_DIR})
# Every Catch2 test's name is one ctest can run (no ';' in it).
add_test(NAME "names: every Catch2 test's name runs under ctest"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_names.sh ${PROJECT_SOURCE_DIR})
# Every mutant of tests/mutants/mutants.txt can still be applied to the tree.
add_test(NAME "mutants: every mutant's file and line are in the tree"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mutants/check_list.sh ${PROJECT_SOURCE_DIR})

if(NOT DELTASPH_CORE_ONLY)
  foreach(sub io io_vtk io_hdf5 geometry render app decomposition)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
      add_subdirectory(${sub})
    endif()
  endforeach()
endif()
