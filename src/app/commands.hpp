// The sub-commands of `deltasph`, each returning the process exit status.
#pragma once

#include "case_file.hpp"
#include "cli.hpp"
#include "ledger.hpp"

#include <filesystem>
#include <vector>

namespace dsph::app {

int run_command(const Options& options);
int check_command(const Options& options);
int convergence_command(const Options& options);

// One run of a loaded case into `out`: the exit status and the ledger rows.
struct RunOutcome {
  int status = 0;
  std::vector<LedgerRow> rows;
};
RunOutcome run_case(const io::LoadedCase& loaded, const std::filesystem::path& out);

} // namespace dsph::app
