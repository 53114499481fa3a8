// The fields of an outflow's buffer particle from the fluid at its mirror node, by the
// outflow's treatment (open_boundary.hpp): a pointwise law, tested on its own.
#pragma once

#include "base/dimension.hpp"
#include "fluid/equation_of_state.hpp"
#include "open_boundary.hpp"

namespace dsph {

struct OpenFields {
  double pressure = 0.0;
  Vec velocity = Vec::Zero();
};

// p_star, u_star: the MLS values at the mirror node; u_ref: the reference velocity
// (U_ref e, the running mean's normal velocity along the outward normal e = -n);
// n: the unit normal into the tank; p_out: the outflow's pressure.
inline OpenFields outflow_fields(OutflowTreatment treatment, double p_star, const Vec& u_star,
                                 const Vec& u_ref, const Vec& n, double p_out,
                                 const LinearEquationOfState& eos) {
  switch (treatment) {
  case OutflowTreatment::zero_gradient:
    return {p_star, u_star};
  case OutflowTreatment::pressure:
    return {p_out, u_star};
  case OutflowTreatment::characteristic:
    break;
  }
  // The linear characteristics along e: J+ = p' + rho0 c0 u'_e leaves and is kept,
  // J- = p' - rho0 c0 u'_e would come in and is set to zero, the primes about
  // (p_out, U_ref); along the side the velocity is the fluid's.
  const Vec e = -n;
  const double impedance = eos.rho0 * eos.c0;
  const double U_ref = u_ref.dot(e);
  const double J = (p_star - p_out) + impedance * (u_star.dot(e) - U_ref);
  const double u_e = U_ref + 0.5 * J / impedance;
  return {p_out + 0.5 * J, u_star + (u_e - u_star.dot(e)) * e};
}

} // namespace dsph
