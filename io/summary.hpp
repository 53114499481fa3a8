// summary.json: what a run did (particles, steps, wall time, speed, the ledger's
// closing figures), written atomically at the end of a run.
#pragma once

#include <filesystem>
#include <string>

namespace dsph::io {

struct RunSummary {
  std::string case_name;
  std::string status; // "finished", "diverged"
  std::size_t fluid_particles = 0;
  std::size_t ghost_particles = 0;
  long steps = 0;
  double dt = 0.0;
  double end_time = 0.0;
  double wall_time_s = 0.0;
  double particle_stage_updates_per_s = 0.0;
  double final_relative_balance_residual = 0.0;
  double max_relative_identity_residual = 0.0;
  int threads = 1;
  std::string message;
};

void write_summary(const std::filesystem::path& path, const RunSummary& s);

} // namespace dsph::io
