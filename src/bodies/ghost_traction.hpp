// The viscous traction the fluid puts on a solid's surface, as the scheme applies it:
// eq. (12)'s viscous force of the fluid on each ghost of the solid,
//   f_j = -mu sum_i V_i V_j pi_ij grad_i W_ij   (the pair term of eq. 2 with u_j^V, or
//   Morris's, viscous_operator.hpp),
// over the fluid particles that see ghost j (the sight rule of the right-hand side),
// spread along the surface onto stations (a body's nodes, points along a wall) and
// divided by the length each stands for. Its sum over the stations times their lengths
// is eq. (12)'s viscous force on the solid (forces.csv's Fx_v, Fy_v), so the skin
// friction read from it integrates to Cd_v.
//
// Why not the fluid's own velocity gradient at the wall: at the resolutions the paper runs
// the boundary layer is a few particles thick (the cylinder at Re = 200, D/dx = 20:
// 2 sqrt(nu t) = 2.4 dx at tU/D = 3), thinner than a kernel support, and a least-squares
// fit of the fluid's velocity over the support read the cylinder's friction drag at 0.45
// of eq. (12)'s (tU/D in [2, 4]), though it read a Poiseuille channel's wall shear within
// 1.5 %. The ghosts' traction is what moves the body, and it holds the channel's wall
// shear within 0.6 % (tests/test_boundaries.cpp).
#pragma once

#include "fluid/fluid_fields.hpp"
#include "fluid/scheme.hpp"
#include "ghost_particles.hpp"
#include "neighbours/neighbour_grid.hpp"
#include "stepper/state.hpp"

#include <cstdint>
#include <vector>

namespace dsph {

// eq. (12)'s viscous force of the fluid on each ghost j of `solid` [N/m]: zero for the
// other solids' ghosts and, with `computed`, where computed[j] is 0 (a rank of a cut run
// computes the ghosts in its cells, whose fluid neighbours it holds). fluid_grid holds
// the fluid positions of `fields`, with p and V; the ghosts hold u_V and V of the same
// state; sight_planes are GhostParticles::sight_planes.
std::vector<Vec> ghost_viscous_forces(const SchemeParameters& scheme,
                                      const NeighbourGrid& fluid_grid,
                                      const StateView<const double>& y, const FluidFields& fields,
                                      const GhostParticles& ghosts,
                                      const std::vector<double>& sight_planes, std::int32_t solid,
                                      const std::vector<char>* computed = nullptr);

// The ghosts' forces of `solid` spread onto stations along its surface, station k standing
// for lengths[k] of it: the traction of the fluid on the solid at each [Pa = N/m^2 per
// unit depth]. Each ghost's force is shared among the stations within 2 s of its surface
// point (the midpoint of the ghost and its mirror node) with weights W_s(distance), W the
// Wendland kernel of smoothing length s = the larger of h and the longest of `lengths`,
// and normalised, so that no force is lost; a ghost with no station that near goes whole
// to the nearest one. Shared over the nodes alone (s = the node spacing, D/dx = 20) the
// lattice of the ghosts shows through: Cf jumps by a third from node to node; over h it
// reads as a smooth curve, as the kernel sums it comes from are smooth on that scale.
std::vector<Vec> spread_onto_stations(const Domain& domain, const WendlandC2& kernel,
                                      const GhostParticles& ghosts, std::int32_t solid,
                                      const std::vector<Vec>& force,
                                      const std::vector<Vec>& stations,
                                      const std::vector<double>& lengths);

} // namespace dsph
