// What a body's pressure coefficient Cp and skin friction Cf are made of (issue 19): the
// fluid's pressure read at points of a solid's surface, and the sums that turn surface
// distributions into a force. The friction's traction comes from the ghosts
// (ghost_traction.hpp).
//
// Pressure: the first-order MLS of the mirror nodes (mls_interpolation.hpp) at the point
// x + h n, a kernel length into the fluid, brought to the wall with the normal gradient
// of eq. (3) as the ghosts' pressure is (eq. 4): p_s = p(x + h n) - (dp/dn) h. A linear
// field whose normal gradient is eq. (3)'s (hydrostatics) is read exactly. Read at the
// wall itself the fit extrapolates from fluid on one side, and the particle-scale noise
// of the pressure next to a moving body swamps it (the cylinder at D/dx = 20, tU/D = 3:
// Cp jumping by 1 from node to node, and its integral -0.03 of eq. (12)'s pressure drag).
#pragma once

#include "dimension.hpp"
#include "kernel.hpp"
#include "mls_interpolation.hpp"
#include "neighbour_grid.hpp"

#include <limits>
#include <vector>

namespace dsph {

// A point of a solid's surface.
struct SurfaceStation {
  Vec x = Vec::Zero();       // on the surface [m]
  Vec normal = Vec::UnitY(); // unit, into the fluid
  double dp_dn = 0.0;        // eq. (3): rho0 (g - a_B(x)) . n [Pa/m]
};

// The fluid's pressure at the station [Pa], background included; NaN where no fluid
// particle lies within the kernel support of x + h n.
double surface_pressure(const SurfaceStation& station, const WendlandC2& kernel,
                        const NeighbourGrid& grid, const MlsFields& fields);

struct SurfaceStress {
  double pressure = std::numeric_limits<double>::quiet_NaN(); // [Pa], background included
  // The fluid's viscous traction on the surface along t = the normal turned +90° (the
  // direction in which a counter-clockwise outline runs) [Pa].
  double shear = std::numeric_limits<double>::quiet_NaN();
};

// The length of outline each node of a closed polyline stands for: half the distance to
// each of its two neighbours [m].
std::vector<double> node_lengths(const std::vector<Vec>& nodes);

// The force of the fluid on a closed outline from its surface distributions, node k
// standing for lengths[k] (node_lengths):
//   F_p = -sum_k (p_k - p_ref) n_k ds_k,  F_v = sum_k shear_k t_k ds_k,  t = n turned +90°,
// n pointing into the fluid [N/m]. p_ref drops out on a closed outline up to the
// discretisation of the sum. A node with a NaN stress (no fluid next to it) adds nothing.
struct SurfaceForce {
  Vec pressure = Vec::Zero();
  Vec viscous = Vec::Zero();
};
SurfaceForce surface_force(const std::vector<Vec>& normals, const std::vector<double>& lengths,
                           const std::vector<SurfaceStress>& stress, double p_ref);

} // namespace dsph
