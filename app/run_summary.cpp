// summary.json of a run, and the files finished at its end.
#include "run_summary.hpp"

#include "decomposition/mpi_session.hpp"
#include "force_report.hpp"
#include "ledger_plots.hpp"
#include "neighbours/instruction_set.hpp"
#include "neighbours/parallel.hpp"
#include "probe_report.hpp"
#include "stepper/phase_clock.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dsph::app {

std::size_t fluid_now(const RunSimulation& run) {
  long long n = static_cast<long long>(run.fluid_count());
  for (const OpenSideTally& t : run.stepper().open_tally())
    n += t.entered - t.left;
  return static_cast<std::size_t>(n);
}

double relative_balance(const LedgerRow& row, const Energies& initial) {
  const double scale =
      std::max({std::abs(initial.E_M() + initial.E_C), std::abs(row.energies.E_M()),
                std::abs(row.energies.E_C), std::abs(row.Q_V), std::abs(row.Q_delta),
                std::abs(row.W_bf), std::abs(row.W_s), 1e-300});
  return std::abs(row.balance_residual) / scale;
}

io::RunSummary summary_at_start(const Case& c, const RunSimulation& run, bool restarted) {
  const Simulation& sim = run.stepper();
  io::RunSummary summary;
  summary.case_name = c.name;
  summary.fluid_particles = run.fluid_count();
  summary.ghost_particles = sim.ghosts().fixed_count(); // the open sides' buffers apart
  summary.trackers =
      sim.tracker_count() + static_cast<std::size_t>(sim.trackers_dropped()); // seeded
  summary.dt = sim.time_step().dt;
  summary.threads = thread_count();
  summary.instruction_set = instruction_set_name(pair_loop_instruction_set());
  summary.ranks = decomposition::world_size();
  summary.restarted_from_step = restarted ? sim.step_index() : -1;
  return summary;
}

void finish_run(RunContext& run, const ProbeWriter& probes,
                const std::filesystem::path& last_checkpoint, const Progress& progress,
                int status) {
  const Case& c = run.c();
  const Simulation& sim = run.sim();
  const RunRecord& record = run.record;
  io::RunSummary& summary = run.summary;
  const std::filesystem::path& out = run.out;
  run.files->ledger_csv.flush();
  run.files->forces_csv.flush();
  if (run.files->bodies_csv)
    run.files->bodies_csv->flush();
  probes.write_files();
  PhaseClock plots_clock;
  draw_ledger_plots(c, record.ledger, out / "png");
  draw_probe_plot(c, record.probes, out / "png");
  summary.force_statistics =
      report_forces(c, record.forces, c.analysis.window_start, c.analysis.window_end, out);
  summary.probe_readings =
      report_probes(c, record.probes, c.analysis.window_start, c.analysis.window_end,
                    summary.force_statistics ? &*summary.force_statistics : nullptr);
  summary.free_bodies =
      report_free_bodies(c, sim, record.bodies, c.analysis.window_start, c.analysis.window_end);
  std::vector<std::string> free_names;
  for (const std::size_t k : sim.free_bodies())
    free_names.push_back(sim.solids()[k].name);
  draw_free_body_plots(c, record.bodies, record.ledger, free_names, out / "png");
  summary.output_times.plots_s = plots_clock.lap();
  summary.steps = sim.step_index();
  summary.end_time = sim.time();
  summary.wall_time_s = progress.elapsed_s();
  const long steps_here = sim.step_index() - std::max(0L, summary.restarted_from_step);
  summary.particle_stage_updates_per_s =
      summary.wall_time_s > 0 ? 4.0 * run.run.fluid_count() * steps_here / summary.wall_time_s
                              : 0.0;
  // A cut run's counters are one process's on every rank (the fallbacks summed over the
  // ranks, the residuals of the summed powers).
  summary.max_relative_identity_residual = sim.max_relative_identity_residual();
  summary.max_relative_eq17_residual = sim.max_relative_eq17_residual();
  summary.shepard_fallbacks = sim.extension_counts().shepard;
  summary.mirror_nodes_without_fluid = sim.extension_counts().empty;
  summary.particles_inside_bodies = record.particles_inside_bodies;
  summary.max_penetration_dx = record.max_penetration_dx;
  summary.largest_grazing = record.largest_grazing;
  summary.largest_entry = record.largest_entry;
  summary.grazing_samples = record.grazing_samples;
  summary.entry_samples = record.entry_samples;
  summary.entry_episodes = record.entry_episodes;
  summary.tracker_projections = sim.tracker_projections();
  summary.wall_transport = wall_transport_name(c.scheme.wall_transport);
  summary.transport_held_particle_stages = sim.transport_held().particle_stages;
  summary.transport_held_most_at_a_stage = sim.transport_held().most_at_a_stage;
  summary.last_checkpoint = last_checkpoint.string();
  const std::vector<std::string> open_names = sim.open_side_names();
  for (std::size_t k = 0; k < open_names.size(); ++k) {
    const OpenSideTally& t = sim.open_tally()[k];
    const TankSide side = open_names[k] == "inflow" ? c.open.inflow->side : c.open.outflow->side;
    summary.open_sides.push_back(
        {open_names[k], tank_side_name(side), t.entered, t.left, t.energy});
  }
  summary.fluid_particles_at_end = fluid_now(run.run);
  summary.outflow_buffer_particles = sim.open_buffers().outflow_count();
  summary.trackers_dropped = sim.trackers_dropped();
  io::write_summary(out / "summary.json", summary);
  if (status == 0) {
    std::fprintf(stderr,
                 "deltasph: velocity noise at the end: rms |u - <u>| / U = %.3g over the %zu "
                 "fluid particles with |omega| >= U / L (<u>: the Shepard average over the "
                 "neighbours)\n",
                 summary.velocity_noise_over_U, summary.velocity_noise_particles);
    std::fprintf(stderr, "deltasph: done; relative balance residual %.3g; results in %s\n",
                 summary.final_relative_balance_residual, out.string().c_str());
  }
}

} // namespace dsph::app
