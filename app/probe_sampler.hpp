// When a run reads its [[probe]]s and what it keeps: rows of probe_columns() (io/
// probe_output.hpp) in the run record, so that checkpoints carry them and a restart goes
// on bit for bit.
#pragma once

#include "base/case.hpp"
#include "ledger_history.hpp"
#include "stepper/simulation.hpp"

#include <vector>

namespace dsph::app {

class ProbeSampler {
public:
  // rows: what the run has kept so far (a restart's), to know when each probe was last read.
  ProbeSampler(const Case& c, const LedgerHistory& rows);

  // The probes due at time t: a probe with every = 0 at each ledger sample
  // (ledger_sample), the others at the first step on or after each multiple of `every`; at
  // the end (end) every probe not yet read at this time.
  std::vector<std::size_t> due(double t, bool ledger_sample, bool end) const;
  // Reads the due probes at the simulation's state into rows.
  void sample(Simulation& sim, const std::vector<std::size_t>& due, LedgerHistory& rows) const;
  // The due probes have been read at time t (by this process or by another rank).
  void done(const std::vector<std::size_t>& due, double t);

private:
  const Case& case_;
  std::vector<double> last_; // the time each probe was last read (-1: never)
};

} // namespace dsph::app
