// The time step of a run: the smallest of the acoustic, viscous and body-force
// limits, fixed for the whole run so that steps and stage times are reproducible.
#pragma once

#include "base/case.hpp"

#include <string>

namespace dsph {

struct TimeStep {
  double dt = 0.0;       // the step actually used, end / steps
  long steps = 0;        // number of steps to reach time.end
  double acoustic = 0;   // cfl h / (c0 + U)
  double viscous = 0;    // 0.125 h^2 / nu
  double body_force = 0; // 0.25 sqrt(h / |g|)
  std::string limited_by;
};

// Classical RK4 is stable on the imaginary axis up to |lambda dt| = 2 sqrt(2). On the
// Taylor-Green vortex at h/dx = 2 (delta = 0.1) the scheme was measured stable up to
// cfl = 3.0 and diverging at 3.5, so the fastest acoustic mode has |lambda| of about
// 0.9 (c0 + U) / h; the default cfl = 1 keeps a factor of 3 from that limit.
TimeStep choose_time_step(const Case& c);

} // namespace dsph
