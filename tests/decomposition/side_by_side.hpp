// One process's Simulation and a rank's of the same run cut among the ranks, stepped
// side by side: how many sampled ledger rows differ in any bit, and every particle's
// state gathered for a comparison that does not depend on the particles' order.
#pragma once

#include "decomposition/mpi_session.hpp"
#include "decomposition/row_exchange.hpp"
#include "ledger/ledger.hpp"
#include "stepper/simulation.hpp"

#include <algorithm>
#include <vector>

namespace dsph::test {

struct SideBySide {
  long rows = 0, differing_rows = 0;
};

inline SideBySide step_side_by_side(Simulation& one, Simulation& cut, long steps, long every) {
  SideBySide s;
  for (long k = 0; k < steps; ++k) {
    const bool sample = k % every == 0;
    one.step(sample);
    cut.step(sample);
    if (!sample)
      continue;
    ++s.rows;
    s.differing_rows += ledger_values(one.sampled_row()) != ledger_values(cut.sampled_row());
  }
  return s;
}

// Every particle's (x, y, u, v, rho), sorted; from every rank on rank 0 when `gather`
// (empty elsewhere), else this process's.
inline std::vector<std::vector<double>> particle_states(const Simulation& sim, bool gather) {
  const StateView<const double> y = sim.state();
  std::vector<double> mine;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i)
    mine.insert(mine.end(), {y.r[0][i], y.r[1][i], y.u[0][i], y.u[1][i], y.rho[i]});
  std::vector<double> rows = mine;
  if (gather) {
    std::vector<std::vector<double>> out(static_cast<std::size_t>(decomposition::world_size()));
    out[0] = mine;
    rows = decomposition::exchange_rows(out, 5);
  }
  std::vector<std::vector<double>> states;
  for (std::size_t k = 0; k < rows.size(); k += 5)
    states.emplace_back(rows.begin() + static_cast<long>(k),
                        rows.begin() + static_cast<long>(k) + 5);
  std::sort(states.begin(), states.end());
  return states;
}

} // namespace dsph::test
