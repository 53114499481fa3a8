# The delta-SPH core: no CGAL, VTK or HDF5 here.
add_library(deltasph_core
  acoustic_modes.cpp
  atomic_file.cpp
  background_pressure.cpp
  body_clearance.cpp
  body_motion.cpp
  density_gradient.cpp
  fluid_fields.cpp
  fluid_rhs.cpp
  force_statistics.cpp
  ghost_extension.cpp
  mls_interpolation.cpp
  ghost_particles.cpp
  ghost_traction.cpp
  instruction_set.cpp
  initial_conditions.cpp
  ledger.cpp
  neighbour_grid.cpp
  neighbour_loop.cpp
  open_boundary.cpp
  open_buffers.cpp
  parallel.cpp
  probe_readings.cpp
  probes.cpp
  runge_kutta.cpp
  scheme.cpp
  simulation.cpp
  simulation_readings.cpp
  solid.cpp
  surface_stress.cpp
  time_step.cpp
  trackers.cpp
  vorticity.cpp)
target_include_directories(deltasph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deltasph_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_definitions(deltasph_core PUBLIC DELTASPH_VERSION="${PROJECT_VERSION}")
set(DELTASPH_ARCH_FLAGS "-march=x86-64-v2" CACHE STRING "instruction-set flags of the core's Release build")
separate_arguments(arch_flags UNIX_COMMAND "${DELTASPH_ARCH_FLAGS}")
target_compile_options(deltasph_core PRIVATE $<$<CONFIG:Release>:-O3 ${arch_flags} -fno-math-errno>
                                            -ffp-contract=off)
# The pair loops compiled for AVX2 and AVX-512 beside the build's own instruction set,
# chosen at start-up by the CPU or DELTASPH_ISA (instruction_set.hpp); the same bits
# whichever runs.
option(DELTASPH_PAIR_LOOP_CLONES "pair loops cloned for AVX2 and AVX-512 (x86-64)" ON)
if(DELTASPH_PAIR_LOOP_CLONES)
  target_compile_definitions(deltasph_core PUBLIC DELTASPH_PAIR_LOOP_CLONES)
endif()
# GCC notes that four lanes passed by value outside an AVX build change the calling
# convention of GCC 4.6; they are only passed between inline functions of one build.
target_compile_options(deltasph_core PRIVATE -Wno-psabi)
