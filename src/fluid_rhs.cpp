// The fluid-fluid pass: for each fluid particle i, the sums over its neighbours j of
// the continuity, momentum and delta terms, and of its share of the ledger powers.
#include "fluid_rhs.hpp"

#include "pair_terms.hpp"
#include "parallel.hpp"

#include <cmath>

namespace dsph {

namespace {

enum PowerSlot { kEM, kEC, kPV, kPdelta, kSlots };

} // namespace

StagePowers compute_fluid_rhs(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const StateView<const double>& y, const double* mass, std::size_t n,
                              const FluidFields& fields, const StateView<double>& dydt) {
  const WendlandC2 kernel = scheme.kernel;
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const PerAxis<const double*> u{y.u[0], y.u[1]};
  const double* rho = y.rho;
  const double* p = fields.pressure.data();
  const double* V = fields.volume.data();
  const PerAxis<const double*> grad{fields.density_gradient[0].data(),
                                    fields.density_gradient[1].data()};
  const double K = SchemeParameters::viscous_K;
  const double mu = scheme.mu;
  const double delta_coefficient = scheme.delta * scheme.kernel.h() * scheme.eos.c0;
  const bool renormalised = scheme.delta_renormalised;
  const Vec g = scheme.gravity;

  const auto sums = deterministic_sum<kSlots>(
      static_cast<std::ptrdiff_t>(n),
      [&](std::ptrdiff_t begin, std::ptrdiff_t end, std::array<double, kSlots>& power) {
        for (std::ptrdiff_t i = begin; i < end; ++i) {
          const Vec xi(r[0][i], r[1][i]);
          const Vec ui(u[0][i], u[1][i]);
          const Vec grad_i = renormalised ? Vec(grad[0][i], grad[1][i]) : Vec::Zero();
          double divergence = 0.0;  // sum_j (u_j - u_i) . grad W V_j
          double diffusion = 0.0;   // D_i
          double dissipation = 0.0; // sum_j V_j pi_ij (u_j - u_i) . grad W
          Vec pressure_force = Vec::Zero();
          Vec viscous_force = Vec::Zero();
          grid.for_each_neighbour(xi, r, [&](std::int32_t j, const Vec& r_ij, double r2) {
            const Vec gradW = kernel.gradient_factor(std::sqrt(r2)) * r_ij;
            const Vec u_ji = Vec(u[0][j], u[1][j]) - ui;
            const Vec r_ji = -r_ij;
            const double Vj = V[j];
            divergence += divergence_term(u_ji, gradW) * Vj;
            const Vec grad_j = renormalised ? Vec(grad[0][j], grad[1][j]) : Vec::Zero();
            diffusion += delta_psi(rho[i], rho[j], grad_i, grad_j, r_ji) *
                         delta_weight(r_ji, gradW, r2) * Vj;
            pressure_force += (p[i] + p[j]) * Vj * gradW;
            const double pi_ij = viscous_pi(K, u_ji, r_ji, r2);
            viscous_force += pi_ij * Vj * gradW;
            dissipation += pi_ij * u_ji.dot(gradW) * Vj;
          });
          const double rho_i = rho[i];
          const double drho = -rho_i * divergence + delta_coefficient * diffusion; // eq. (1)
          const Vec du = (-pressure_force + mu * viscous_force) / rho_i + g;       // eq. (1)
          for (int a = 0; a < dim; ++a) {
            dydt.r[a][i] = ui[a];
            dydt.u[a][i] = du[a];
          }
          dydt.rho[i] = drho;
          const double m = mass[i];
          power[kEM] += m * ui.dot(du - g); // d(E_K + E_P)/dt, eq. (14)-(15)
          power[kEC] += m * p[i] / (rho_i * rho_i) * drho;
          power[kPV] += -0.5 * mu * V[i] * dissipation;                          // eq. (16)
          power[kPdelta] += delta_coefficient * p[i] / rho_i * diffusion * V[i]; // eq. (16)
        }
      });
  StagePowers powers;
  powers.dEM_dt = sums[kEM];
  powers.dEC_dt = sums[kEC];
  powers.P_V = sums[kPV];
  powers.P_delta = sums[kPdelta];
  dydt[Integral::Q_V] = -powers.P_V;         // eq. (20)
  dydt[Integral::Q_delta] = -powers.P_delta; // eq. (20)
  return powers;
}

} // namespace dsph
