// The powers of the energy ledger at one Runge-Kutta stage (paper eq. 15-16) and
// the identity that relates them.
#pragma once

#include <algorithm>
#include <cmath>

namespace dsph {

// Balance of the fluid particle system, eq. (16), with P_delta taken as the
// delta-term's part of dE_C/dt (its sign as printed in the paper does not fit E_C
// as a state function; see ledger.hpp for the derivation):
//   dE_M/dt + dE_C/dt - P_V - P_delta = Ps_V + Ps_P + Ps_C.
struct StagePowers {
  double dEM_dt = 0.0;
  double dEC_dt = 0.0;
  double P_V = 0.0;
  double P_delta = 0.0;

  double identity_residual() const { return dEM_dt + dEC_dt - P_V - P_delta; }
  // The size of the terms that the identity balances, for relative residuals.
  double scale() const {
    return std::max({std::abs(dEM_dt), std::abs(dEC_dt), std::abs(P_V), std::abs(P_delta)});
  }
};

} // namespace dsph
