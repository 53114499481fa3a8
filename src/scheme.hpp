// The parameters of the delta-SPH right-hand side (eq. 1-2), gathered from a case.
#pragma once

#include "dimension.hpp"
#include "equation_of_state.hpp"
#include "kernel.hpp"
#include "shifting.hpp"
#include "viscous_extension.hpp"
#include "wall_transport.hpp"

namespace dsph {

struct SchemeParameters {
  WendlandC2 kernel{1.0};
  LinearEquationOfState eos;
  double mu = 0.0;    // dynamic viscosity rho0 * nu
  double delta = 0.1; // delta-term coefficient
  Vec gravity = Vec::Zero();
  // psi_ji of eq. (2) with the renormalised density gradients (true), or the plain
  // psi_ji = rho_j - rho_i (false), for which P_delta <= 0 holds exactly.
  bool delta_renormalised = true;
  // Particle shifting (shifting.hpp): none is the paper's scheme.
  Shifting shifting = Shifting::none;
  ShiftingLaw shift;
  // u_g^C at the ghosts at two faces (viscous_extension.hpp): mirror is the paper's.
  CornerContinuity corner_continuity = CornerContinuity::mirror;
  // The transport velocity within dx/2 of a surface (wall_transport.hpp): fluid is the
  // paper's; wall_layer = dx/2.
  WallTransport wall_transport = WallTransport::fluid;
  double wall_layer = 0.0;

  // K = 2 (n + 2) of eq. (2).
  static constexpr double viscous_K = 2.0 * (dim + 2);
};

} // namespace dsph
