// The probes of a run ([[probe]]): read before the steps they are due at (at the state a
// ledger row is of), kept in the run record, and written whole as probes.csv and probes.h5
// at each checkpoint and at the end.
#pragma once

#include "probe_sampler.hpp"
#include "run_context.hpp"

#include <string>
#include <vector>

namespace dsph::app {

class ProbeWriter {
public:
  explicit ProbeWriter(RunContext& run);
  // Reads the probes due now (ledger_sample: a ledger row is taken at this state; end:
  // the run's last state). In a cut run each point is read by the rank that owns its cell
  // and shared: every rank keeps the rows. Collective when cut.
  void sample(bool ledger_sample, bool end);
  // probes.csv and probes.h5, whole, on the writing rank.
  void write_files() const;

private:
  RunContext& run_;
  ProbeSampler sampler_;
  std::vector<std::string> names_;
};

} // namespace dsph::app
