// The prescribed rigid motion of a body (a case's [body.motion]): displacement, rotation,
// velocities and accelerations in closed form, so every RK4 stage sees exact kinematics.
#pragma once

#include "base/dimension.hpp"

#include <string>
#include <vector>

namespace dsph {

// The motion laws. All times are in s, velocities in m/s, angular velocities in rad/s, angles
// counter-clockwise in rad, and every law starts at t = 0 from the body's initial pose.
//
// For ramp, ramp_brake and erf one normalised speed factor f(t) multiplies both the cruise
// velocity U and the cruise angular velocity Omega: v(t) = U f(t), omega(t) = Omega f(t).
// The smooth step used by the ramp laws is S(tau) = tau - sin(2 pi tau) / (2 pi) on [0, 1]:
// S' = 1 - cos(2 pi tau) and S'' = 2 pi sin(2 pi tau) vanish at both ends, so velocity and
// acceleration are continuous where the phases meet.
//
//   fixed:      no translation (`velocity` is not used); omega = Omega from t = 0 (Omega = 0
//               by default: at rest).
//   ramp:       f = S(t / t_ramp) for 0 <= t < t_ramp, f = 1 after.
//   ramp_brake: the ramp, then f = 1, then f = 1 - S(s), s = (t - t_brake_start) /
//               (t_stop - t_brake_start), while t_brake_start <= t < t_stop, then f = 0 (at
//               rest). Needs 0 < t_ramp <= t_brake_start < t_stop.
//   erf:        f = [erf((t - t0) / sigma) + erf(t0 / sigma)] / 2 (the SPHERIC benchmark start
//               of docs/references.md); f(0) = 0 exactly, f -> [1 + erf(t0 / sigma)] / 2
//               for large t, which with the io defaults sigma = 0.2 D / U and
//               t0 = sigma sqrt(ln 1000) is 0.99990, and the starting acceleration is
//               1/1000 of the peak one. Needs sigma > 0.
//   table:      rows (t, ux, uy, omega), t strictly increasing; velocity and omega
//               interpolated linearly in t, the first row's values before the first row and
//               the last row's after the last. The law's `velocity` and `omega` are not used
//               (a case may still give `velocity` for the direction of Cd and Cl).
//   harmonic:   f = sin(2 pi t / T): an oscillation from rest at t = 0 of velocity amplitude
//               |U| along U (and Omega), the position c(0) + U T (1 - cos(2 pi t / T)) / 2 pi
//               swinging about c(0) + U T / 2 pi with the amplitude A = |U| T / 2 pi, so
//               KC = |U| T / L = 2 pi A / L. Needs T = period > 0.
//
// Position and angle are the exact integrals of v and omega from t = 0 (for the table, of the
// piecewise-linear velocity, the constant first value included when the table starts after
// 0); accelerations are the exact derivatives (for the table the slope of the segment
// [t_k, t_k+1) holding t, zero outside the table). Before t = 0, which no run reaches, the
// ramp laws are at rest and the others follow their formulas, so the kinematics stay
// differentiable across t = 0 wherever the law is.
enum class MotionLawKind { fixed, ramp, ramp_brake, erf, table, harmonic };

struct MotionTableRow {
  double t, ux, uy, omega; // [s], [m/s], [m/s], [rad/s]
};

// What a case's [body.motion] says.
struct MotionLaw {
  MotionLawKind law = MotionLawKind::fixed;
  Vec velocity = Vec::Zero();                       // U [m/s], the cruise velocity
  double omega = 0;                                 // Omega [rad/s], the cruise angular velocity
  double t_ramp = 1, t_brake_start = 0, t_stop = 0; // [s]
  double sigma = 0, t0 = 0;                         // erf law [s]
  double period = 0;                                // harmonic law, T [s]
  std::vector<MotionTableRow> table;                // table law, t strictly increasing
};

// The body's reference point at time t.
struct RigidState {
  Vec position = Vec::Zero();     // displacement from the t = 0 position, c(t) - c(0) [m]
  double angle = 0;               // rotation since t = 0, counter-clockwise [rad]
  Vec velocity = Vec::Zero();     // [m/s]
  double omega = 0;               // [rad/s]
  Vec acceleration = Vec::Zero(); // [m/s^2]
  double alpha = 0;               // [rad/s^2]
};

// Throws std::invalid_argument, naming the offending keys, when the law's parameters are
// not finite or break the law's requirements above; the io layer adds the file.
void check_motion_law(const MotionLaw& law);

// The rigid state at time t [s]; checks the law first (throws as check_motion_law does, and
// for a t that is not finite). A table costs O(rows) per call: once per body and stage.
RigidState rigid_state(const MotionLaw& law, double t);

// Velocity and acceleration of the material point at body-frame offset r_body from the
// reference point, given its world offset r = R(angle) r_body:
// u = v + omega x r, a = a_c + alpha x r - omega^2 r (the Neumann condition eq. (3)-(4) needs
// a_B with the rotation included).
Vec point_velocity(const RigidState& s, const Vec& world_offset);
Vec point_acceleration(const RigidState& s, const Vec& world_offset);

// v turned counter-clockwise by angle [rad].
Vec rotate(double angle, const Vec& v);

// The one table of law names, in MotionLawKind order: {"fixed", "ramp", "ramp_brake", "erf",
// "table", "harmonic"}.
std::vector<std::string> motion_law_names();
std::string motion_law_name(MotionLawKind law);
// Throws std::invalid_argument listing the known names for an unknown one.
MotionLawKind motion_law_from_name(const std::string& name);

// The erf law's defaults of docs/references.md: sigma = 0.2 D / U [s] for a body of
// reference length D [m] at speed U [m/s], and t0 = sigma sqrt(ln 1000) [s], for which the
// starting acceleration is 1/1000 of the peak.
double erf_default_sigma(double D, double U);
double erf_default_t0(double sigma);

} // namespace dsph
