// The sub-commands of `deltasph`, each returning the process exit status.
#pragma once

#include "cli.hpp"
#include "io/case_file.hpp"
#include "ledger_history.hpp"
#include "run_checkpoint.hpp"

#include <filesystem>
#include <vector>

namespace dsph::app {

int run_command(const Options& options);
int check_command(const Options& options);
int convergence_command(const Options& options);
int analyse_command(const Options& options);

// One run of a loaded case into `out`: the exit status and the ledger's rows.
struct RunOutcome {
  int status = 0;
  LedgerHistory ledger;
};
// A checkpoint to continue from, read and checked against the case.
struct Restart {
  std::filesystem::path file;
  RunCheckpoint checkpoint;
};
RunOutcome run_case(const io::LoadedCase& loaded, const std::filesystem::path& out,
                    const Restart* restart = nullptr);

} // namespace dsph::app
