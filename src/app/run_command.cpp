// `deltasph run`: load the case, set up the particles, advance to time.end and
// write the resolved case, the ledger and the summary.
#include "commands.hpp"

#include "atomic_file.hpp"
#include "case_file.hpp"
#include "csv_table.hpp"
#include "geometry/case_scene.hpp"
#include "initial_conditions.hpp"
#include "input_error.hpp"
#include "output_frames.hpp"
#include "parallel.hpp"
#include "pictures.hpp"
#include "progress.hpp"
#include "simulation.hpp"
#include "summary.hpp"
#include "vtk_series.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace dsph::app {

namespace {

io::LoadedCase load(const Options& o) {
  return o.case_path ? io::load_case(*o.case_path, o.overrides)
                     : io::load_default_case(o.overrides);
}

double relative_balance(const LedgerRow& row, const Energies& initial) {
  const double scale =
      std::max({std::abs(initial.E_M() + initial.E_C), std::abs(row.energies.E_M()),
                std::abs(row.energies.E_C), std::abs(row.Q_V), std::abs(row.Q_delta),
                std::abs(row.W_bf), std::abs(row.W_s), 1e-300});
  return std::abs(row.balance_residual) / scale;
}

// forces.csv: per body, the force of the fluid on it (minus eq. 12) and its
// coefficients against the direction of its motion (DESIGN.md).
std::vector<std::string> force_columns(const Simulation& sim) {
  std::vector<std::string> c = {"t"};
  for (const Solid& s : sim.solids())
    if (!s.is_walls())
      for (const char* k : {"Fx_p", "Fy_p", "Fx_v", "Fy_v", "Cd_p", "Cd_v", "Cl_p", "Cl_v"})
        c.push_back(s.name + ":" + k);
  return c;
}

std::vector<double> force_values(const Simulation& sim, const LedgerRow& row) {
  const Case& c = sim.case_data();
  const double q = 0.5 * c.fluid.rho0 * c.reference.U * c.reference.U * c.reference.L;
  std::vector<double> v = {row.t};
  for (std::size_t k = 0; k < sim.solids().size(); ++k) {
    const Solid& s = sim.solids()[k];
    if (s.is_walls())
      continue;
    const Vec& U = s.motion.velocity;
    const Vec e = U.norm() > 0 ? Vec(U / U.norm()) : Vec(1.0, 0.0);
    const Vec e_perp(-e[1], e[0]);
    const Vec Fp = -row.powers.force[k].pressure; // fluid on body
    const Vec Fv = -row.powers.force[k].viscous;
    v.insert(v.end(), {Fp[0], Fp[1], Fv[0], Fv[1], -Fp.dot(e) / q, -Fv.dot(e) / q,
                       Fp.dot(e_perp) / q, Fv.dot(e_perp) / q});
  }
  return v;
}

} // namespace

int run_command(const Options& options) {
  const io::LoadedCase loaded = load(options);
  if (options.threads > 0)
    set_thread_count(options.threads);
  const std::filesystem::path out = options.out_dir ? *options.out_dir : "out/" + loaded.data.name;
  return run_case(loaded, out).status;
}

RunOutcome run_case(const io::LoadedCase& loaded, const std::filesystem::path& out) {
  const Case& c = loaded.data;
  const geometry::Scene scene =
      geometry::build_scene(c); // checks the geometry before anything runs
  std::filesystem::create_directories(out);
  RunOutcome outcome;
  write_file_atomically((out / "case.toml").string(), loaded.resolved_toml);

  Simulation sim(c, initial_particles(c, scene.fluid), geometry::make_solids(c, scene));
  const TimeStep& ts = sim.time_step();
  std::fprintf(stderr,
               "deltasph: %s, %zu fluid and %zu ghost particles, dt = %.4g s (%s limit), %ld "
               "steps -> %s\n",
               c.name.c_str(), sim.fluid_count(), sim.ghosts().size(), ts.dt, ts.limited_by.c_str(),
               ts.steps, out.string().c_str());

  io::CsvTable ledger(out / "ledger.csv", ledger_columns(sim.solid_names()));
  io::CsvTable forces(out / "forces.csv", force_columns(sim));
  io::VtkSeries particles(out, "particles");
  std::optional<io::VtkSeries> bodies;
  if (!c.bodies.empty())
    bodies.emplace(out, "body");
  long frames_written = 0;
  double last_frame_time = -1.0;
  // Frames at the first step on or after each multiple of time.vtu_every, and at the end.
  auto write_frames = [&](bool last) {
    if (c.time.vtu_every <= 0.0 || sim.time() == last_frame_time)
      return;
    const double due = frames_written * c.time.vtu_every;
    if (!last && sim.time() < due - 1e-9 * ts.dt)
      return;
    const io::ParticleFrame frame = particle_frame(sim);
    const io::OutlineFrame outlines = outline_frame(sim);
    particles.write(frame);
    if (bodies)
      bodies->write(outlines);
    draw_pictures(c, frame, outlines, sim.fluid_count(), out / "png",
                  static_cast<long>(particles.frames()) - 1);
    ++frames_written;
    last_frame_time = sim.time();
    while (frames_written * c.time.vtu_every <= sim.time() + 1e-9 * ts.dt)
      ++frames_written; // a step longer than vtu_every writes once
  };
  write_frames(false);
  io::RunSummary summary;
  summary.case_name = c.name;
  summary.fluid_particles = sim.fluid_count();
  summary.ghost_particles = sim.ghosts().size();
  summary.dt = ts.dt;
  summary.threads = thread_count();
  Progress progress(ts.steps, c.time.end);
  int status = 0;
  auto record = [&](const LedgerRow& row) {
    outcome.rows.push_back(row);
    ledger.append(ledger_values(row));
    forces.append(force_values(sim, row));
    const Simulation::Penetration inside = sim.particles_inside_bodies();
    const double depth = inside.max_depth / c.resolution.dx;
    if (inside.count > summary.particles_inside_bodies || depth > summary.max_penetration_dx)
      std::fprintf(stderr,
                   "\ndeltasph: warning: %zu fluid particles inside a body at t = %.6g, the "
                   "deepest %.3g dx below its surface\n",
                   inside.count, row.t, depth);
    summary.particles_inside_bodies = std::max(summary.particles_inside_bodies, inside.count);
    summary.max_penetration_dx = std::max(summary.max_penetration_dx, depth);
  };
  try {
    while (sim.step_index() < ts.steps) {
      const bool sample = sim.step_index() % c.time.ledger_every_steps == 0;
      sim.step(sample);
      if (sample)
        record(sim.sampled_row());
      if (sim.step_index() < ts.steps)
        write_frames(false);
      progress.update(sim.step_index(), sim.time());
    }
    const LedgerRow last = sim.current_row();
    record(last);
    write_frames(true);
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
  forces.flush();
  summary.steps = sim.step_index();
  summary.end_time = sim.time();
  summary.wall_time_s = progress.elapsed_s();
  summary.particle_stage_updates_per_s =
      summary.wall_time_s > 0 ? 4.0 * sim.fluid_count() * sim.step_index() / summary.wall_time_s
                              : 0.0;
  summary.max_relative_identity_residual = sim.max_relative_identity_residual();
  summary.max_relative_eq17_residual = sim.max_relative_eq17_residual();
  summary.shepard_fallbacks = sim.extension_counts().shepard;
  summary.mirror_nodes_without_fluid = sim.extension_counts().empty;
  io::write_summary(out / "summary.json", summary);
  if (status == 0)
    std::fprintf(stderr, "deltasph: done; relative balance residual %.3g; results in %s\n",
                 summary.final_relative_balance_residual, out.string().c_str());
  outcome.status = status;
  return outcome;
}

} // namespace dsph::app
