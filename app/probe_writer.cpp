// The probes of a run: read when due, written whole.
#include "probe_writer.hpp"

#include "io/probe_output.hpp"

namespace dsph::app {

ProbeWriter::ProbeWriter(RunContext& run) : run_(run), sampler_(run.c(), run.record.probes) {
  for (const Case::Probe& p : run.c().probes)
    names_.push_back(p.name);
}

void ProbeWriter::sample(bool ledger_sample, bool end) {
  Simulation& sim = run_.sim();
  const std::vector<std::size_t> due = sampler_.due(sim.time(), ledger_sample, end);
  sampler_.sample(sim, due, run_.record.probes);
  sampler_.done(due, sim.time());
}

void ProbeWriter::write_files() const {
  if (run_.writer())
    io::write_probe_files(run_.out, names_, run_.record.probes.rows);
}

} // namespace dsph::app
