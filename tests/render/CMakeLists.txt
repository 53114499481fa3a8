# Tests of the render library: pixel facts read back from the PNG files it writes, with
# no X display. vtkPNGReader reads them back, hence VTK here too.
find_package(MPI REQUIRED COMPONENTS C) # Debian's VTK::mpi links MPI::MPI_C
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOImage)

add_executable(render_tests
  main.cpp
  png_pixels.cpp
  test_chart.cpp
  test_colours_and_layout.cpp
  test_errors.cpp
  test_field_pictures.cpp
  test_ledger_plots.cpp
  test_particle_pictures.cpp
  test_timing.cpp)
target_link_libraries(render_tests PRIVATE
  deltasph_render deltasph_ledger_plots Catch2::Catch2 VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
deltasph_enable_rendering(render_tests)
catch_discover_tests(render_tests TEST_PREFIX "render: "
  PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# Two executables set up wrongly on purpose; each must refuse to render with the fix in
# its message rather than write black pictures. (An executable that merely skips
# deltasph_enable_rendering often works: ld exports the shims anyway when a shared library
# on the link line defines the same names. These two break what the call guarantees.)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
add_executable(render_shims_hidden not_set_up.cpp)
target_link_libraries(render_shims_hidden PRIVATE deltasph_render)
target_link_options(render_shims_hidden PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/hide_glx_shims.map")
add_executable(render_gl_first not_set_up.cpp)
# GLVND's libOpenGL ahead of libOSMesa (kept although unused: Debian links --as-needed).
target_link_libraries(render_gl_first PRIVATE
  -Wl,--no-as-needed OpenGL::OpenGL -Wl,--as-needed deltasph_render)
foreach(case shims_hidden gl_first)
  set(name "render: an executable set up wrongly (${case}) is told how to fix it")
  # Exit 0 only if it refused and wrote no picture (not_set_up.cpp); expect_status.sh
  # requires that status and the message both.
  add_test(NAME "${name}"
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/app/expect_status.sh 0 "refused: .*deltasph_enable_rendering"
                   -- $<TARGET_FILE:render_${case}>)
  set_tests_properties("${name}" PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
