// A case as a run reads it: loaded the one way `run`, `check`, `convergence` and the
// benchmark load one, with the defaults that depend on the flow rather than on one key
// filled in after it is loaded and before anything is built from it, so that every
// command sees the same case and the resolved case.toml holds the values used.
#pragma once

#include "io/case_file.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dsph::app {

// A case that names no fluid.p_background gets dsph::default_background_pressure, from
// its bodies' outlines (read here) and motions. Throws InputError for a bad outline.
void resolve_flow_defaults(io::LoadedCase& loaded);

// The case file with the --set overrides, at the resolution D/dx when a command gives one
// as a number, and its flow's defaults. Throws InputError.
io::LoadedCase load_run_case(const std::filesystem::path& path,
                             const std::vector<std::string>& overrides,
                             std::optional<double> D_over_dx = std::nullopt);

} // namespace dsph::app
