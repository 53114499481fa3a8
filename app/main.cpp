// Entry point of the `deltasph` command: dispatches to the sub-commands and maps
// errors to exit statuses (1 bad input, 2 divergence). Under mpirun, `run` and
// `convergence` are cut among the ranks and the first rank prints; `check` and `analyse`
// run on the first rank alone.
#include "base/input_error.hpp"
#include "base/version.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "decomposition/mpi_session.hpp"
#include "io/case_reference.hpp"
#include "run_simulation.hpp"

#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>

int main(int argc, char** argv) {
  using namespace dsph::app;
  namespace ranks = dsph::decomposition;
  Options options;
  try {
    options = parse_command_line(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "deltasph: %s\n", e.what());
    return 1;
  }
  // MPI for the commands that read a case or a run (started alone, it costs a quarter
  // of a second): the others print at once, on every rank under mpirun.
  const bool quick =
      options.command == "help" || options.command == "version" || options.command == "keys";
  std::optional<ranks::MpiSession> session;
  if (!quick)
    session.emplace(argc, argv);
  const bool cut = options.command == "run" || options.command == "convergence";
  if (!quick && !cut && !ranks::first_rank())
    return 0;
  try {
    if (options.command == "help") {
      std::fputs(help_text(), stdout);
      return 0;
    }
    if (options.command == "version") {
      std::printf("deltasph %s\n", dsph::version);
      return 0;
    }
    if (options.command == "keys") {
      std::fputs(dsph::io::case_file_reference().c_str(), stdout);
      return 0;
    }
    if (options.command == "check")
      return check_command(options);
    if (options.command == "convergence")
      return convergence_command(options);
    if (options.command == "analyse")
      return analyse_command(options);
    return run_command(options);
  } catch (const dsph::InputError& e) {
    // Found before any rank steps, by every rank alike (each reads the same input).
    if (ranks::first_rank())
      std::fprintf(stderr, "deltasph: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deltasph: error: %s\n", e.what());
    if (ranks::world_size() > 1)
      ranks::abort_all(1);
    return 1;
  }
}
