// The tables of names of the open sides' choices, and the inflow's laws.
#include "open_boundary.hpp"

namespace dsph {

const std::vector<NamedValue<TankSide>>& tank_sides() {
  static const std::vector<NamedValue<TankSide>> table = {
      {TankSide{0, 0}, "left"},
      {TankSide{0, 1}, "right"},
      {TankSide{1, 0}, "bottom"},
      {TankSide{1, 1}, "top"},
  };
  return table;
}

const char* tank_side_name(const TankSide& s) {
  return name_of(tank_sides(), s);
}

const std::vector<NamedValue<InflowProfile>>& inflow_profiles() {
  static const std::vector<NamedValue<InflowProfile>> table = {
      {InflowProfile::uniform, "uniform"},
      {InflowProfile::parabolic, "parabolic"},
  };
  return table;
}

const std::vector<NamedValue<InflowStart>>& inflow_starts() {
  static const std::vector<NamedValue<InflowStart>> table = {
      {InflowStart::impulsive, "impulsive"},
      {InflowStart::ramp, "ramp"},
      {InflowStart::erf, "erf"},
  };
  return table;
}

const std::vector<NamedValue<OutflowTreatment>>& outflow_treatments() {
  static const std::vector<NamedValue<OutflowTreatment>> table = {
      {OutflowTreatment::characteristic, "characteristic"},
      {OutflowTreatment::zero_gradient, "zero_gradient"},
      {OutflowTreatment::pressure, "pressure"},
  };
  return table;
}

StartFactor inflow_start_factor(const Inflow& in, double t) {
  if (in.start == InflowStart::impulsive)
    return t >= 0.0 ? StartFactor{1.0, t, 0.0} : StartFactor{};
  const RigidState s = rigid_state(in.start_law, t); // velocity (1, 0): f along x
  return StartFactor{s.velocity[0], s.position[0], s.acceleration[0]};
}

double inflow_profile(const Inflow& in, double y_t, double a, double b) {
  if (in.profile == InflowProfile::uniform)
    return 1.0;
  const double H = b - a;
  return 4.0 * (y_t - a) * (b - y_t) / (H * H);
}

} // namespace dsph
