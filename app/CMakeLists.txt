# The `deltasph` command.
add_executable(deltasph main.cpp cli.cpp progress.cpp signals.cpp
  # the sub-commands
  run_command.cpp check_command.cpp convergence_command.cpp analyse_command.cpp
  # a run: the simulation on one process or cut among the ranks, its files, its writers
  run_simulation.cpp run_files.cpp frame_writer.cpp ledger_writer.cpp probe_writer.cpp
  checkpoint_writer.cpp run_summary.cpp run_checkpoint.cpp penetration_record.cpp
  probe_sampler.cpp output_frames.cpp
  # the reports at a run's end
  force_report.cpp force_convergence.cpp probe_report.cpp)
# A case as a run reads it (flow_defaults.hpp), shared with the benchmark.
add_library(deltasph_run_case STATIC flow_defaults.cpp)
target_include_directories(deltasph_run_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(deltasph_run_case PUBLIC deltasph_io deltasph_geometry deltasph_core)
# The plots and field pictures on their own, so that tests/render can read their pixels
# back.
add_library(deltasph_ledger_plots STATIC ledger_plots.cpp surface_output.cpp pictures.cpp
                                         field_raster.cpp)
target_include_directories(deltasph_ledger_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(deltasph_ledger_plots PUBLIC deltasph_core deltasph_io deltasph_render)
target_link_libraries(deltasph PRIVATE deltasph_run_case deltasph_ledger_plots deltasph_io deltasph_geometry
                                       deltasph_render deltasph_core)
deltasph_enable_rendering(deltasph)
# Under mpirun, a run cut among the ranks (decomposition/; one process where the build
# has no MPI).
target_link_libraries(deltasph PRIVATE deltasph_decomposition)
