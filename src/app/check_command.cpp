// `deltasph check`: validate a case and report what a run of it would cost.
#include "commands.hpp"

#include "case_file.hpp"
#include "initial_conditions.hpp"
#include "time_step.hpp"

#include <cstdio>

namespace dsph::app {

namespace {
// Measured with deltasph-bench on the 2-core reference machine (README, Performance).
constexpr double reference_updates_per_s = 1.0e6;
} // namespace

int check_command(const Options& options) {
  const io::LoadedCase loaded = io::load_case(*options.case_path, options.overrides);
  const Case& c = loaded.data;
  const std::size_t fluid = fill_tank(c).size();
  const TimeStep ts = choose_time_step(c);
  const double updates = 4.0 * static_cast<double>(fluid) * static_cast<double>(ts.steps);
  std::printf("case %s (%s): valid\n", c.name.c_str(), loaded.source.c_str());
  std::printf("  particles: %zu fluid, 0 ghost\n", fluid);
  std::printf("  dx = %.6g m, h = %.6g m, D/dx = %.4g\n", c.resolution.dx, c.h(),
              c.reference.L / c.resolution.dx);
  std::printf("  dt = %.6g s (%s limit; acoustic %.4g, viscous %.4g, body force %.4g)\n", ts.dt,
              ts.limited_by.c_str(), ts.acoustic, ts.viscous, ts.body_force);
  std::printf("  steps: %ld to t = %.6g s\n", ts.steps, c.time.end);
  std::printf("  cost: %.3g particle-stage updates, about %.0f s on 2 cores\n", updates,
              updates / reference_updates_per_s);
  return 0;
}

} // namespace dsph::app
