// `deltasph check`: validate a case and its geometry, and report what a run of it
// would hold and cost.
#include "commands.hpp"
#include "flow_defaults.hpp"

#include "geometry/case_scene.hpp"
#include "io/case_file.hpp"
#include "io/vtk_series.hpp"
#include "neighbours/instruction_set.hpp"
#include "output_frames.hpp"
#include "readings/trackers.hpp"
#include "stepper/time_step.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace dsph::app {

namespace {
// Measured with deltasph-bench at 10^6 particles on the 2-core reference machine
// (README, Performance): about 2 million particle-stage updates per second.
constexpr double reference_updates_per_s = 2.0e6;
} // namespace

int check_command(const Options& options) {
  const io::LoadedCase loaded = load_run_case(*options.case_path, options.overrides);
  const Case& c = loaded.data;
  geometry::RunStart start = geometry::prepare_run(c);
  const TimeStep& ts = start.steps;
  const std::size_t ghosts = start.ghost_count();
  const double particles = static_cast<double>(start.fluid.size() + ghosts);
  const double updates = 4.0 * particles * static_cast<double>(ts.steps);
  const InstructionSet pair_loops = pair_loop_instruction_set(); // DELTASPH_ISA checked
  std::printf("case %s (%s): valid\n", c.name.c_str(), loaded.source.c_str());
  std::printf("  particles: %zu fluid, %zu ghost\n", start.fluid.size(), ghosts);
  for (const geometry::Solid& s : start.scene.solids)
    std::printf("  solid %-12s %6zu body nodes, %7zu ghosts\n", s.name.c_str(),
                s.node_position.size(), s.ghost_count());
  std::printf("  dx = %.6g m, h = %.6g m, D/dx = %.4g\n", c.resolution.dx, c.h(),
              c.reference.L / c.resolution.dx);
  std::printf("  dt = %.6g s (%s limit; acoustic %.4g, viscous %.4g, body force %.4g)\n", ts.dt,
              ts.limited_by.c_str(), ts.acoustic, ts.viscous, ts.body_force);
  const std::string extension = name_of(viscous_extensions(), c.scheme.viscous_extension);
  std::printf("  p_background = %.6g Pa (%s)\n", c.fluid.p_background,
              loaded.background_pressure_given
                  ? "given in the case"
                  : ("default: " + loaded.background_pressure_why).c_str());
  std::printf("  scheme: shifting = %s, corner_continuity = %s, wall_transport = %s, "
              "surface_cells = %s, viscous_operator = %s, viscous_extension = %s, delta = %.4g\n",
              shifting_name(c.scheme.shifting), corner_continuity_name(c.scheme.corner_continuity),
              wall_transport_name(c.scheme.wall_transport),
              surface_cells_name(c.scheme.surface_cells),
              viscous_operator_name(c.scheme.viscous_operator), extension.c_str(), c.scheme.delta);
  std::printf("  pair loops: %s (this CPU runs %s; DELTASPH_ISA chooses; the same bits in each)\n",
              instruction_set_name(pair_loops), instruction_sets_here_named().c_str());
  if (c.open.inflow) {
    const Inflow& in = *c.open.inflow;
    const auto g = [](double v) {
      char text[32];
      std::snprintf(text, sizeof text, "%.4g", v);
      return std::string(text);
    };
    std::string start = name_of(inflow_starts(), in.start);
    if (in.start == InflowStart::ramp)
      start += " over t_ramp = " + g(in.start_law.t_ramp) + " s";
    else if (in.start == InflowStart::erf)
      start += " (sigma = " + g(in.start_law.sigma) + " s, t0 = " + g(in.start_law.t0) + " s)";
    std::printf("  inflow: %s side, %s profile, U = %.6g m/s%s, start %s\n",
                tank_side_name(in.side), name_of(inflow_profiles(), in.profile), in.speed,
                in.profile == InflowProfile::parabolic ? " (the maximum; mean 2U/3)" : "",
                start.c_str());
  }
  if (c.open.outflow) {
    const Outflow& out = *c.open.outflow;
    std::printf("  outflow: %s side, %s (p_out = %.6g Pa%s", tank_side_name(out.side),
                name_of(outflow_treatments(), out.treatment), out.pressure_or(c.fluid.p_background),
                std::isnan(out.pressure) ? ", the background pressure" : "");
    if (out.treatment == OutflowTreatment::characteristic)
      std::printf("; U_ref a running mean over %.4g s", out.relaxation_time);
    std::printf(")\n");
  }
  if (c.trackers.enabled())
    std::printf("  trackers: %zu (spacing %.4g m, %d bands)\n",
                seed_trackers(c, start.solids).size(), c.trackers.spacing, c.trackers.bands);
  if (!c.probes.empty()) {
    std::size_t points = 0;
    for (const Case::Probe& p : c.probes)
      points += p.points.size();
    std::printf("  probes: %zu (%zu points)\n", c.probes.size(), points);
  }
  std::printf("  steps: %ld to t = %.6g s\n", ts.steps, c.time.end);
  std::printf("  cost: %.3g particle-stage updates, about %.0f s on 2 cores\n", updates,
              updates / reference_updates_per_s);
  if (options.out_dir) {
    // The initial scene for ParaView: fluid, ghosts with their mirror nodes, body nodes.
    const std::filesystem::path out = *options.out_dir;
    std::filesystem::create_directories(out);
    Simulation sim(c, std::move(start.fluid), std::move(start.solids));
    io::VtkSeries(out, "particles").write(particle_frame(sim));
    if (!c.bodies.empty())
      io::VtkSeries(out, "body").write(outline_frame(sim));
    std::printf("  initial scene: %s\n", (out / "particles.pvd").string().c_str());
  }
  return 0;
}

} // namespace dsph::app
