// Fluid particles inside bodies, as a run records them at each ledger sample: grazing
// (within half a spacing of the surface, a particle that skims it) counted apart from
// entry (deeper), and a warning once per entry episode saying where and when.
#pragma once

#include "run_checkpoint.hpp"
#include "stepper/simulation.hpp"

namespace dsph::app {

// Depth below the surface, in dx, up to which a particle inside a body is grazing.
inline constexpr double kGrazingDepth = 0.5;

// Adds one sample to the record; warns on stderr when an entry episode starts.
void note_penetration(const Simulation::Penetration& inside, const Simulation& sim, double t,
                      RunRecord& record);

} // namespace dsph::app
