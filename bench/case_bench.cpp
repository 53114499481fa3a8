#include "case_bench.hpp"

#include "app/flow_defaults.hpp"
#include "fluid/initial_conditions.hpp"
#include "geometry/case_scene.hpp"
#include "io/case_file.hpp"
#include "neighbours/parallel.hpp"
#include "stepper/simulation.hpp"

#include "decomposition/distributed_fluid.hpp"
#include "decomposition/mpi_session.hpp"
#include "decomposition/row_exchange.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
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

// Under mpirun: the same steps cut among the ranks, one JSON line from rank 0 with the
// whole run's figures and each rank's.
void bench_ranks(const Case& c, const geometry::RunStart& run_start, int threads, int steps) {
  using namespace decomposition;
  const FluidParticles& all = run_start.fluid;
  auto cut = std::make_shared<DistributedFluid>(c, all);
  Simulation sim(c, cut->own_particles(), run_start.solids, cut);
  sim.step(true);
  sim.reset_phase_times();
  const double exchanged = cut->exchange_s();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k)
    sim.step(sim.step_index() % c.time.ledger_every_steps == 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Each rank's: its particles, stage time less exchanges, exchanges, halo bytes and
  // messages of the last stage, its phases (exchanges in them).
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
  const PhaseTimes& t = sim.phase_times();
  outgoing[0] = {static_cast<double>(sim.fluid_count()),
                 t.evaluate - (cut->exchange_s() - exchanged),
                 cut->exchange_s() - exchanged,
                 cut->halo_bytes(),
                 2.0 * cut->halo_neighbours(),
                 t.grid,
                 t.ghosts,
                 t.density_gradient,
                 t.rhs,
                 t.trackers,
                 t.sort + t.update + t.checks};
  constexpr std::size_t width = 11;
  const std::vector<double> rows = exchange_rows(outgoing, width);
  if (world_rank() != 0)
    return;
  const double stages = 4.0 * steps;
  double busy_total = 0, busy_max = 0, halo = 0, messages = 0;
  std::string per_rank;
  for (std::size_t k = 0; k < rows.size(); k += width) {
    busy_total += rows[k + 1];
    busy_max = std::max(busy_max, rows[k + 1]);
    halo += rows[k + 3];
    messages += rows[k + 4];
    char one[400];
    auto share = [&](std::size_t at) { return rows[k + at] / seconds; };
    std::snprintf(one, sizeof one,
                  "%s{\"particles\": %.0f, \"particle_stage_updates_per_s\": %.4g, "
                  "\"exchange_share\": %.3f, \"phase_share\": {\"grid\": %.3f, \"ghosts\": "
                  "%.3f, \"density_gradient\": %.3f, \"rhs_with_ledger_sums\": %.3f, "
                  "\"trackers\": %.3f, \"sort_update_checks\": %.3f}}",
                  per_rank.empty() ? "" : ", ", rows[k], rows[k] * stages / seconds, share(2),
                  share(5), share(6), share(7), share(8), share(9), share(10));
    per_rank += one;
  }
  const double ranks = static_cast<double>(world_size());
  std::printf("{\"case\": \"%s\", \"D_over_dx\": %.4g, \"particles\": %zu, \"ghosts\": %zu, "
              "\"trackers\": %zu, \"ranks\": %d, \"threads\": %d, \"steps\": %d, "
              "\"seconds_per_step\": %.4g, \"particle_stage_updates_per_s\": %.4g, "
              "\"halo_bytes_per_stage\": %.4g, \"halo_messages_per_stage\": %.0f, "
              "\"imbalance\": %.3f, \"repartitions\": %ld, \"per_rank\": [%s]}\n",
              c.name.c_str(), c.reference.L / c.resolution.dx, all.size(), sim.ghosts().size(),
              sim.tracker_count(), world_size(), threads, steps, seconds / steps,
              static_cast<double>(all.size()) * stages / seconds, halo, messages,
              busy_total > 0 ? busy_max * ranks / busy_total : 1.0, cut->repartitions(),
              per_rank.c_str());
  std::fflush(stdout);
}

void bench_case(const std::string& case_path, const std::vector<std::string>& settings,
                long particles, int threads, int steps) {
  set_thread_count(threads);
  const io::LoadedCase probe = io::load_case(case_path, settings);
  const Case& p = probe.data;
  const double area = p.domain.length(0) * p.domain.length(1);
  const double dx = std::sqrt(area / static_cast<double>(particles));
  const io::LoadedCase loaded = app::load_run_case(case_path, settings, p.reference.L / dx);
  const Case& c = loaded.data;
  geometry::RunStart run_start = geometry::prepare_run(c); // as `deltasph run` sets it up
  if (decomposition::world_size() > 1)
    return bench_ranks(c, run_start, threads, steps);
  Simulation sim(c, std::move(run_start.fluid), std::move(run_start.solids));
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
