// The sub-commands of `deltasph`, each returning the process exit status.
#pragma once

#include "case.hpp"
#include "cli.hpp"
#include "geometry/scene.hpp"

namespace dsph::app {

int run_command(const Options& options);
int check_command(const Options& options);

// The initial particles of a case: fluid lattice, body nodes and ghosts (geometry/).
geometry::Scene build_scene(const Case& c);

} // namespace dsph::app
