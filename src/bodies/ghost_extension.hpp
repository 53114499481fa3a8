// The ghost-fluid extension (section II-A): (p*, u*) interpolated at each mirror
// node from the fluid by first-order MLS (Marrone et al. 2011), then p_g from the
// Neumann condition (eq. 3-4), rho_g from the state equation, u_g^C and u_g^V.
#pragma once

#include "fluid/fluid_fields.hpp"
#include "fluid/scheme.hpp"
#include "ghost_particles.hpp"
#include "neighbours/neighbour_grid.hpp"
#include "stepper/state.hpp"
#include "viscous_extension.hpp"

#include <cstdint>
#include <vector>

namespace dsph {

struct ExtensionCounts {
  std::int64_t shepard = 0; // MLS matrix ill-conditioned: Shepard interpolation used
  std::int64_t empty = 0;   // no fluid particle near the mirror node at all
};

// fluid_grid must hold the fluid positions of `fields`; fields must hold p and V. With
// `extend`, only the ghosts g with extend[g] (a rank's, whose mirror nodes lie in its
// cells), counted alone.
ExtensionCounts extend_to_ghosts(const SchemeParameters& scheme, ViscousExtension viscous,
                                 const NeighbourGrid& fluid_grid, const StateView<const double>& y,
                                 const FluidFields& fields, GhostParticles& ghosts,
                                 const std::vector<char>* extend = nullptr);

} // namespace dsph
