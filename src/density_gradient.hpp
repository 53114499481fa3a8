// The renormalised density gradient <grad rho>^L_i used by the delta-term (eq. 2):
// L_i = [sum_j grad_i W_ij (x) r_ji V_j]^-1, <grad rho>^L_i = L_i sum_j (rho_j - rho_i) grad_i W_ij
// V_j.
#pragma once

#include "fluid_fields.hpp"
#include "neighbour_grid.hpp"

namespace dsph {

// Fills fields.density_gradient for every fluid particle from its fluid neighbours.
// Where the matrix is singular (isolated particles) the plain sum is kept.
void compute_density_gradient(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const double* rho, std::size_t n, FluidFields& fields);

// The renormalisation matrix inverse applied to a raw gradient sum; exposed for tests.
Vec renormalise(const Mat& moment, const Vec& raw);

} // namespace dsph
