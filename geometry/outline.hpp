// Where polygon outlines come from and the form they are brought to: the polygon text and
// STL readers (raw body-frame vertices) and the checks that make a valid CCW outline.
#pragma once

#include "base/dimension.hpp"

#include <string>
#include <vector>

namespace dsph::geometry {

// One vertex "x y" per line (a comma may separate them), '#' starts a comment, blank lines
// are skipped, the loop closes implicitly. Throws InputError naming the file and the line
// for a missing or empty file, a word where a number belongs, or a non-finite number.
// `body` is the body's name, added to messages.
std::vector<Vec> read_polygon_file(const std::string& path, const std::string& body);

// Reads an ASCII or binary STL with CGAL, requires a closed surface and cuts it by the
// plane z = slice_z with CGAL's Polygon_mesh_slicer; the cut must be exactly one closed
// loop. Returns its (x, y). Throws InputError saying what is wrong and naming the file.
std::vector<Vec> read_stl_section(const std::string& path, double slice_z, const std::string& body);

// Drops repeated vertices (a closing copy of the first one included) and vertices where the
// outline runs straight on, then requires at least 3 vertices, a simple polygon (no
// self-intersection, CGAL's Polygon_2::is_simple), makes it counter-clockwise and starts
// it at its lexicographically smallest vertex, so that the same outline read from
// different files comes out identical. `where` prefixes every InputError message.
std::vector<Vec> normalise_outline(std::vector<Vec> vertices, const std::string& where);

// True when the two closed polygons intersect or one contains the other.
bool outlines_overlap(const std::vector<Vec>& a, const std::vector<Vec>& b);

} // namespace dsph::geometry
