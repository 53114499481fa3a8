// When a run reads its [[probe]]s and what it keeps: rows of probe_columns() (io/
// probe_output.hpp) in the run record, so that checkpoints carry them and a restart goes
// on bit for bit.
#pragma once

#include "case.hpp"
#include "ledger_history.hpp"
#include "simulation.hpp"

#include <vector>

namespace dsph::app {

class ProbeSampler {
public:
  // rows: what the run has kept so far (a restart's), to know when each probe was last read.
  ProbeSampler(const Case& c, const LedgerHistory& rows);

  // Reads the probes that are due at the simulation's time into rows: a probe with every = 0
  // at each ledger sample (ledger_sample), the others at the first step on or after each
  // multiple of `every`; at the end (end) every probe not yet read at this time.
  void sample(Simulation& sim, bool ledger_sample, bool end, LedgerHistory& rows);

private:
  const Case& case_;
  std::vector<double> last_; // the time each probe was last read (-1: never)
};

} // namespace dsph::app
