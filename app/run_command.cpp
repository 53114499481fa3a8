// `deltasph run`: load the case (or a checkpoint), set up the particles, advance to
// time.end and write the resolved case, the ledger, the frames, the pictures, the
// checkpoints and the summary.
#include "commands.hpp"
#include "flow_defaults.hpp"
#include "force_report.hpp"
#include "io/probe_output.hpp"
#include "probe_report.hpp"
#include "probe_sampler.hpp"
#include "readings/probes.hpp"
#include "surface_output.hpp"

#include "base/atomic_file.hpp"
#include "base/input_error.hpp"
#include "bodies/body_clearance.hpp"
#include "fluid/initial_conditions.hpp"
#include "geometry/case_scene.hpp"
#include "io/case_file.hpp"
#include "io/csv_table.hpp"
#include "io/ledger_h5.hpp"
#include "io/summary.hpp"
#include "io/vtk_series.hpp"
#include "ledger_plots.hpp"
#include "neighbours/instruction_set.hpp"
#include "neighbours/parallel.hpp"
#include "output_frames.hpp"
#include "penetration_record.hpp"
#include "pictures.hpp"
#include "progress.hpp"
#include "render/particle_pictures.hpp"
#include "run_checkpoint.hpp"
#include "run_simulation.hpp"
#include "signals.hpp"
#include "stepper/phase_clock.hpp"
#include "stepper/simulation.hpp"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace dsph::app {

namespace {

io::LoadedCase load(const Options& o, const RunCheckpoint* checkpoint) {
  io::LoadedCase loaded =
      o.case_path ? io::load_case(*o.case_path, o.overrides)
      : checkpoint // the checkpoint's own case; its file paths are absolute
          ? io::load_case_text(checkpoint->case_toml, *o.restart + " (its case)", ".", o.overrides)
          : io::load_default_case(o.overrides);
  resolve_flow_defaults(loaded);
  return loaded;
}

// A restart writes into the run folder that holds checkpoints/FILE, unless told.
std::filesystem::path output_folder(const Options& o, const Case& c) {
  if (o.out_dir)
    return *o.out_dir;
  if (o.restart) {
    const std::filesystem::path folder = std::filesystem::path(*o.restart).parent_path();
    if (folder.filename() == "checkpoints")
      return folder.parent_path().empty() ? "." : folder.parent_path();
  }
  return "out/" + c.name;
}

double relative_balance(const LedgerRow& row, const Energies& initial) {
  const double scale =
      std::max({std::abs(initial.E_M() + initial.E_C), std::abs(row.energies.E_M()),
                std::abs(row.energies.E_C), std::abs(row.Q_V), std::abs(row.Q_delta),
                std::abs(row.W_bf), std::abs(row.W_s), 1e-300});
  return std::abs(row.balance_residual) / scale;
}

// Every rank's fluid particles now: the start's, and what came in and went out since.
std::size_t fluid_now(const RunSimulation& run) {
  long long n = static_cast<long long>(run.fluid_count());
  for (const OpenSideTally& t : run.stepper().open_tally())
    n += t.entered - t.left;
  return static_cast<std::size_t>(n);
}

// forces.csv: per body, the force of the fluid on it (minus eq. 12) and its
// coefficients against the direction of its motion (the README, "Outputs").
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
    const Vec e = drag_direction(s, c);
    const Vec e_perp = lift_direction(s, c);
    const Vec Fp = -row.powers.force[k].pressure; // fluid on body
    const Vec Fv = -row.powers.force[k].viscous;
    v.insert(v.end(), {Fp[0], Fp[1], Fv[0], Fv[1], -Fp.dot(e) / q, -Fv.dot(e) / q,
                       Fp.dot(e_perp) / q, Fv.dot(e_perp) / q});
  }
  return v;
}

} // namespace

int run_command(const Options& options) {
  if (options.threads > 0)
    set_thread_count(options.threads);
  std::optional<Restart> restart;
  if (options.restart)
    restart = Restart{*options.restart, read_run_checkpoint(*options.restart)};
  const io::LoadedCase loaded = load(options, restart ? &restart->checkpoint : nullptr);
  if (restart)
    check_same_case(restart->checkpoint.case_toml, loaded.resolved_toml, restart->file);
  return run_case(loaded, output_folder(options, loaded.data), restart ? &*restart : nullptr)
      .status;
}

// The tables and series of a run's folder, held by the rank that writes them. They hold
// what the run wrote before its checkpoint, and go on from there.
struct RunFiles {
  RunFiles(const std::filesystem::path& out, const RunRecord& record, bool bodies, bool trackers)
      : ledger_csv(out / "ledger.csv", record.ledger.columns),
        forces_csv(out / "forces.csv", record.forces.columns),
        ledger_h5(out / "ledger.h5", record.ledger.columns, record.ledger.rows),
        particles(out, "particles") {
    for (const std::vector<double>& row : record.ledger.rows)
      ledger_csv.append(row);
    for (const std::vector<double>& row : record.forces.rows)
      forces_csv.append(row);
    if (bodies)
      body.emplace(out, "body");
    if (trackers)
      tracker.emplace(out, "trackers");
  }
  void resume(const RunRecord& record) {
    particles.resume(record.particle_frames);
    if (body)
      body->resume(record.body_frames);
    if (tracker)
      tracker->resume(record.tracker_frames);
  }
  io::CsvTable ledger_csv, forces_csv;
  io::LedgerH5 ledger_h5;
  io::VtkSeries particles;
  std::optional<io::VtkSeries> body, tracker;
};

RunOutcome run_case(const io::LoadedCase& loaded, const std::filesystem::path& out,
                    const Restart* restart) {
  const Case& c = loaded.data;
  geometry::Scene scene = geometry::build_scene(c); // checks the geometry before anything runs
  const std::vector<Solid> solids = geometry::make_solids(c, scene);
  const TimeStep steps = choose_time_step(c);
  check_motion_clearance(solids, c.domain, kernel_clearance(c), steps.dt,
                         steps.steps); // and the bodies' paths
  check_probes(c, solids);
  FluidParticles fluid = initial_particles(c, scene.fluid);
  std::vector<Vec>().swap(scene.fluid); // not held through the run (16 bytes a particle)
  // One process, or this rank's part of a run cut among the ranks (run_simulation.hpp).
  std::optional<RunSimulation> run;
  try {
    run.emplace(c, std::move(fluid), solids, restart ? &restart->checkpoint.simulation : nullptr);
  } catch (const std::invalid_argument& e) {
    if (!restart)
      throw;
    throw InputError(restart->file.string() + ": " + e.what());
  }
  Simulation& sim = run->stepper();
  const bool writer = first_rank();
  const TimeStep& ts = sim.time_step();
  RunRecord record(c.time.vtu_every, c.time.png_every, c.time.checkpoint_every, ts.dt);
  record.ledger.columns = ledger_columns(sim.solid_names(), sim.open_side_names());
  record.forces.columns = force_columns(sim);
  if (!c.probes.empty())
    record.probes.columns = io::probe_columns();
  if (restart) {
    const RunCheckpoint& cp = restart->checkpoint;
    if (cp.run.ledger.columns != record.ledger.columns ||
        cp.run.forces.columns != record.forces.columns ||
        cp.run.probes.columns != record.probes.columns)
      throw InputError(restart->file.string() + ": its ledger columns are not this case's");
    const Interval vtu = record.vtu, png = record.png, checkpoint = record.checkpoint;
    record = cp.run;
    record.vtu = vtu;
    record.png = png;
    record.checkpoint = checkpoint;
    record.vtu.resume(cp.run.vtu.next(), cp.run.vtu.last());
    record.png.resume(cp.run.png.next(), cp.run.png.last());
    record.checkpoint.resume(cp.run.checkpoint.next(), cp.run.checkpoint.last());
  }
  if (restart) // the series go on in the folder that holds them
    for (const auto& [name, frames] :
         {std::pair<const char*, std::size_t>{"particles", record.particle_frames},
          {"body", record.body_frames},
          {"trackers", record.tracker_frames}})
      if (frames > 0 && !std::filesystem::exists(out / (std::string(name) + ".pvd")))
        throw InputError(restart->file.string() + ": " + (out / name).string() +
                         ".pvd is missing: a restart continues the run in its own folder (the "
                         "one that holds checkpoints/); give it with --out, or copy it first");
  std::optional<RunFiles> files;
  if (writer) {
    std::filesystem::create_directories(out);
    write_file_atomically((out / "case.toml").string(), loaded.resolved_toml);
    const std::string buffers =
        c.open.any() ? ", " + std::to_string(sim.open_buffers().count()) + " at the open sides"
                     : "";
    std::fprintf(stderr,
                 "deltasph: %s, %zu fluid and %zu ghost particles%s, %zu trackers, dt = %.4g s "
                 "(%s limit), %ld steps%s -> %s\n",
                 c.name.c_str(), fluid_now(*run), sim.ghosts().fixed_count(), buffers.c_str(),
                 sim.tracker_count(), ts.dt, ts.limited_by.c_str(), ts.steps,
                 rank_count() > 1 ? (", " + std::to_string(rank_count()) + " ranks").c_str() : "",
                 out.string().c_str());
    if (restart)
      std::fprintf(stderr, "deltasph: restarting from %s at t = %.6g (step %ld)\n",
                   restart->file.string().c_str(), sim.time(), sim.step_index());
    files.emplace(out, record, !c.bodies.empty(), sim.tracker_count() > 0);
    if (restart)
      files->resume(record);
  }

  ProbeSampler probes(c, record.probes);
  std::vector<std::string> probe_names;
  for (const Case::Probe& p : c.probes)
    probe_names.push_back(p.name);
  auto write_probes = [&] {
    if (writer)
      io::write_probe_files(out, probe_names, record.probes.rows);
  };
  // In a cut run each point is read by the rank that owns its cell and shared: every
  // rank keeps the rows.
  auto sample_probes = [&](bool ledger_sample, bool end) {
    const std::vector<std::size_t> due = probes.due(sim.time(), ledger_sample, end);
    probes.sample(sim, due, record.probes);
    probes.done(due, sim.time());
  };

  io::RunSummary summary;
  summary.case_name = c.name;
  summary.fluid_particles = run->fluid_count();
  summary.ghost_particles = sim.ghosts().fixed_count(); // the open sides' buffers apart
  summary.trackers =
      sim.tracker_count() + static_cast<std::size_t>(sim.trackers_dropped()); // seeded
  summary.dt = ts.dt;
  summary.threads = thread_count();
  summary.instruction_set = instruction_set_name(pair_loop_instruction_set());
  summary.ranks = rank_count();
  summary.restarted_from_step = restart ? sim.step_index() : -1;
  // Frames every time.vtu_every and pictures every time.png_every, and both at the end.
  const bool pictures = c.render.enabled && !c.render.fields.empty();
  auto write_outputs = [&](bool end) {
    const double t = sim.time();
    auto due = [&](const Interval& i, bool wanted) {
      return wanted && (end ? i.due_at_end(t) : i.due(t));
    };
    const bool vtu = due(record.vtu, c.time.vtu_every > 0.0);
    const bool png = due(record.png, pictures && c.time.png_every > 0.0);
    if (!vtu && !png)
      return;
    PhaseClock clock;
    // Collective when cut: the frame, the pictures' rasters and the body surfaces, each
    // read where its fluid is. A cut run's frame is a .pvtu of one piece a rank (its own
    // fluid; the first's with every ghost), written by each.
    const io::ParticleFrame part = run->frame_part();
    if (vtu && run->cut())
      io::write_vtu(
          part, io::VtkSeries::piece_path(out, "particles", record.particle_frames, rank_index())
                    .string());
    io::OutlineFrame outlines = outline_frame(sim);
    std::optional<FieldRasters> rasters;
    if (png && draws_fields(c))
      rasters = field_rasters(sim, render::field_raster_size(picture_frame(c, t, outlines)));
    const std::vector<SurfaceTable> surfaces = surface_tables(sim);
    if (vtu) {
      run->wait_for_ranks(); // every piece on disk before the .pvtu lists it
      ++record.particle_frames;
    }
    if (writer) {
      add_surface_distributions(surfaces, outlines);
      const io::TrackerFrame tracker_points = tracker_frame(sim);
      if (vtu) {
        if (run->cut())
          files->particles.write_pieces(part.time, rank_count());
        else
          files->particles.write(part);
        if (files->body) {
          write_surface_csv(surfaces, out, files->body->frames());
          files->body->write(outlines);
          record.body_frames = files->body->frames();
        }
        if (files->tracker) {
          files->tracker->write(tracker_points);
          record.tracker_frames = files->tracker->frames();
        }
        summary.output_times.frames_s += clock.lap();
      }
      if (png) {
        draw_pictures(c, t, outlines, rasters ? &*rasters : nullptr, &tracker_points, out / "png",
                      record.pictures);
        if (!surfaces.empty())
          draw_surface_plot(c, surfaces, out / "png", record.pictures);
        summary.output_times.pictures_s += clock.lap();
      }
    }
    if (vtu)
      record.vtu.done(t);
    if (png) {
      ++record.pictures;
      record.png.done(t);
    }
  };

  // A restarted run's last good checkpoint is the one it started from until it writes
  // another.
  std::filesystem::path last_checkpoint = restart ? restart->file : std::filesystem::path{};
  // The files on disk agree with the checkpoint: the tables are flushed first. Whatever
  // the ranks, the checkpoint holds one process's state.
  auto save_checkpoint = [&] {
    PhaseClock clock;
    record.checkpoint.done(sim.time());
    last_checkpoint = checkpoint_path(out, sim.step_index());
    const SimulationSnapshot whole = run->snapshot(); // collective when cut
    if (writer) {
      files->ledger_csv.flush();
      files->forces_csv.flush();
      write_probes();
      write_run_checkpoint(last_checkpoint, loaded.resolved_toml, whole, sim.tracker_count(),
                           record);
    }
    summary.output_times.checkpoints_s += clock.lap();
  };
  // Every rank of a cut run has the row.
  auto record_row = [&](const LedgerRow& row) {
    PhaseClock clock;
    const Simulation::Penetration inside =
        run->particles_inside_bodies(kGrazingDepth * c.resolution.dx);
    const std::vector<double> values = ledger_values(row);
    record.ledger.rows.push_back(values);
    record.forces.rows.push_back(force_values(sim, row));
    if (writer) {
      files->ledger_csv.append(values);
      files->ledger_h5.append(values);
      files->forces_csv.append(record.forces.rows.back());
      note_penetration(inside, sim, row.t, record);
    }
    summary.output_times.ledger_s += clock.lap();
  };

  RunOutcome outcome;
  Progress progress(ts.steps, c.time.end, sim.step_index(), writer);
  const InterruptGuard interrupts;
  int status = 0;
  try {
    write_outputs(false);
    int signal = 0;
    while (sim.step_index() < ts.steps &&
           (signal = run->agreed_signal(InterruptGuard::received())) == 0) {
      const bool sample = sim.step_index() % c.time.ledger_every_steps == 0;
      sample_probes(sample, false); // at the state the ledger row is of
      sim.step(sample);
      if (sample)
        record_row(sim.sampled_row());
      if (sim.step_index() < ts.steps) {
        write_outputs(false);
        if (record.checkpoint.due(sim.time()))
          save_checkpoint();
      }
      progress.update(sim.step_index(), sim.time());
    }
    if (signal != 0) {
      save_checkpoint();
      if (writer)
        std::fprintf(stderr,
                     "\ndeltasph: stopped by %s at t = %.6g (step %ld); to continue:\n  deltasph "
                     "run --restart %s\n",
                     signal == SIGINT ? "SIGINT" : "SIGTERM", sim.time(), sim.step_index(),
                     last_checkpoint.string().c_str());
      summary.status = "interrupted";
      summary.message = "stopped by a signal; checkpoint " + last_checkpoint.string();
      status = 128 + signal;
    } else {
      const LedgerRow last = sim.current_row(); // collective when cut
      summary.final_relative_balance_residual = relative_balance(last, sim.initial_energies());
      record_row(last);
      const double U = c.reference.U, L = c.reference.L;
      const Simulation::VelocityNoise noise = sim.velocity_noise(U / L); // collective
      summary.velocity_noise_over_U = noise.rms / U;
      summary.velocity_noise_particles = noise.particles;
      sample_probes(true, true);
      write_outputs(true);
      if (record.checkpoint.due_at_end(sim.time()))
        save_checkpoint();
      summary.status = "finished";
      progress.finish(sim.step_index(), sim.time());
    }
  } catch (const Divergence& e) {
    const std::string kept = last_checkpoint.empty()
                                 ? "no checkpoint was written before"
                                 : "the last good checkpoint is " + last_checkpoint.string();
    if (writer)
      std::fprintf(stderr, "\ndeltasph: %s; %s\n", e.what(), kept.c_str());
    summary.status = "diverged";
    summary.message = std::string(e.what()) + "; " + kept;
    status = 2;
  }
  summary.rank_imbalance = run->stage_time_imbalance();
  summary.repartitions = run->repartitions();
  outcome.status = status;
  outcome.ledger = record.ledger;
  if (!writer)
    return outcome;
  files->ledger_csv.flush();
  files->forces_csv.flush();
  write_probes();
  PhaseClock plots_clock;
  draw_ledger_plots(c, record.ledger, out / "png");
  draw_probe_plot(c, record.probes, out / "png");
  summary.force_statistics =
      report_forces(c, record.forces, c.analysis.window_start, c.analysis.window_end, out);
  summary.probe_readings =
      report_probes(c, record.probes, c.analysis.window_start, c.analysis.window_end);
  summary.output_times.plots_s = plots_clock.lap();
  summary.steps = sim.step_index();
  summary.end_time = sim.time();
  summary.wall_time_s = progress.elapsed_s();
  const long steps_here = sim.step_index() - std::max(0L, summary.restarted_from_step);
  summary.particle_stage_updates_per_s =
      summary.wall_time_s > 0 ? 4.0 * run->fluid_count() * steps_here / summary.wall_time_s : 0.0;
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
  summary.fluid_particles_at_end = fluid_now(*run);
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
  return outcome;
}

} // namespace dsph::app
