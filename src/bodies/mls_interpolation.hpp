// First-order MLS interpolation (Marrone et al. 2011) of the pressure and the velocity at
// a point from the fluid particles within the kernel support: the linear field
//   f(r) = c0 + c1 (r - x)_x / h + c2 (r - x)_y / h
// that best fits f_j with the weights W(x - r_j) V_j, read at x (f = c0). It reproduces
// a linear field exactly, also at a point with fluid on one side only (a mirror node, a
// point of a surface). Where the moment matrix is too ill-conditioned (corners, fluid
// along a line) the Shepard average is used instead.
#pragma once

#include "base/dimension.hpp"
#include "fluid/kernel.hpp"
#include "neighbours/neighbour_grid.hpp"

namespace dsph {

// The fluid fields the fit reads, each an array over the particles of the grid.
struct MlsFields {
  PerAxis<const double*> r{}, u{};
  const double* pressure = nullptr;
  const double* volume = nullptr;
};

struct MlsValue {
  enum class Fit { mls, shepard, empty };
  Fit fit = Fit::empty; // empty: no fluid particle in the support; p and u are then 0
  double p = 0.0;       // [Pa]
  Vec u = Vec::Zero();  // [m/s]
};

// x must lie in the grid's domain (wrapped); a particle exactly at x is not counted.
MlsValue first_order_mls(const Vec& x, const WendlandC2& kernel, const NeighbourGrid& grid,
                         const MlsFields& fields);

} // namespace dsph
