# The `deltasph` command.
add_executable(deltasph main.cpp cli.cpp progress.cpp run_command.cpp check_command.cpp
                        convergence_command.cpp output_frames.cpp pictures.cpp
                        ledger_plots.cpp run_checkpoint.cpp signals.cpp)
target_link_libraries(deltasph PRIVATE deltasph_io deltasph_geometry deltasph_render deltasph_core)
deltasph_enable_rendering(deltasph)
