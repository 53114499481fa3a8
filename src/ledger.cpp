// Energies of the particle system and the layout of a ledger row.
#include "ledger.hpp"

#include "parallel.hpp"

namespace dsph {

Energies compute_energies(const StateView<const double>& y, const double* mass, std::size_t n,
                          const LinearEquationOfState& eos, const Vec& gravity) {
  const auto sums =
      deterministic_sum<3>(static_cast<std::ptrdiff_t>(n),
                           [&](std::ptrdiff_t begin, std::ptrdiff_t end, std::array<double, 3>& e) {
                             for (std::ptrdiff_t i = begin; i < end; ++i) {
                               double u2 = 0.0;
                               double gr = 0.0;
                               for (int a = 0; a < dim; ++a) {
                                 u2 += y.u[a][i] * y.u[a][i];
                                 gr += gravity[a] * y.r[a][i];
                               }
                               e[0] += 0.5 * mass[i] * u2;
                               e[1] -= mass[i] * gr;
                               e[2] += mass[i] * eos.elastic_energy(y.rho[i]);
                             }
                           });
  return Energies{sums[0], sums[1], sums[2]};
}

std::vector<std::string> ledger_columns() {
  return {"t",
          "E_K",
          "E_P",
          "E_M",
          "E_C",
          "dEM_dt",
          "dEC_dt",
          "P_V",
          "P_delta",
          "Q_V",
          "Q_delta",
          "identity_residual",
          "balance_residual"};
}

std::vector<double> ledger_values(const LedgerRow& row) {
  const Energies& e = row.energies;
  const StagePowers& p = row.powers;
  return {row.t,
          e.E_K,
          e.E_P,
          e.E_M(),
          e.E_C,
          p.dEM_dt,
          p.dEC_dt,
          p.P_V,
          p.P_delta,
          row.Q_V,
          row.Q_delta,
          row.identity_residual,
          row.balance_residual};
}

} // namespace dsph
