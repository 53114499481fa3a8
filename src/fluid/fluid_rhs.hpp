// The delta-SPH right-hand side of eq. (1)-(2) over fluid-fluid and fluid-ghost
// pairs, with the ledger powers (eq. 13, 15-18) and the forces (eq. 12) summed in the
// same pass.
#pragma once

#include "bodies/ghost_particles.hpp"
#include "fluid_fields.hpp"
#include "ledger/ledger_powers.hpp"
#include "neighbours/neighbour_grid.hpp"
#include "neighbours/neighbour_loop.hpp"
#include "scheme.hpp"
#include "stepper/state.hpp"

namespace dsph {

// Fills dydt (dr/dt, du/dt, drho/dt, and the derivatives of the ledger integrals)
// for the fluid particles of `grid`; fields must hold pressure, volume and density
// gradient, and the ghosts (of solid_count solids) their extended fields. With
// `lists`, the neighbour lists kept by compute_density_gradient over the same grid
// and ghosts are read instead of searched again. With `home_tile` (per particle, see
// neighbour_loop.hpp's HomeTiles) the powers are summed per home tile, else per tile of
// each particle's cell now.
StagePowers compute_fluid_rhs(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const StateView<const double>& y, const double* mass,
                              const FluidFields& fields, const OtherPoints& ghost_points,
                              const GhostParticles& ghosts, std::size_t solid_count,
                              const StateView<double>& dydt, NeighbourLists* lists = nullptr,
                              const std::int32_t* home_tile = nullptr);

// The same pass in two halves, for a decomposition: the pass over the particles `home`
// computes, filling their dydt and returning the home tiles' partials
// (fluid_rhs_slots(solid_count) doubles a tile, as tile_partials returns them); then
// the powers from the partials summed over every tile in tile order, with the
// derivatives of the ledger integrals written into dydt.
std::size_t fluid_rhs_slots(std::size_t solid_count);
std::vector<double> fluid_rhs_partials(const SchemeParameters& scheme, const NeighbourGrid& grid,
                                       const StateView<const double>& y, const double* mass,
                                       const FluidFields& fields, const OtherPoints& ghost_points,
                                       const GhostParticles& ghosts, std::size_t solid_count,
                                       const StateView<double>& dydt, NeighbourLists* lists,
                                       const HomeTiles& home);
StagePowers stage_powers(const std::vector<double>& sums, std::size_t solid_count,
                         const StateView<double>& dydt);

} // namespace dsph
