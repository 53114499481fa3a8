// The command line of `deltasph`: sub-commands, options and the help text.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dsph::app {

struct Options {
  std::string command; // "run", "check", "help", "version"
  std::optional<std::string> case_path;
  std::optional<std::string> out_dir;
  std::vector<std::string> overrides;
  int threads = 0;                    // 0: all cores
  std::vector<double> resolutions;    // convergence: D/dx values
  bool reuse = false;                 // convergence: read back finished runs of the same case
  std::optional<std::string> restart; // run: the checkpoint to continue from
  // analyse: the window [t0, t1] of the force statistics (default the case's).
  std::optional<std::pair<double, double>> window;
};

// Throws std::invalid_argument with a message for a bad command line.
Options parse_command_line(int argc, char** argv);
const char* help_text();

} // namespace dsph::app
