// The default background pressure from the flow's speeds, the bodies' blockage and their
// acceleration (the rule and its figures in background_pressure.hpp).
#include "background_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dsph {

namespace {

// Suction at a circle's shoulders in potential flow, -Cp_min / 2 with Cp_min = -3.
constexpr double shoulder_suction = 1.5;

struct BodyFigures {
  double speed = 0;        // peak speed through the fluid [m/s]
  double acceleration = 0; // peak acceleration [m/s^2]
  double width = 0;        // across the motion [m]
  double tank_width = 0;   // the tank across the motion [m]
  int across = 1;          // the axis across the motion
  double blockage() const { return width / tank_width; }
  double half_width() const { return 0.5 * width; }
  double pressure(double rho0) const {
    const double u = speed / (1.0 - blockage());
    return rho0 * (shoulder_suction * u * u + acceleration * half_width());
  }
};

double vortex_speed(const Case& c) {
  return c.initial.flow == InitialFlow::taylor_green ? c.reference.U : 0.0;
}

// The fluid's own velocity far from the bodies: an inflow's peak (both profiles peak at
// its speed), else the initial uniform flow.
Vec stream(const Case& c) {
  return c.open.inflow ? Vec(c.open.inflow->speed * c.open.inflow->side.inward())
                       : c.initial.velocity;
}

BodyFigures figures(const Case& c, const Solid& s, double dt, long steps) {
  double reach = 0; // farthest outline point from the reference point
  for (const Vec& v : s.outline)
    reach = std::max(reach, v.norm());
  BodyFigures f;
  for (long k = 0; k <= steps; ++k) {
    const RigidState st = rigid_state(s.motion, static_cast<double>(k) * dt);
    f.speed = std::max(f.speed, (st.velocity - stream(c)).norm() + std::abs(st.omega) * reach +
                                    vortex_speed(c));
    f.acceleration =
        std::max(f.acceleration,
                 st.acceleration.norm() + (std::abs(st.alpha) + st.omega * st.omega) * reach);
  }
  // The direction of the cruise through the fluid (+x if none); walls are axis-aligned, so
  // the blockage is taken across the axis nearer to normal to it.
  const Vec cruise = s.motion.velocity - stream(c);
  f.across = std::abs(cruise.x()) >= std::abs(cruise.y()) ? 1 : 0;
  double lo = 0, hi = 0;
  for (const Vec& v : s.outline) {
    lo = std::min(lo, v[f.across]);
    hi = std::max(hi, v[f.across]);
  }
  const bool turns = s.motion.omega != 0.0 || s.motion.law == MotionLawKind::table;
  f.width = turns ? 2.0 * reach : hi - lo;
  f.tank_width = c.domain.length(f.across);
  return f;
}

} // namespace

BackgroundPressure default_background_pressure(const Case& c, const std::vector<Solid>& bodies,
                                               double dt, long steps) {
  const double rho0 = c.fluid.rho0;
  std::ostringstream why;
  BackgroundPressure p;
  const Solid* worst = nullptr;
  BodyFigures worst_figures;
  for (const Solid& s : bodies) {
    if (s.is_walls())
      continue;
    const BodyFigures f = figures(c, s, dt, steps);
    if (!worst || f.pressure(rho0) > worst_figures.pressure(rho0)) {
      worst = &s;
      worst_figures = f;
    }
  }
  if (worst && worst_figures.speed > 0.0) {
    const BodyFigures& f = worst_figures;
    p.value = f.pressure(rho0);
    why << "rho0 [1.5 (U / (1 - b))^2 + a l] for body '" << worst->name << "': U = " << f.speed
        << " m/s its peak speed through the fluid, b = " << f.blockage() << " its blockage ("
        << f.width << " m across a " << f.tank_width << " m tank), a = " << f.acceleration
        << " m/s^2 its peak acceleration, l = " << f.half_width()
        << " m its half width; offsets the suction at its shoulders (potential flow Cp = -3)"
           " and of its acceleration";
    p.why = why.str();
    return p;
  }
  why << "0: no body's law moves it through the fluid (a free body's own motion is not "
         "counted), so there is no wake to keep out of tension";
  p.why = why.str();
  return p;
}

} // namespace dsph
