// The cells a body's surface cuts, split at its outline between the fluid particles and
// the ghosts beside it (SurfaceCells::split, src/bodies/surface_cells.hpp).
#pragma once

#include "lattice.hpp"

#include <vector>

namespace dsph::geometry {

// The area of the part of a closed polygon (convex or not) inside the box [lo, hi]
// (Sutherland-Hodgman: the clip window is convex).
double clipped_area(const std::vector<Vec>& polygon, const Vec& lo, const Vec& hi);

// What the fluid points and the ghosts round one body stand for. `not_fluid` marks the
// lattice points inside the bodies (body_ghosts), `ghosts` are this body's (world
// coordinates). Writes into `point_area` (one per tank lattice point, Lattice::flat) the
// area each fluid point within a cell of the surface stands for, leaves the others, and
// returns each ghost's share of dx^2.
std::vector<double> split_surface_cells(const Lattice& lattice, const std::vector<char>& not_fluid,
                                        const Shape& shape, const GhostLayer& ghosts,
                                        std::vector<double>& point_area);

} // namespace dsph::geometry
