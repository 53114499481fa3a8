// What a body's pressure coefficient Cp and skin friction Cf are made of (issue 19): the
// fluid's pressure read at points of a solid's surface, and the sums that turn surface
// distributions into a force. The friction's traction comes from the ghosts
// (ghost_traction.hpp).
//
// Pressure: the first-order MLS of the mirror nodes (mls_interpolation.hpp) at the point
// x + h n, a kernel length into the fluid, brought to the wall through the momentum
// balance across that length. Along the normal n, in the body's frame, with w the
// fluid's velocity along the wall's tangent t relative to the body:
//   dp/dn = rho0 (g - a_B) . n  +  rho0 kappa(n) w^2  +  2 rho0 Omega w,
// eq. (3)'s gradient (the ghosts' pressure, eq. 4, uses it alone), the centripetal part
// of the flow turning with the wall (kappa(n) = kappa / (1 + kappa n) the curvature of the
// path at a distance n from a wall of curvature kappa) and the Coriolis part of a body
// turning at Omega. With w rising linearly from 0 at the wall (no slip) to its fitted
// value w_h at x + h n,
//   p_s = p(x + h n) - (dp/dn)_3 h - rho0 w_h^2 I(kappa h) - rho0 Omega w_h h,
//   I(a) = int_0^1 s^2 a / (1 + a s) ds = 1/2 - 1/a + ln(1 + a) / a^2  (-> a/3 as a -> 0).
// A linear field whose normal gradient is eq. (3)'s (hydrostatics) is read exactly.
// The suction where the flow runs round a body is deepest at the wall: without the
// turning terms the shipped cylinder's pressure drag from Cp (D/dx = 20, a = 0.2, the
// paper's scheme) is 1.099 of eq. (12)'s over tU/D in [2, 18], with them 1.009 (the
// README has other resolutions and the defaults). Read at the wall itself the fit
// extrapolates from fluid on one side, and the particle-scale noise of the pressure next
// to a moving body swamps it (the cylinder at D/dx = 20, tU/D = 3: Cp jumping by 1 from
// node to node, and its integral -0.03 of eq. (12)'s pressure drag).
#pragma once

#include "base/dimension.hpp"
#include "bodies/mls_interpolation.hpp"
#include "fluid/kernel.hpp"
#include "neighbours/neighbour_grid.hpp"

#include <limits>
#include <vector>

namespace dsph {

// A point of a solid's surface.
struct SurfaceStation {
  Vec x = Vec::Zero();       // on the surface [m]
  Vec normal = Vec::UnitY(); // unit, into the fluid
  double dp_dn = 0.0;        // eq. (3): rho0 (g - a_B(x)) . n [Pa/m]
  // The turning terms (above); rho0 = 0 leaves them out.
  double rho0 = 0.0;        // [kg/m^3]
  double curvature = 0.0;   // of the outline at x, > 0 where convex [1/m]
  Vec u_body = Vec::Zero(); // the body's rigid velocity at x + h n [m/s]
  double omega = 0.0;       // the body's angular velocity [rad/s]
};

// I(a) of the turning term (above), for a = kappa h >= -1/2 (a concave wall's radius of
// curvature taken as at least 2h).
double turning_integral(double a);

// The curvature at each node of a closed outline (normals out of the body, the nodes in
// either sense): the angle the normal turns from the node before to the node after, over the
// length of outline between them [1/m]; > 0 where convex.
std::vector<double> outline_curvature(const std::vector<Vec>& nodes,
                                      const std::vector<Vec>& normals);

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
