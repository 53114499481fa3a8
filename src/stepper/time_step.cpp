// Stability limits of the explicit step (Monaghan 1992; Morris et al. 1997).
#include "time_step.hpp"

#include <cmath>
#include <limits>

namespace dsph {

TimeStep choose_time_step(const Case& c) {
  const double h = c.h();
  const double inf = std::numeric_limits<double>::infinity();
  TimeStep ts;
  ts.acoustic = c.scheme.cfl * h / (c.fluid.c0 + c.reference.U);
  ts.viscous = c.fluid.nu > 0.0 ? 0.125 * h * h / c.fluid.nu : inf;
  const double g = c.fluid.gravity.norm();
  ts.body_force = g > 0.0 ? 0.25 * std::sqrt(h / g) : inf;
  double limit = ts.acoustic;
  ts.limited_by = "acoustic";
  if (ts.viscous < limit) {
    limit = ts.viscous;
    ts.limited_by = "viscous";
  }
  if (ts.body_force < limit) {
    limit = ts.body_force;
    ts.limited_by = "body force";
  }
  ts.steps = std::max(1L, static_cast<long>(std::ceil(c.time.end / limit - 1e-9)));
  ts.dt = c.time.end / static_cast<double>(ts.steps);
  return ts;
}

} // namespace dsph
