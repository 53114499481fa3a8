// The lattice cells that a body's surface cuts: what a fluid particle and a ghost beside
// the surface stand for.
//
// The lattice is cut at the surface (geometry/lattice.hpp): a point inside the body is a
// ghost, one outside a fluid particle, each standing for its whole cell dx^2 (the
// paper's). The ghosts of a body then fill N dx^2, N the points inside it, not its area
// A: the scheme's body is the cells' staircase, whose area differs from A by a share that
// depends on where the lattice falls (the disc of radius 4 dx with its centre on a cell
// corner: +3.45 %, on a lattice point: -10.5 %), and the fluid, which fills whatever the
// ghosts leave it, is short of or over its mass by as much. Measured (docs/forces.md):
// a disc at rest in the hydrostatic tank is buoyed by eq. (12) 3.7 % above rho0 g A at
// R = 4 and 8 dx, the fluid's weight missing from the staircase; a disc accelerated from
// rest feels an added mass that moves by 4 % with the place of its centre on the lattice.
//
//   split: each cell within a cell of the surface is split at the outline into its
//     fluid and solid parts (geometry/surface_cells.hpp). A fluid particle stands for its
//     cell's fluid part and a share of the fluid parts of the cells of its neighbouring
//     ghosts (of the 8 round it, shared evenly among each such cell's fluid neighbours); a
//     ghost for its cell's solid part and a share of the solid parts of its neighbouring
//     fluid cells. The fluid's mass is rho times the fluid's true area, the ghosts' volume
//     the body's. The fluid particle's mass m_i = rho_i V_i, the ghost's volume
//     V_g = share_g m_g / rho_g (ghost_extension.cpp).
//   whole: every particle and ghost stands for dx^2 (the paper's scheme).
#pragma once

#include "base/named_value.hpp"

#include <vector>

namespace dsph {

enum class SurfaceCells { split, whole };

using SurfaceCellsName = NamedValue<SurfaceCells>;

inline const std::vector<SurfaceCellsName>& surface_cells_laws() {
  static const std::vector<SurfaceCellsName> table = {
      {SurfaceCells::split, "split"},
      {SurfaceCells::whole, "whole"},
  };
  return table;
}

inline const char* surface_cells_name(SurfaceCells s) {
  return name_of(surface_cells_laws(), s);
}

} // namespace dsph
