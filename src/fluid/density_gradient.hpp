// The renormalised density gradient <grad rho>^L_i used by the delta-term (eq. 2):
// L_i = [sum_j grad_i W_ij (x) r_ji V_j]^-1, <grad rho>^L_i = L_i sum_j (rho_j - rho_i)
// grad_i W_ij V_j, with j over fluid and ghost particles.
#pragma once

#include "bodies/ghost_particles.hpp"
#include "fluid_fields.hpp"
#include "neighbours/neighbour_grid.hpp"
#include "neighbours/neighbour_loop.hpp"

namespace dsph {

// Fills fields.density_gradient for every fluid particle; ghosts (their grid in
// ghost_points, may be empty) enter with rho_g and V_g. Where the matrix is singular
// (isolated particles) the plain sum is kept. With `lists`, the neighbour lists it
// finds are kept there for compute_fluid_rhs. With scheme.shifting, also fills
// fields.shift_velocity (shifting.hpp) from the same neighbours.
void compute_density_gradient(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const double* rho, FluidFields& fields,
                              const OtherPoints& ghost_points, const GhostParticles& ghosts,
                              NeighbourLists* lists = nullptr);

// The renormalisation matrix inverse applied to a raw gradient sum; exposed for tests.
Vec renormalise(const Mat& moment, const Vec& raw);

} // namespace dsph
