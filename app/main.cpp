// Entry point of the `deltasph` command: dispatches to the sub-commands and maps
// errors to exit statuses (1 bad input, 2 divergence). Under mpirun, `run` and
// `convergence` are cut among the ranks and the first rank prints; the other commands
// run on the first rank alone.
#include "base/input_error.hpp"
#include "base/version.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "io/case_reference.hpp"
#include "run_simulation.hpp"

#include <cstdio>
#include <exception>
#include <stdexcept>

int main(int argc, char** argv) {
  using namespace dsph::app;
  const Ranks ranks(argc, argv);
  Options options;
  try {
    options = parse_command_line(argc, argv);
  } catch (const std::invalid_argument& e) {
    if (first_rank())
      std::fprintf(stderr, "deltasph: %s\n", e.what());
    return 1;
  }
  const bool cut = options.command == "run" || options.command == "convergence";
  if (!cut && !first_rank())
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
    if (first_rank())
      std::fprintf(stderr, "deltasph: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deltasph: error: %s\n", e.what());
    if (rank_count() > 1)
      abort_ranks(1);
    return 1;
  }
}
