# The delta-SPH core: no CGAL, VTK, HDF5 or MPI here. One library in rooms, one concept
# each; a file includes its own room's headers by name and another room's as
# "room/name.hpp" (this folder is the include root), the other libraries' as
# "io/name.hpp" and so on from the repository's root.
add_library(deltasph_core
  # base/: the case as plain data, the tank, the dimension, input errors, whole-file writing
  base/atomic_file.cpp
  # neighbours/: the cell grid, the one loop over particles and neighbours, lanes, threads, instruction sets
  neighbours/instruction_set.cpp
  neighbours/neighbour_grid.cpp
  neighbours/neighbour_loop.cpp
  neighbours/parallel.cpp
  # fluid/: the fluid's terms of eq. (1)-(2): kernel, state equation, pair terms, the density gradient, shifting, the right-hand side
  fluid/background_pressure.cpp
  fluid/density_gradient.cpp
  fluid/fluid_fields.cpp
  fluid/fluid_rhs.cpp
  fluid/initial_conditions.cpp
  fluid/scheme.cpp
  fluid/vorticity.cpp
  # bodies/: solids, their motion, their ghosts and the ghost extension, wall transport, clearance
  bodies/body_clearance.cpp
  bodies/body_motion.cpp
  bodies/free_motion.cpp
  bodies/ghost_extension.cpp
  bodies/ghost_particles.cpp
  bodies/ghost_traction.cpp
  bodies/mls_interpolation.cpp
  bodies/solid.cpp
  # open_sides/: the inflow and outflow and their buffer particles
  open_sides/open_boundary.cpp
  open_sides/open_buffers.cpp
  # ledger/: the energy ledger's powers, rows and integrals
  ledger/ledger.cpp
  # readings/: probes, surface stress, force statistics, trackers, convergence orders
  readings/acoustic_modes.cpp
  readings/body_swing.cpp
  readings/force_statistics.cpp
  readings/morison.cpp
  readings/probe_readings.cpp
  readings/probes.cpp
  readings/shedding_cycle.cpp
  readings/surface_stress.cpp
  readings/trackers.cpp
  # stepper/: the state, Runge-Kutta, the time step and the Simulation that steps a case
  stepper/runge_kutta.cpp
  stepper/serial_exchange.cpp
  stepper/simulation.cpp
  stepper/simulation_open_sides.cpp
  stepper/simulation_readings.cpp
  stepper/simulation_snapshot.cpp
  stepper/time_step.cpp)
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
