// The particle and body frames written for ParaView: the simulation's current state
// gathered into the plain arrays io/ writes.
#pragma once

#include "particle_output.hpp"
#include "simulation.hpp"

namespace dsph::app {

io::ParticleFrame particle_frame(Simulation& sim);
io::OutlineFrame outline_frame(const Simulation& sim);
// The trackers, wrapped into the tank, with their velocities at the last
// output_fields() (call particle_frame first).
io::TrackerFrame tracker_frame(const Simulation& sim);

} // namespace dsph::app
