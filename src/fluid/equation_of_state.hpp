// The linear (weakly compressible) equation of state of eq. (1) with a background
// pressure, and the elastic energy per unit mass e(rho) with de/drho = p / rho^2.
#pragma once

#include <cmath>

namespace dsph {

struct LinearEquationOfState {
  double c0 = 10.0;
  double rho0 = 1.0;
  double p_background = 0.0;

  double pressure(double rho) const { return c0 * c0 * (rho - rho0) + p_background; }
  double density(double p) const { return rho0 + (p - p_background) / (c0 * c0); }

  // Elastic (compressible) energy per unit mass, zero at rho0 (the ledger's E_C, ledger.hpp):
  // e = c0^2 [ln(rho/rho0) + rho0/rho - 1] + p_b (1/rho0 - 1/rho).
  double elastic_energy(double rho) const {
    return c0 * c0 * (std::log(rho / rho0) + rho0 / rho - 1.0) +
           p_background * (1.0 / rho0 - 1.0 / rho);
  }
};

} // namespace dsph
