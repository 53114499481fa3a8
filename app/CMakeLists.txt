# The `deltasph` command.
add_executable(deltasph main.cpp cli.cpp progress.cpp run_command.cpp check_command.cpp
                        convergence_command.cpp analyse_command.cpp flow_defaults.cpp force_report.cpp force_convergence.cpp probe_report.cpp
                        output_frames.cpp probe_sampler.cpp
                        run_checkpoint.cpp penetration_record.cpp run_simulation.cpp signals.cpp)
# The plots and field pictures on their own, so that tests/render can read their pixels
# back.
add_library(deltasph_ledger_plots STATIC ledger_plots.cpp surface_output.cpp pictures.cpp
                                         field_raster.cpp)
target_include_directories(deltasph_ledger_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(deltasph_ledger_plots PUBLIC deltasph_core deltasph_io deltasph_render)
target_link_libraries(deltasph PRIVATE deltasph_ledger_plots deltasph_io deltasph_geometry
                                       deltasph_render deltasph_core)
deltasph_enable_rendering(deltasph)
# Under mpirun, a run cut among the ranks (decomposition/), when MPI was found.
if(TARGET deltasph_decomposition)
  target_link_libraries(deltasph PRIVATE deltasph_decomposition)
  target_compile_definitions(deltasph PRIVATE DELTASPH_MPI=1)
endif()
