// Open sides of the tank (a case's [inflow] and [outflow]): what each imposes, as plain
// data and closed-form laws. open_buffers.hpp carries their buffer particles.
//
// An inflow imposes the velocity u = U s(y_t) f(t) n on its side, n the unit normal into
// the tank, y_t the coordinate along the side, s the profile (1, or the channel parabola
// 4 (y_t - a)(b - y_t) / (b - a)^2 across the side's extent [a, b]) and f the start law's
// speed factor (body_motion.hpp's ramp and erf, or 1 from t = 0). Its pressure comes from
// the fluid: the Neumann condition of the walls (eq. 3-4) with the inflow's acceleration.
//
// An outflow lets the fluid leave. Its buffer particles are the fluid particles that
// crossed it; their fields, from the fluid at the side (p*, u*: the MLS fit at the foot of
// each one's perpendicular on the side), are
//   characteristic: the outgoing wave J = (p* - p_out) + rho0 c0 (u* . e - U_ref) kept and
//                   the incoming one set to zero (the linear characteristics of the weakly
//                   compressible equations, as Lastiwka et al. 2009 and Negi et al. 2020):
//                   p = p_out + J / 2, u . e = U_ref + J / (2 rho0 c0), u along the side u*,
//                   e the outward normal and U_ref the fluid's normal velocity next to the
//                   side averaged over the relaxation time (a running mean per lattice row);
//   zero_gradient:  p = p*, u = u* (Tafuni et al. 2018's extrapolation of both);
//   pressure:       p = p_out, u = u* (a prescribed pressure, which reflects sound).
#pragma once

#include "base/dimension.hpp"
#include "base/named_value.hpp"
#include "bodies/body_motion.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace dsph {

// A side of the tank: along axis `axis` (0: x, 1: y), at its lower (end 0) or upper end.
struct TankSide {
  int axis = 0;
  int end = 0;
  bool operator==(const TankSide& o) const { return axis == o.axis && end == o.end; }
  int along() const { return 1 - axis; } // the axis along the side
  // The unit normal into the tank.
  Vec inward() const {
    Vec n = Vec::Zero();
    n[axis] = end == 0 ? 1.0 : -1.0;
    return n;
  }
};

// left, right, bottom, top.
const std::vector<NamedValue<TankSide>>& tank_sides();
const char* tank_side_name(const TankSide& s);

enum class InflowProfile { uniform, parabolic };
const std::vector<NamedValue<InflowProfile>>& inflow_profiles();

// The start laws of an inflow: impulsive (f = 1 from t = 0), or body_motion.hpp's ramp and
// erf laws.
enum class InflowStart { impulsive, ramp, erf };
const std::vector<NamedValue<InflowStart>>& inflow_starts();

enum class OutflowTreatment { characteristic, zero_gradient, pressure };
const std::vector<NamedValue<OutflowTreatment>>& outflow_treatments();

struct Inflow {
  TankSide side;
  InflowProfile profile = InflowProfile::uniform;
  double speed = 0.0; // U of the uniform profile, U_m (the maximum) of the parabola [m/s]
  InflowStart start = InflowStart::impulsive;
  MotionLaw start_law; // f(t) as its speed factor: velocity (1, 0), the law's t_ramp, sigma, t0
};

struct Outflow {
  TankSide side;
  OutflowTreatment treatment = OutflowTreatment::characteristic;
  double pressure = std::nan(""); // p_out [Pa]; NaN: the fluid's background pressure
  double relaxation_time = 0.0;   // of U_ref's running mean [s]
  double pressure_or(double p_background) const {
    return std::isnan(pressure) ? p_background : pressure;
  }
};

struct OpenSides {
  std::optional<Inflow> inflow;
  std::optional<Outflow> outflow;
  bool any() const { return inflow || outflow; }
};

// f(t), its integral from 0 and its rate, of the inflow's start law.
struct StartFactor {
  double f = 0.0, integral = 0.0, rate = 0.0;
};
StartFactor inflow_start_factor(const Inflow& in, double t);

// s(y_t) of the profile on a side whose extent along it is [a, b].
double inflow_profile(const Inflow& in, double y_t, double a, double b);

} // namespace dsph
