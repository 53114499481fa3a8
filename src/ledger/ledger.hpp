// The energy ledger of the fluid particle system (paper section III): energies as
// state functions, the stage powers, and their time integrals (eq. 20-21).
//
// Derivation of the balance (with Sigma over fluid particles i and their fluid
// neighbours j; grad_i W_ij = -grad_j W_ji, V = m / rho):
//  * E_M = E_K + E_P, E_K = 1/2 sum m u^2, E_P = -sum m g.r (eq. 14). Multiplying the
//    momentum equation by m_i u_i, the body force cancels dE_P/dt and leaves eq. (15).
//  * Its pressure sum, symmetrised over (i, j), is -1/2 sum V_i V_j (p_i + p_j)
//    (u_i - u_j).grad_i W_ij; its viscous sum, pi_ij being symmetric, is
//    P_V = -mu/2 sum V_i V_j pi_ij (u_j - u_i).grad_i W_ij, and every term of P_V is
//    -(mu/2) K |W'| [(u_j - u_i).r_ji]^2 / r^3 <= 0; with Morris's operator
//    (viscous_operator.hpp) P_V = -mu/2 sum V_i V_j 2|F| |u_j - u_i|^2 <= 0.
//  * E_C = sum m_i e(rho_i) with de/drho = p/rho^2, so dE_C/dt = sum m_i p_i/rho_i^2
//    drho_i/dt. The divergence part of continuity gives +1/2 sum V_i V_j (p_i + p_j)
//    (u_i - u_j).grad_i W_ij, which cancels the pressure sum above exactly.
//  * What remains of dE_C/dt is the delta part, P_delta = delta h c0 sum (p_i/rho_i)
//    D_i V_i, with a plus sign: for psi_ji = rho_j - rho_i it symmetrises to
//    -1/2 delta h c0 sum w_ij V_i V_j (rho_j - rho_i)(p_j/rho_j - p_i/rho_i), w_ij >= 0,
//    which is <= 0 because p/rho grows with rho (for p_b < c0^2 rho0): dissipation.
//  Hence dE_M/dt + dE_C/dt - P_V - P_delta = 0 for the fluid alone (eq. 16 with no
//  solid), to round-off, since every term comes from the same pair sums.
//  Integrating with the RK4 weights, Q_V = -int P_V, Q_delta = -int P_delta, and
//  E_M + E_C + Q_V + Q_delta - (E_M0 + E_C0) is the RK4 error, O(dt^4) (eq. 21).
//
// With particle shifting (shifting.hpp) the particle moves with u_i + s_i and keeps its
// fields, so E_K and E_C do not see it and dE_P/dt = -sum m_i g . (u_i + s_i) gains
//      P_shift = -sum m_i g . s_i,
// the work of gravity along the shifts, of either sign. The walls' no-penetration
// transport (wall_transport.hpp) is one more such departure c_i of the transport velocity
// from u_i, fields kept, so s_i above stands for the shift plus c_i. The identity becomes
// dE_M/dt + dE_C/dt - P_V - P_delta - P_shift = Ps, and with W_shift = int P_shift the
// balance of eq. (21) gains -W_shift (LedgerRow).
//
// Open sides (open_buffers.hpp): within a step the fluid particles are the same ones, and
// the buffers are ghosts to them, whose pair powers are the open sides' Ps columns: the
// identity holds as it is. Between steps particles join the fluid and leave it; E_M and
// E_C, sums over the fluid, jump by the energies E_K + E_P + E_C of those particles, which
// the sides' E_carried add up (in, positive; out, negative), so the balance of eq. (21)
// gains -sum(E_carried) and stays the Runge-Kutta error of the steps.
#pragma once

#include <cstdint>

#include "bodies/body_motion.hpp"
#include "fluid/equation_of_state.hpp"
#include "ledger_powers.hpp"
#include "stepper/state.hpp"

#include <string>
#include <vector>

namespace dsph {

struct Energies {
  double E_K = 0.0;
  double E_P = 0.0;
  double E_C = 0.0;
  double E_M() const { return E_K + E_P; }
};

// eq. (14) and the closed form of E_C.
Energies compute_energies(const StateView<const double>& y, const double* mass, std::size_t n,
                          const LinearEquationOfState& eos, const Vec& gravity);
// The same as partials per home tile (neighbour_loop.hpp's HomeTiles: E_K, E_P, E_C for
// each tile of `tiles`, or of [0, tile_count) without), each tile's particles added in
// the order of the arrays, so that a decomposition can add them up as one process does;
// then the energies from their sum in tile order.
std::vector<double> energy_partials(const StateView<const double>& y, const double* mass,
                                    std::size_t n, const LinearEquationOfState& eos,
                                    const Vec& gravity, const std::int32_t* home_tile,
                                    const std::vector<int>* tiles, int tile_count);
inline Energies energies_from(const std::vector<double>& sums) {
  return Energies{sums[0], sums[1], sums[2]};
}

// A free body's part of a row (free_motion.hpp): its energies, its integrals and its
// balance (3), E_K + E_P + E_S + W_fluid + Q_D - W_A - W_drive - (its value at t = 0).
struct FreeBodyLedger {
  double E_K = 0.0, E_P = 0.0, E_S = 0.0;
  double W_fluid = 0.0, Q_D = 0.0, W_A = 0.0, W_drive = 0.0;
  double identity_residual = 0.0; // (2) at the row's stage [W/m]
  double balance_residual = 0.0;
};

// One row of ledger.csv: the state at time t, the powers of the stage evaluated at
// that state, and the integrals up to t.
struct LedgerRow {
  double t = 0.0;
  Energies energies;
  StagePowers powers;
  double Q_V = 0.0;
  double Q_delta = 0.0;
  double W_bf = 0.0;
  double W_s = 0.0;
  double dW = 0.0;
  double W_shift = 0.0;
  double identity_residual = 0.0;
  // The energy E_K + E_P + E_C the particles carried into the fluid through each open
  // side so far (an outflow's is negative), in Simulation::open_side_names() order.
  std::vector<double> carried;
  // E_M + E_C + Q_V - W_bf + (Q_delta - dW) - W_shift - sum(carried) - (E_M0 + E_C0),
  // eq. (21) with the work of shifting and what crossed the open sides
  double balance_residual = 0.0;
  // The free bodies (Simulation::free_body_names() order), and with any the whole fluid-body
  // system's balance: balance_residual plus each free body's (W_fluid cancels the body's
  // part of W_bf).
  std::vector<FreeBodyLedger> free;
  double system_balance_residual = 0.0;
  // Each solid's rigid state at the row's stage (a free body's acceleration that of its
  // equation (1) at this stage), for bodies.csv.
  std::vector<RigidState> states;
};

// Column names, in the order the README lists (then each solid's boundary powers as
// "<solid>:Ps_V" and so on, then each open side's "<side>:E_carried", then each free body's
// "<body>:E_K", E_P, E_S, W_fluid, Q_D, W_A, W_drive, identity_residual, balance_residual
// and, with any, "system_balance_residual"), and the values of a row in that order.
std::vector<std::string> ledger_columns(const std::vector<std::string>& solids,
                                        const std::vector<std::string>& open_sides = {},
                                        const std::vector<std::string>& free_bodies = {});
std::vector<double> ledger_values(const LedgerRow& row);

} // namespace dsph
