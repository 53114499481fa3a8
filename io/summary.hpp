// summary.json: what a run did (particles, steps, wall time, speed, the ledger's
// closing figures), written atomically at the end of a run.
#pragma once

#include "readings/body_swing.hpp"
#include "readings/force_statistics.hpp"
#include "readings/probe_readings.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dsph::io {

// Wall seconds a run spent writing, beside its steps (wall_time_s holds both).
struct OutputTimes {
  double frames_s = 0.0;      // .vtu and .pvd of particles, bodies, trackers
  double pictures_s = 0.0;    // png/ frames
  double checkpoints_s = 0.0; // checkpoints/
  double ledger_s = 0.0;      // ledger.csv, ledger.h5, forces.csv rows (and penetration)
  double plots_s = 0.0;       // powers.png, energy.png at the end
  double total() const { return frames_s + pictures_s + checkpoints_s + ledger_s + plots_s; }
};

// [analysis] pressure_difference and recirculation over the window (probe_readings.hpp),
// with the probes' names; absent when not asked for or without samples.
struct ProbeReport {
  std::vector<std::string> pressure_probes;
  std::optional<PressureDifference> pressure_difference;
  std::string lift_body; // whose lift cycle timed half_period_after_lift_max (empty: none)
  std::string recirculation_probe;
  std::optional<Recirculation> recirculation;
  bool empty() const { return !pressure_difference && !recirculation; }
};

struct RunSummary {
  std::string case_name;
  std::string status; // "finished", "diverged", "interrupted"
  std::size_t fluid_particles = 0;
  std::size_t ghost_particles = 0;
  long steps = 0;
  double dt = 0.0;
  double end_time = 0.0;
  double wall_time_s = 0.0;
  OutputTimes output_times;
  double particle_stage_updates_per_s = 0.0;
  double final_relative_balance_residual = 0.0;
  double max_relative_identity_residual = 0.0;
  double max_relative_eq17_residual = 0.0;
  long long shepard_fallbacks = 0;          // MLS at a mirror node fell back to Shepard
  long long mirror_nodes_without_fluid = 0; // no fluid particle near the mirror node
  std::size_t particles_inside_bodies = 0;  // largest count seen at a ledger sample
  double max_penetration_dx = 0.0;          // deepest of them below the surface, in dx
  // Of those: within 0.5 dx of the surface (grazing) and deeper (entry), the largest
  // count at a sample and the samples with any; entry episodes (runs of such samples).
  std::size_t largest_grazing = 0, largest_entry = 0;
  long grazing_samples = 0, entry_samples = 0, entry_episodes = 0;
  // The particles' disorder at the end of a finished run (Simulation::velocity_noise):
  // the rms of |u_i - <u>_i| / U over the fluid with |omega| >= U / L, and its count.
  double velocity_noise_over_U = 0.0;
  std::size_t velocity_noise_particles = 0;
  std::size_t trackers = 0;
  long long tracker_projections = 0; // trackers moved out of a body or back into the tank
  // The walls' transport (wall_transport.hpp): its law, and the fluid particles whose
  // transport it corrected, summed over the Runge-Kutta stages and the most at one.
  std::string wall_transport;
  long long transport_held_particle_stages = 0, transport_held_most_at_a_stage = 0;
  long restarted_from_step = -1; // -1: not a restart
  std::string last_checkpoint;   // empty: none written
  int threads = 1;               // a rank
  std::string instruction_set;   // the pair loops' (instruction_set.hpp)
  int ranks = 1;                 // MPI ranks the run was cut among
  // Max over mean of the ranks' stage times less their exchanges (1 for one rank).
  double rank_imbalance = 1.0;
  long repartitions = 0; // times the ranks' tiles were cut again to follow the load
  std::string message;
  // Open sides (open_boundary.hpp): what crossed each, and the fluid at the end.
  struct OpenSide {
    std::string name, side; // "inflow" or "outflow"; left, right, bottom or top
    long long entered = 0, left = 0;
    double energy_carried = 0.0; // E_K + E_P + E_C carried into the fluid [J/m]
  };
  std::vector<OpenSide> open_sides;
  std::size_t fluid_particles_at_end = 0, outflow_buffer_particles = 0;
  long long trackers_dropped = 0; // trackers that left through an open side
  // Over [analysis] window, when the run has bodies and samples enough in it.
  std::optional<ForceStatistics> force_statistics;
  ProbeReport probe_readings;
  // The free bodies' swings over the same window (body_swing.hpp); empty without any.
  std::vector<BodySwing> free_bodies;
};

void write_summary(const std::filesystem::path& path, const RunSummary& s);
// analysis.json of `deltasph analyse`: {"force_statistics": ..., "probe_readings": ...},
// the objects written the same way as in summary.json, so that the two can be compared
// text for text.
void write_analysis(const std::filesystem::path& path, const ForceStatistics* f,
                    const ProbeReport& probes);
// The "status" a summary.json states; empty if the file is missing or unreadable.
std::string read_summary_status(const std::filesystem::path& path);

} // namespace dsph::io
