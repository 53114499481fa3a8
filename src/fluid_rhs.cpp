// The fluid-fluid pass: for each fluid particle i, the sums over its neighbours j of
// the continuity, momentum and delta terms, and of its share of the ledger powers.
#include "fluid_rhs.hpp"

#include "neighbour_loop.hpp"
#include "pair_terms.hpp"

#include <cmath>

namespace dsph {

namespace {

enum PowerSlot { kEM, kEC, kPV, kPdelta, kSlots };

} // namespace

StagePowers compute_fluid_rhs(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const StateView<const double>& y, const double* mass, std::size_t,
                              const FluidFields& fields, const StateView<double>& dydt) {
  const WendlandC2 kernel = scheme.kernel;
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const double* ux = y.u[0];
  const double* uy = y.u[1];
  const double* rho = y.rho;
  const double* p = fields.pressure.data();
  const double* V = fields.volume.data();
  const double* grad_x = fields.density_gradient[0].data();
  const double* grad_y = fields.density_gradient[1].data();
  const double K = SchemeParameters::viscous_K;
  const double mu = scheme.mu;
  const double delta_coefficient = scheme.delta * scheme.kernel.h() * scheme.eos.c0;
  const double renormalised = scheme.delta_renormalised ? 1.0 : 0.0;
  const Vec g = scheme.gravity;

  const auto sums = for_each_particle<kSlots>(
      grid, r, [&](std::int32_t i, const NeighbourList& nb, std::array<double, kSlots>& power) {
        const Vec ui(ux[i], uy[i]);
        const double rho_i = rho[i], p_i = p[i];
        const Vec grad_i = renormalised * Vec(grad_x[i], grad_y[i]);
        double divergence = 0.0;  // sum_j (u_j - u_i) . grad W V_j
        double diffusion = 0.0;   // D_i, eq. (2)
        double dissipation = 0.0; // sum_j V_j pi_ij (u_j - u_i) . grad W
        Vec pressure_force = Vec::Zero();
        Vec viscous_force = Vec::Zero();
        for (std::size_t k = 0; k < nb.size; ++k) {
          const std::int32_t s = nb.slot[k];
          const std::int32_t j = nb.j[s];
          const Vec r_ij(nb.dx[s], nb.dy[s]);
          const double r2 = nb.r2[s];
          const double F = kernel.gradient_factor(std::sqrt(r2));
          const double Vj = V[j];
          const Vec gradW = F * r_ij;
          const Vec u_ji = Vec(ux[j], uy[j]) - ui;
          const double u_dot_grad = divergence_term(u_ji, gradW);
          divergence += u_dot_grad * Vj;
          const Vec grad_j = renormalised * Vec(grad_x[j], grad_y[j]);
          diffusion += delta_psi(rho_i, rho[j], grad_i, grad_j, r_ij) * delta_weight(F) * Vj;
          pressure_force += ((p_i + p[j]) * Vj) * gradW;
          const double pi_ij = viscous_pi(K, u_ji, r_ij, r2);
          viscous_force += (pi_ij * Vj) * gradW;
          dissipation += pi_ij * u_dot_grad * Vj;
        }
        const double drho = -rho_i * divergence + delta_coefficient * diffusion; // eq. (1)
        const Vec du = (-pressure_force + mu * viscous_force) / rho_i + g;       // eq. (1)
        for (int a = 0; a < dim; ++a) {
          dydt.r[a][i] = ui[a];
          dydt.u[a][i] = du[a];
        }
        dydt.rho[i] = drho;
        const double m = mass[i];
        power[kEM] += m * ui.dot(du - g); // d(E_K + E_P)/dt, eq. (14)-(15)
        power[kEC] += m * p_i / (rho_i * rho_i) * drho;
        power[kPV] += -0.5 * mu * V[i] * dissipation;                         // eq. (16)
        power[kPdelta] += delta_coefficient * p_i / rho_i * diffusion * V[i]; // eq. (16)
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
