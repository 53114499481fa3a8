// The delta-SPH right-hand side of eq. (1)-(2) over fluid-fluid pairs, with the
// stage powers of the fluid ledger (eq. 15-16) summed in the same pass.
#pragma once

#include "fluid_fields.hpp"
#include "ledger_powers.hpp"
#include "neighbour_grid.hpp"

namespace dsph {

// Fills dydt (dr/dt, du/dt, drho/dt, and the derivatives of the ledger integrals)
// for n fluid particles; fields must hold pressure, volume and density gradient.
StagePowers compute_fluid_rhs(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const StateView<const double>& y, const double* mass, std::size_t n,
                              const FluidFields& fields, const StateView<double>& dydt);

} // namespace dsph
