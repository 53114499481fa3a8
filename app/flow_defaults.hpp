// Defaults that depend on the flow rather than on one key: filled in after a case is
// loaded and before anything is built from it, so that check, run and convergence see the
// same case and the resolved case.toml holds the value used.
#pragma once

#include "io/case_file.hpp"

namespace dsph::app {

// A case that names no fluid.p_background gets dsph::default_background_pressure, from
// its bodies' outlines (read here) and motions. Throws InputError for a bad outline.
void resolve_flow_defaults(io::LoadedCase& loaded);

} // namespace dsph::app
