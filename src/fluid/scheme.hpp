// The parameters of the delta-SPH right-hand side (eq. 1-2), gathered from a case: built
// from a Case only, so that the schema's defaults (io/case_schema.cpp), which fill the
// Case, are the only ones.
#pragma once

#include "base/dimension.hpp"
#include "bodies/viscous_extension.hpp"
#include "bodies/wall_transport.hpp"
#include "equation_of_state.hpp"
#include "kernel.hpp"
#include "shifting.hpp"
#include "viscous_operator.hpp"

namespace dsph {

struct Case;

struct SchemeParameters {
  explicit SchemeParameters(const Case& c);

  WendlandC2 kernel;
  LinearEquationOfState eos;
  double mu;    // dynamic viscosity rho0 * nu
  double delta; // delta-term coefficient
  // The viscous term's pair operator (viscous_operator.hpp): monaghan is the paper's.
  ViscousOperator viscous_operator;
  Vec gravity;
  // psi_ji of eq. (2) with the renormalised density gradients (true), or the plain
  // psi_ji = rho_j - rho_i (false), for which P_delta <= 0 holds exactly.
  bool delta_renormalised;
  // Particle shifting (shifting.hpp): none is the paper's scheme.
  Shifting shifting;
  ShiftingLaw shift;
  // u_g^C at the ghosts at two faces (viscous_extension.hpp): mirror is the paper's.
  CornerContinuity corner_continuity;
  // The transport velocity within dx/2 of a surface (wall_transport.hpp): fluid is the
  // paper's; wall_layer = dx/2.
  WallTransport wall_transport;
  double wall_layer;

  // K = 2 (n + 2) of eq. (2).
  static constexpr double viscous_K = 2.0 * (dim + 2);
};

} // namespace dsph
