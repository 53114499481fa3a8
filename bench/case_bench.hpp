// The whole step of a case (fluid, ghost extension, trackers, ledger) at a chosen
// particle count, timed phase by phase.
#pragma once

#include <string>
#include <vector>

namespace dsph::bench {

// Loads the case, sets resolution.D_over_dx so that the tank holds about `particles`
// fluid particles, advances `steps` steps after one warm-up step (sampling the ledger as
// a run does) and prints one JSON line. `settings` are applied as `deltasph run --set`
// does (e.g. "scheme.shifting=delta_plus"), before the resolution.
void bench_case(const std::string& case_path, const std::vector<std::string>& settings,
                long particles, int threads, int steps);

} // namespace dsph::bench
