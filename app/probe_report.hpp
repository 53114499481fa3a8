// The probe readings a case asks for in [analysis] (probe_readings.hpp) over a window:
// computed from the rows of probes.csv, printed on stdout. The run does it at its end and
// `deltasph analyse` again from the files, with the same rows.
#pragma once

#include "base/case.hpp"
#include "io/summary.hpp"
#include "ledger_history.hpp"

#include <filesystem>

namespace dsph::app {

// probes.csv as the rows report_probes reads (each probe by its index in c.probes);
// std::runtime_error naming the file and line for a row it cannot read.
LedgerHistory read_probe_rows(const std::filesystem::path& path, const Case& c);

// `forces`: the force statistics over the same window, whose first shedding body's lift
// cycle times the pressure difference's reading half a period after its maximum.
io::ProbeReport report_probes(const Case& c, const LedgerHistory& probes, double window_start,
                              double window_end, const ForceStatistics* forces = nullptr);

} // namespace dsph::app
