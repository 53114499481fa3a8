# VTK XML output (.vtu/.pvd) for ParaView: particle_output.cpp and vtk_series.cpp, and
# the VTK modules they use. VTK stays private to deltasph_io: no VTK type is public.
#
# Use in io/CMakeLists.txt, after add_library(deltasph_io ...):
#   include(vtk_output.cmake)
#   target_sources(deltasph_io PRIVATE ${DELTASPH_VTK_OUTPUT_SOURCES})
#   target_link_libraries(deltasph_io PRIVATE ${DELTASPH_VTK_OUTPUT_LIBRARIES})
#
# The headers particle_output.hpp and vtk_series.hpp sit in io/, already deltasph_io's
# public include folder. The sources include "atomic_file.hpp" from the core
# (deltasph_core, which deltasph_io links publicly).

find_package(MPI REQUIRED COMPONENTS C) # Debian's VTK::mpi links MPI::MPI_C
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

set(DELTASPH_VTK_OUTPUT_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/particle_output.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_series.cpp)
# Imported targets: their include folders are SYSTEM, so VTK's headers add no warnings.
set(DELTASPH_VTK_OUTPUT_LIBRARIES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
