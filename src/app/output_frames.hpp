// The particle and body frames written for ParaView: the simulation's current state
// gathered into the plain arrays io/ writes.
#pragma once

#include "particle_output.hpp"
#include "simulation.hpp"

namespace dsph::app {

// The fluid particles the simulation holds (a cut run: this rank's own), then every
// ghost, at the current state (it calls output_fields()). Collective when cut.
io::ParticleFrame particle_frame(Simulation& sim);
// Particles `first` to `first + count` of a frame as rows of frame_row_width values
// (its arrays' in the order of ParticleFrame, the integers exactly), and rows appended
// to a frame, for gathering a cut run's frame on one rank.
constexpr std::size_t frame_row_width = 19;
std::vector<double> frame_rows(const io::ParticleFrame& frame, std::size_t first,
                               std::size_t count);
void append_frame_rows(const std::vector<double>& rows, io::ParticleFrame& frame);
io::OutlineFrame outline_frame(const Simulation& sim);
// The trackers, wrapped into the tank, with their velocities at the last
// output_fields() (call particle_frame first).
io::TrackerFrame tracker_frame(const Simulation& sim);

} // namespace dsph::app
