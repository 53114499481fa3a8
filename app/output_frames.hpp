// The particle and body frames written for ParaView: the simulation's current state
// gathered into the plain arrays io/ writes.
#pragma once

#include "io/particle_output.hpp"
#include "stepper/simulation.hpp"

namespace dsph::app {

// The fluid particles the simulation holds (a cut run: this rank's own), then every
// ghost unless told not to, at the current state (it calls output_fields() and
// collect_ghosts()). Collective when cut.
io::ParticleFrame particle_frame(Simulation& sim, bool with_ghosts = true);
io::OutlineFrame outline_frame(const Simulation& sim);
// The trackers, wrapped into the tank, with their velocities at the last
// output_fields() (call particle_frame first).
io::TrackerFrame tracker_frame(const Simulation& sim);

} // namespace dsph::app
