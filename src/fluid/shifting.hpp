// Particle shifting: the particles are carried by u + du_shift instead of u, which keeps
// their distribution uniform where the flow would cluster them or open voids (at corners,
// in the wake), and pushes them away from any solid whose ghosts they crowd.
//
// delta_plus (Sun et al. 2017, the delta+-SPH shifting, as a velocity in the ODE):
//   du_shift_i = -beta h U sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j,
// with beta = 4, R = 0.2, n = 4, U the reference speed, the sum over fluid and the
// ghosts i sees. Their displacement per step, CFL Ma (2h)^2 sum(...), divided by the step
// CFL h / c0, is this velocity. As in Sun et al., the particle keeps its fields (u, rho)
// where it is moved to: the shift is small (of order h U |grad C|, C the kernel sum)
// and the fields' transport terms along it are left out. Measured: with the transport
// terms of Lind et al. (2012) as rates, u += (du_shift . grad) u and rho += du_shift .
// <grad rho>, the integrated balance of the moving cylinder fell only like dt^2 (the
// ratio 3.7 for the cfl halved, against 91 without them), so they are not in.
// The power shifting puts into E_M + E_C is then P_shift = -sum m_i g . du_shift_i, the
// work of gravity along the shift (ledger.hpp); zero without gravity.
#pragma once

#include "base/named_value.hpp"
#include "kernel.hpp"

#include <vector>

namespace dsph {

enum class Shifting { none, delta_plus };

using ShiftingName = NamedValue<Shifting>;

inline const std::vector<ShiftingName>& shifting_laws() {
  static const std::vector<ShiftingName> table = {
      {Shifting::none, "none"},
      {Shifting::delta_plus, "delta_plus"},
  };
  return table;
}

inline const char* shifting_name(Shifting s) {
  return name_of(shifting_laws(), s);
}

// The coefficients of delta_plus: du_shift = -speed sum_j weight(W_ij) grad W_ij V_j.
struct ShiftingLaw {
  double speed = 0.0;        // beta h U [m^2/s]
  double inverse_W_dx = 0.0; // 1 / W(dx)
  static constexpr double beta = 4.0, R = 0.2;

  ShiftingLaw() = default;
  ShiftingLaw(const WendlandC2& kernel, double dx, double U)
      : speed(beta * kernel.h() * U), inverse_W_dx(1.0 / kernel.value(dx)) {}
  // 1 + R (W / W(dx))^4: stronger between particles closer than dx (anti-clustering).
  // For a double or for Lanes of kernel values (lanes.hpp).
  template <class T> T weight(T W) const {
    const T q = W * inverse_W_dx;
    const T q2 = q * q;
    return 1.0 + R * q2 * q2;
  }
};

} // namespace dsph
