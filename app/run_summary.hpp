// summary.json of a run: what is known at its start, and at its end the tables flushed,
// the plots, the force and probe statistics over the analysis window, the run's counters
// and the last lines printed.
#pragma once

#include "ledger/ledger.hpp"
#include "probe_writer.hpp"
#include "progress.hpp"
#include "run_context.hpp"

#include <filesystem>

namespace dsph::app {

// Every rank's fluid particles now: the start's, and what came in and went out since.
std::size_t fluid_now(const RunSimulation& run);
// |balance residual of eq. (21)| over the largest of the energies and integrals.
double relative_balance(const LedgerRow& row, const Energies& initial);

// The figures known before the first step (a restart's: restarted_from_step).
io::RunSummary summary_at_start(const Case& c, const RunSimulation& run, bool restarted);

// On the writing rank, after the last step: the files finished and summary.json written;
// status 0 (finished) also prints the velocity noise and where the results are.
void finish_run(RunContext& run, const ProbeWriter& probes,
                const std::filesystem::path& last_checkpoint, const Progress& progress, int status);

} // namespace dsph::app
