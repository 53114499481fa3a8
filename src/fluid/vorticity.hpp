// Output fields that the step itself does not need: the SPH vorticity (curl of the
// velocity, ghosts entering with u_g^V), the neighbour count of each fluid particle, its
// kernel sum and its velocity noise.
#pragma once

#include "bodies/ghost_particles.hpp"
#include "fluid_fields.hpp"
#include "neighbours/neighbour_loop.hpp"
#include "stepper/state.hpp"

#include <vector>

namespace dsph {

struct OutputFields {
  std::vector<double> vorticity; // [1/s]
  std::vector<int> neighbours;   // fluid and ghost neighbours within the support
  // sum_j W_ij V_j over fluid and the ghosts i sees, i itself included: 1 where the
  // kernel support is full, below 1 where a hole or a hidden ghost leaves it short.
  std::vector<double> kernel_sum;
  // |u_i - <u>_i|, <u>_i = sum_j u_j W_ij V_j / sum_j W_ij V_j the Shepard average over
  // i's fluid neighbours (i left out) [m/s]: what of i's velocity its neighbours do not
  // share, 0 in a smooth flow to O(h^2 |lap u|); disorder shows as noise.
  std::vector<double> velocity_noise;
};

// omega_i = sum_j V_j [(v_j - v_i) dW/dx - (u_j - u_i) dW/dy] with grad_i W_ij.
void compute_output_fields(const WendlandC2& kernel, const NeighbourGrid& grid,
                           const StateView<const double>& y, const FluidFields& fields,
                           const OtherPoints& ghost_points, const GhostParticles& ghosts,
                           OutputFields& out);

} // namespace dsph
