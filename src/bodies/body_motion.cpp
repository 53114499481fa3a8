// The motion laws in closed form: each speed factor comes with its exact derivative and its
// exact integral from t = 0, so positions never carry a quadrature error into the ghosts.
#include "body_motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>

namespace dsph {

namespace {

constexpr double pi = 3.14159265358979323846;

// The law's names, in MotionLawKind order.
const char* const law_names[] = {"fixed", "ramp", "ramp_brake", "erf", "table", "harmonic"};

// f(t), its derivative f'(t) [1/s] and its integral from 0, F(t) = int_0^t f [s].
struct SpeedFactor {
  double f = 0, rate = 0, integral = 0;
};

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

void require_finite(double x, const std::string& key, const std::string& law) {
  if (!std::isfinite(x))
    throw std::invalid_argument("motion law '" + law + "': " + key + " = " + number(x) +
                                " is not a finite number");
}

// The smooth step S(tau) on [0, 1] over a phase of length T [s], starting at time 0 of the
// phase: S, dS/dt = S'(tau) / T and int_0^tau S dtau' * T, where
// int_0^tau S = tau^2 / 2 + (cos(2 pi tau) - 1) / (4 pi^2).
SpeedFactor smooth_step(double tau, double T) {
  const double w = 2.0 * pi * tau;
  SpeedFactor s;
  s.f = tau - std::sin(w) / (2.0 * pi);
  s.rate = (1.0 - std::cos(w)) / T;
  s.integral = T * (0.5 * tau * tau + (std::cos(w) - 1.0) / (4.0 * pi * pi));
  return s;
}

SpeedFactor ramp_factor(double t, double t_ramp) {
  if (t <= 0)
    return {};
  if (t < t_ramp)
    return smooth_step(t / t_ramp, t_ramp);
  // The step's integral over the whole ramp is t_ramp / 2.
  return {1.0, 0.0, 0.5 * t_ramp + (t - t_ramp)};
}

SpeedFactor ramp_brake_factor(double t, double t_ramp, double t_brake_start, double t_stop) {
  if (t < t_brake_start)
    return ramp_factor(t, t_ramp);
  const double cruise = 0.5 * t_ramp + (t_brake_start - t_ramp); // F(t_brake_start)
  const double T = t_stop - t_brake_start;
  if (t < t_stop) {
    // f = 1 - S(s): its integral over the braking so far is (t - t_brake_start) - T int S.
    const SpeedFactor s = smooth_step((t - t_brake_start) / T, T);
    return {1.0 - s.f, -s.rate, cruise + (t - t_brake_start) - s.integral};
  }
  return {0.0, 0.0, cruise + 0.5 * T};
}

// int_0^t f with f = [erf(x) + erf(x0)] / 2, x = (t - t0) / sigma, x0 = t0 / sigma, from
// int erf(x) dx = G(x) = x erf(x) + exp(-x^2) / sqrt(pi); G is even, so G(-x0) = G(x0).
SpeedFactor erf_factor(double t, double sigma, double t0) {
  const auto G = [](double x) { return x * std::erf(x) + std::exp(-x * x) / std::sqrt(pi); };
  const double x = (t - t0) / sigma;
  const double x0 = t0 / sigma;
  const double erf_x0 = std::erf(x0);
  SpeedFactor s;
  s.f = 0.5 * (std::erf(x) + erf_x0);
  s.rate = std::exp(-x * x) / (sigma * std::sqrt(pi));
  s.integral = 0.5 * (sigma * (G(x) - G(x0)) + t * erf_x0);
  return s;
}

// f = sin(w t), w = 2 pi / T: f' = w cos(w t), int_0^t f = (1 - cos(w t)) / w.
SpeedFactor harmonic_factor(double t, double period) {
  const double w = 2.0 * pi / period;
  return {std::sin(w * t), w * std::cos(w * t), (1.0 - std::cos(w * t)) / w};
}

Vec row_velocity(const MotionTableRow& r) {
  return Vec(r.ux, r.uy);
}

// The table's velocity and omega at t with their slopes, and their integrals from the first
// row's time t_first (negative before it: the first row's values hold there too).
struct TablePoint {
  Vec velocity = Vec::Zero(), acceleration = Vec::Zero(), integral = Vec::Zero();
  double omega = 0, alpha = 0, angle = 0;
};

TablePoint table_point(const std::vector<MotionTableRow>& rows, double t) {
  TablePoint p;
  const MotionTableRow& first = rows.front();
  if (t < first.t) {
    p.velocity = row_velocity(first);
    p.omega = first.omega;
    p.integral = p.velocity * (t - first.t);
    p.angle = p.omega * (t - first.t);
    return p;
  }
  // Whole segments before t: the trapezoid rule is exact for linear velocities.
  std::size_t k = 0;
  for (; k + 1 < rows.size() && rows[k + 1].t <= t; ++k) {
    const double dt = rows[k + 1].t - rows[k].t;
    p.integral += 0.5 * dt * (row_velocity(rows[k]) + row_velocity(rows[k + 1]));
    p.angle += 0.5 * dt * (rows[k].omega + rows[k + 1].omega);
  }
  const MotionTableRow& a = rows[k];
  const double since = t - a.t;
  if (k + 1 == rows.size()) {
    // Past the last row: its values hold.
    p.velocity = row_velocity(a);
    p.omega = a.omega;
  } else {
    // Inside the segment [t_k, t_k+1): the slope of this segment, right-continuous at rows.
    const MotionTableRow& b = rows[k + 1];
    const double dt = b.t - a.t;
    p.acceleration = (row_velocity(b) - row_velocity(a)) / dt;
    p.alpha = (b.omega - a.omega) / dt;
    p.velocity = row_velocity(a) + since * p.acceleration;
    p.omega = a.omega + since * p.alpha;
  }
  p.integral += 0.5 * since * (row_velocity(a) + p.velocity);
  p.angle += 0.5 * since * (a.omega + p.omega);
  return p;
}

RigidState table_state(const std::vector<MotionTableRow>& rows, double t) {
  const TablePoint now = table_point(rows, t);
  const TablePoint start = table_point(rows, 0.0);
  RigidState s;
  s.position = now.integral - start.integral;
  s.angle = now.angle - start.angle;
  s.velocity = now.velocity;
  s.omega = now.omega;
  s.acceleration = now.acceleration;
  s.alpha = now.alpha;
  return s;
}

SpeedFactor speed_factor(const MotionLaw& law, double t) {
  switch (law.law) {
  case MotionLawKind::ramp:
    return ramp_factor(t, law.t_ramp);
  case MotionLawKind::ramp_brake:
    return ramp_brake_factor(t, law.t_ramp, law.t_brake_start, law.t_stop);
  case MotionLawKind::erf:
    return erf_factor(t, law.sigma, law.t0);
  case MotionLawKind::harmonic:
    return harmonic_factor(t, law.period);
  case MotionLawKind::fixed:
  case MotionLawKind::table:
    break;
  }
  return {};
}

} // namespace

void check_motion_law(const MotionLaw& law) {
  const std::string name = motion_law_name(law.law);
  if (law.law == MotionLawKind::table) {
    if (law.table.empty())
      throw std::invalid_argument("motion law 'table': the table has no rows");
    for (std::size_t k = 0; k < law.table.size(); ++k) {
      const MotionTableRow& r = law.table[k];
      const std::string row = "table row " + std::to_string(k + 1) + " ";
      require_finite(r.t, row + "t", name);
      require_finite(r.ux, row + "ux", name);
      require_finite(r.uy, row + "uy", name);
      require_finite(r.omega, row + "omega", name);
      if (k > 0 && !(r.t > law.table[k - 1].t))
        throw std::invalid_argument("motion law 'table': t must be strictly increasing, but " +
                                    row + "has t = " + number(r.t) +
                                    " after t = " + number(law.table[k - 1].t));
    }
    return;
  }
  require_finite(law.velocity.x(), "velocity[0]", name);
  require_finite(law.velocity.y(), "velocity[1]", name);
  require_finite(law.omega, "omega", name);
  switch (law.law) {
  case MotionLawKind::ramp:
    require_finite(law.t_ramp, "t_ramp", name);
    if (!(law.t_ramp > 0))
      throw std::invalid_argument("motion law 'ramp' needs t_ramp > 0, but t_ramp = " +
                                  number(law.t_ramp));
    break;
  case MotionLawKind::ramp_brake:
    require_finite(law.t_ramp, "t_ramp", name);
    require_finite(law.t_brake_start, "t_brake_start", name);
    require_finite(law.t_stop, "t_stop", name);
    if (!(0 < law.t_ramp && law.t_ramp <= law.t_brake_start && law.t_brake_start < law.t_stop))
      throw std::invalid_argument(
          "motion law 'ramp_brake' needs 0 < t_ramp <= t_brake_start < t_stop, but t_ramp = " +
          number(law.t_ramp) + ", t_brake_start = " + number(law.t_brake_start) +
          ", t_stop = " + number(law.t_stop));
    break;
  case MotionLawKind::erf:
    require_finite(law.sigma, "sigma", name);
    require_finite(law.t0, "t0", name);
    if (!(law.sigma > 0))
      throw std::invalid_argument("motion law 'erf' needs sigma > 0, but sigma = " +
                                  number(law.sigma));
    break;
  case MotionLawKind::harmonic:
    require_finite(law.period, "period", name);
    if (!(law.period > 0))
      throw std::invalid_argument("motion law 'harmonic' needs period > 0, but period = " +
                                  number(law.period));
    break;
  case MotionLawKind::fixed:
  case MotionLawKind::table:
    break;
  }
}

RigidState rigid_state(const MotionLaw& law, double t) {
  check_motion_law(law);
  if (!std::isfinite(t))
    throw std::invalid_argument("rigid_state: the time t = " + number(t) + " is not finite");
  if (law.law == MotionLawKind::table)
    return table_state(law.table, t);

  RigidState s;
  if (law.law == MotionLawKind::fixed) {
    // Turning at the constant omega, with no translation.
    s.angle = law.omega * t;
    s.omega = law.omega;
    return s;
  }
  const SpeedFactor f = speed_factor(law, t);
  s.position = law.velocity * f.integral;
  s.angle = law.omega * f.integral;
  s.velocity = law.velocity * f.f;
  s.omega = law.omega * f.f;
  s.acceleration = law.velocity * f.rate;
  s.alpha = law.omega * f.rate;
  return s;
}

// omega x r for omega along +z is omega (-r_y, r_x).
Vec point_velocity(const RigidState& s, const Vec& world_offset) {
  return s.velocity + s.omega * Vec(-world_offset.y(), world_offset.x());
}

// Tangential (alpha x r) and centripetal (-omega^2 r) parts of the rigid acceleration.
Vec point_acceleration(const RigidState& s, const Vec& world_offset) {
  return s.acceleration + s.alpha * Vec(-world_offset.y(), world_offset.x()) -
         s.omega * s.omega * world_offset;
}

Vec rotate(double angle, const Vec& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

std::vector<std::string> motion_law_names() {
  return std::vector<std::string>(std::begin(law_names), std::end(law_names));
}

std::string motion_law_name(MotionLawKind law) {
  return law_names[static_cast<int>(law)];
}

MotionLawKind motion_law_from_name(const std::string& name) {
  const std::vector<std::string> names = motion_law_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end())
    return static_cast<MotionLawKind>(it - names.begin());
  std::string known;
  for (const std::string& n : names)
    known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown motion law '" + name + "' (known: " + known + ")");
}

double erf_default_sigma(double D, double U) {
  return 0.2 * D / U;
}

double erf_default_t0(double sigma) {
  return sigma * std::sqrt(std::log(1000.0));
}

} // namespace dsph
