#include "case_bench.hpp"

#include "case_file.hpp"
#include "geometry/case_scene.hpp"
#include "initial_conditions.hpp"
#include "parallel.hpp"
#include "simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace dsph::bench {

namespace {

// The peak resident memory of the process [bytes], from /proc/self/status (VmHWM).
double peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0)
      return 1024.0 * std::stod(line.substr(6));
  return 0.0;
}

} // namespace

void bench_case(const std::string& case_path, long particles, int threads, int steps) {
  set_thread_count(threads);
  const io::LoadedCase probe = io::load_case(case_path);
  const Case& p = probe.data;
  const double area = p.domain.length(0) * p.domain.length(1);
  const double dx = std::sqrt(area / static_cast<double>(particles));
  const io::LoadedCase loaded =
      io::load_case(case_path, {"resolution.D_over_dx=" + std::to_string(p.reference.L / dx)});
  const Case& c = loaded.data;
  const geometry::Scene scene = geometry::build_scene(c);
  Simulation sim(c, initial_particles(c, scene.fluid), geometry::make_solids(c, scene));
  sim.step(true); // warm up: first-touch allocation
  sim.reset_phase_times();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k)
    sim.step(sim.step_index() % c.time.ledger_every_steps == 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double n = static_cast<double>(sim.fluid_count());
  const double stages = 4.0 * steps;
  const double pairs = static_cast<double>(sim.pair_count());
  const PhaseTimes& t = sim.phase_times();
  auto share = [seconds](double x) { return x / seconds; };
  std::printf("{\"case\": \"%s\", \"D_over_dx\": %.4g, \"particles\": %zu, \"ghosts\": %zu, "
              "\"trackers\": %zu, \"threads\": %d, \"steps\": %d, \"seconds_per_step\": %.4g, "
              "\"particle_stage_updates_per_s\": %.4g, \"pair_interactions_per_s\": %.4g, "
              "\"neighbours_per_particle\": %.1f, \"bytes_per_particle\": %.1f, "
              "\"peak_resident_bytes_per_particle\": %.1f, \"phase_share\": {\"grid\": %.3f, "
              "\"ghosts\": %.3f, \"density_gradient\": %.3f, \"rhs_with_ledger_sums\": %.3f, "
              "\"trackers\": %.3f, \"ledger\": %.3f, \"sort\": %.3f, \"rk4_update\": %.3f, "
              "\"checks\": %.3f}}\n",
              c.name.c_str(), c.reference.L / c.resolution.dx, sim.fluid_count(),
              sim.ghosts().size(), sim.tracker_count(), threads, steps, seconds / steps,
              n * stages / seconds, pairs * stages / seconds, pairs / n, sim.memory_bytes() / n,
              peak_resident_bytes() / n, share(t.grid), share(t.ghosts), share(t.density_gradient),
              share(t.rhs), share(t.trackers), share(t.ledger), share(t.sort), share(t.update),
              share(t.checks));
  std::fflush(stdout);
}

} // namespace dsph::bench
