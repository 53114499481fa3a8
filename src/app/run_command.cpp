// `deltasph run`: load the case, set up the particles, advance to time.end and
// write the resolved case, the ledger and the summary.
#include "commands.hpp"

#include "atomic_file.hpp"
#include "case_file.hpp"
#include "csv_table.hpp"
#include "initial_conditions.hpp"
#include "input_error.hpp"
#include "parallel.hpp"
#include "progress.hpp"
#include "simulation.hpp"
#include "summary.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace dsph::app {

namespace {

io::LoadedCase load(const Options& o) {
  return o.case_path ? io::load_case(*o.case_path, o.overrides)
                     : io::load_default_case(o.overrides);
}

double relative_balance(const LedgerRow& row, const Energies& initial) {
  const double scale =
      std::max({std::abs(initial.E_M() + initial.E_C), std::abs(row.energies.E_M()),
                std::abs(row.energies.E_C), std::abs(row.Q_V), std::abs(row.Q_delta), 1e-300});
  return std::abs(row.balance_residual) / scale;
}

} // namespace

int run_command(const Options& options) {
  const io::LoadedCase loaded = load(options);
  const Case& c = loaded.data;
  const geometry::Scene scene = build_scene(c); // checks the geometry before anything runs
  if (!scene.solids.empty())
    throw InputError(loaded.source +
                     ": solid bodies and tank walls cannot be run yet (the boundary "
                     "issue); `deltasph check` builds and checks them; make every axis "
                     "periodic and remove [[body]] to run");
  if (options.threads > 0)
    set_thread_count(options.threads);
  const std::filesystem::path out = options.out_dir ? *options.out_dir : "out/" + c.name;
  std::filesystem::create_directories(out);
  write_file_atomically((out / "case.toml").string(), loaded.resolved_toml);

  Simulation sim(c, fill_tank(c));
  const TimeStep& ts = sim.time_step();
  std::fprintf(stderr,
               "deltasph: %s, %zu fluid particles, dt = %.4g s (%s limit), %ld steps -> %s\n",
               c.name.c_str(), sim.fluid_count(), ts.dt, ts.limited_by.c_str(), ts.steps,
               out.string().c_str());

  io::CsvTable ledger(out / "ledger.csv", ledger_columns());
  io::RunSummary summary;
  summary.case_name = c.name;
  summary.fluid_particles = sim.fluid_count();
  summary.dt = ts.dt;
  summary.threads = thread_count();
  Progress progress(ts.steps, c.time.end);
  int status = 0;
  try {
    while (sim.step_index() < ts.steps) {
      const bool sample = sim.step_index() % c.time.ledger_every_steps == 0;
      sim.step(sample);
      if (sample)
        ledger.append(ledger_values(sim.sampled_row()));
      progress.update(sim.step_index(), sim.time());
    }
    const LedgerRow last = sim.current_row();
    ledger.append(ledger_values(last));
    summary.status = "finished";
    summary.final_relative_balance_residual = relative_balance(last, sim.initial_energies());
    progress.finish(sim.step_index(), sim.time());
  } catch (const Divergence& e) {
    std::fprintf(stderr, "\ndeltasph: %s\n", e.what());
    summary.status = "diverged";
    summary.message = e.what();
    status = 2;
  }
  ledger.flush();
  summary.steps = sim.step_index();
  summary.end_time = sim.time();
  summary.wall_time_s = progress.elapsed_s();
  summary.particle_stage_updates_per_s =
      summary.wall_time_s > 0 ? 4.0 * sim.fluid_count() * sim.step_index() / summary.wall_time_s
                              : 0.0;
  summary.max_relative_identity_residual = sim.max_relative_identity_residual();
  io::write_summary(out / "summary.json", summary);
  if (status == 0)
    std::fprintf(stderr, "deltasph: done; relative balance residual %.3g; results in %s\n",
                 summary.final_relative_balance_residual, out.string().c_str());
  return status;
}

} // namespace dsph::app
