// The sub-commands of `deltasph`, each returning the process exit status.
#pragma once

#include "cli.hpp"

namespace dsph::app {

int run_command(const Options& options);
int check_command(const Options& options);

} // namespace dsph::app
