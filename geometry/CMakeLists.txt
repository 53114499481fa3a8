# Body geometry (CGAL): outlines, body nodes, fluid lattice, ghost layers. The only library
# that includes CGAL, and only in its .cpp files; users include "geometry/scene.hpp".
find_package(CGAL REQUIRED)

add_library(deltasph_geometry
  case_scene.cpp
  analytic_shapes.cpp
  lattice.cpp
  outline_checks.cpp # CGAL: Polygon_2
  polygon_file.cpp
  polygon_shape.cpp  # CGAL: AABB_tree
  scene.cpp
  shape.cpp
  surface_cells.cpp
  stl_outline.cpp)   # CGAL: STL reader, Surface_mesh, Polygon_mesh_slicer
target_include_directories(deltasph_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(deltasph_geometry PUBLIC deltasph_core PRIVATE CGAL::CGAL)
# GCC 12 reports false -Wmaybe-uninitialized inside CGAL's and Boost.Graph's inlined code
# (Polygon_2 simplicity test, the slicer's polyline graph); nothing of ours is concerned.
set_source_files_properties(outline_checks.cpp stl_outline.cpp PROPERTIES
  COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
