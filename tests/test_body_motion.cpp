// The prescribed motion laws: closed-form positions, velocities and accelerations agree with
// each other by finite differences, and each law meets its defining numbers.
#include "bodies/body_motion.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace dsph;

namespace {

// Central differences with h = 1e-5 s: on a smooth piece the truncation error h^2 f''' / 6
// is below 1e-9 of the laws' scales below, and round-off eps |x| / h about 1e-10, so a
// relative tolerance of 1e-7 has two orders of margin. The sample times stay more than h
// away from the times where a law's higher derivative jumps (there a difference straddling
// the jump is only O(h) accurate); continuity at those times is checked directly.
constexpr double h = 1e-5;
constexpr double rel = 1e-7;

// scale_v [m/s] and scale_w [rad/s] are the law's speeds, T [s] its shortest time scale,
// so that near-zero values are compared against the law's size, not against zero.
void check_derivatives(const MotionLaw& law, const std::vector<double>& times, double scale_v,
                       double scale_w, double T) {
  for (double t : times) {
    INFO("t = " << t);
    const RigidState s = rigid_state(law, t);
    const RigidState p = rigid_state(law, t + h);
    const RigidState m = rigid_state(law, t - h);
    const Vec dx = (p.position - m.position) / (2 * h);
    const Vec dv = (p.velocity - m.velocity) / (2 * h);
    const double dangle = (p.angle - m.angle) / (2 * h);
    const double domega = (p.omega - m.omega) / (2 * h);
    CHECK((dx - s.velocity).norm() <= rel * (s.velocity.norm() + scale_v));
    CHECK(std::abs(dangle - s.omega) <= rel * (std::abs(s.omega) + scale_w));
    CHECK((dv - s.acceleration).norm() <= rel * (s.acceleration.norm() + scale_v / T));
    CHECK(std::abs(domega - s.alpha) <= rel * (std::abs(s.alpha) + scale_w / T));
  }
}

// Times over [0, t_end] and close to (but more than h from) each phase boundary.
std::vector<double> sample_times(double t_end, const std::vector<double>& boundaries) {
  std::vector<double> times;
  for (int k = 1; k < 40; ++k)
    times.push_back(t_end * k / 40.0 + 1e-3);
  for (double b : boundaries)
    for (double d : {1e-2, 1e-3, 1e-4, 3 * h})
      for (double sign : {-1.0, 1.0})
        times.push_back(b + sign * d);
  return times;
}

MotionLaw ramp_law() {
  MotionLaw law;
  law.law = MotionLawKind::ramp;
  law.velocity = Vec(1.5, -0.5);
  law.omega = 0.8;
  law.t_ramp = 0.7;
  return law;
}

MotionLaw ramp_brake_law() {
  MotionLaw law;
  law.law = MotionLawKind::ramp_brake;
  law.velocity = Vec(2.0, 1.0);
  law.omega = -0.6;
  law.t_ramp = 0.5;
  law.t_brake_start = 1.2;
  law.t_stop = 2.0;
  return law;
}

// The benchmark law of docs/references.md for D = 1 m, U = 1 m/s.
MotionLaw erf_law() {
  MotionLaw law;
  law.law = MotionLawKind::erf;
  law.velocity = Vec(1.0, 0.0);
  law.omega = 0.3;
  law.sigma = erf_default_sigma(1.0, 1.0);
  law.t0 = erf_default_t0(law.sigma);
  return law;
}

// KC = U T / D = 5 for D = 1 m (Dutsch et al. 1998's in-line oscillation), turning too.
MotionLaw harmonic_law() {
  MotionLaw law;
  law.law = MotionLawKind::harmonic;
  law.velocity = Vec(1.0, 0.0);
  law.omega = 0.4;
  law.period = 5.0;
  return law;
}

// Starts after t = 0, so the first row's constant velocity is integrated from 0 to 0.5 s.
MotionLaw table_law() {
  MotionLaw law;
  law.law = MotionLawKind::table;
  law.table = {{0.5, 1, 0, 0}, {1.5, 3, 2, 1}, {2.5, 3, -2, -1}};
  return law;
}

} // namespace

TEST_CASE("The law names come from one table and unknown names list the known ones") {
  CHECK(motion_law_names() ==
        std::vector<std::string>{"fixed", "ramp", "ramp_brake", "erf", "table", "harmonic"});
  for (const std::string& name : motion_law_names())
    CHECK(motion_law_name(motion_law_from_name(name)) == name);
  CHECK_THROWS_WITH(motion_law_from_name("linear"),
                    Catch::Contains("'linear'") &&
                        Catch::Contains("fixed, ramp, ramp_brake, erf, table, harmonic"));
}

TEST_CASE("Fixed: at rest by default, or turning at the constant omega from t = 0") {
  const MotionLaw rest;
  const RigidState r = rigid_state(rest, 3.0);
  CHECK(r.position.norm() == 0.0);
  CHECK(r.velocity.norm() == 0.0);
  CHECK(r.angle == 0.0);
  CHECK(r.omega == 0.0);

  MotionLaw turning;
  turning.omega = 1.3;
  const RigidState s = rigid_state(turning, 2.0);
  CHECK(s.angle == Approx(2.6).epsilon(1e-15));
  CHECK(s.omega == 1.3);
  CHECK(s.alpha == 0.0);
  CHECK(s.position.norm() == 0.0);
  CHECK(s.acceleration.norm() == 0.0);
  check_derivatives(turning, sample_times(3.0, {0.0}), 1.0, 1.3, 1.0);
}

TEST_CASE("Ramp: smooth start, velocity and acceleration continuous at t_ramp") {
  const MotionLaw law = ramp_law();
  const double U = law.velocity.norm();
  check_derivatives(law, sample_times(2.0, {0.0, law.t_ramp}), U, law.omega, law.t_ramp);

  // f(t_ramp) = 1 and the distance over the ramp is U t_ramp / 2 (int_0^1 S = 1/2).
  const RigidState end = rigid_state(law, law.t_ramp);
  CHECK((end.velocity - law.velocity).norm() <= 1e-15 * U);
  CHECK(end.omega == Approx(law.omega).epsilon(1e-15));
  CHECK((end.position - 0.5 * law.t_ramp * law.velocity).norm() <= 1e-15 * U);
  CHECK(end.angle == Approx(0.5 * law.t_ramp * law.omega).epsilon(1e-14));

  // Just before and after t_ramp (and t = 0): the jumps are bounded by the jerk times the gap,
  // (2 pi)^2 U / t_ramp^2 * 1e-9 ~ 1e-7 U / s^2, so equal to 1e-12 of U and U / t_ramp.
  for (double b : {0.0, law.t_ramp}) {
    const RigidState before = rigid_state(law, b - 1e-9);
    const RigidState after = rigid_state(law, b + 1e-9);
    INFO("boundary " << b);
    CHECK((after.velocity - before.velocity).norm() <= 1e-12 * U);
    CHECK((after.acceleration - before.acceleration).norm() <= 1e-6 * U / law.t_ramp);
    CHECK(after.acceleration.norm() <= 1e-6 * U / law.t_ramp);
  }
  // Peak acceleration mid-ramp: S'(1/2) = 2, so a = 2 U / t_ramp.
  const RigidState mid = rigid_state(law, 0.5 * law.t_ramp);
  CHECK((mid.acceleration - 2.0 * law.velocity / law.t_ramp).norm() <= 1e-14 * U);
  CHECK((mid.velocity - 0.5 * law.velocity).norm() <= 1e-15 * U);

  // Cruise: constant velocity, the distance grows linearly.
  const RigidState later = rigid_state(law, 5.0);
  CHECK((later.position - law.velocity * (0.5 * law.t_ramp + 5.0 - law.t_ramp)).norm() <=
        1e-14 * U);
  CHECK(later.acceleration.norm() == 0.0);
  CHECK(rigid_state(law, -1.0).position.norm() == 0.0);
}

TEST_CASE("Ramp-brake: at rest after t_stop, having travelled the closed-form distance") {
  const MotionLaw law = ramp_brake_law();
  const double U = law.velocity.norm();
  const double T = std::min(law.t_ramp, law.t_stop - law.t_brake_start);
  check_derivatives(law, sample_times(2.5, {0.0, law.t_ramp, law.t_brake_start, law.t_stop}), U,
                    std::abs(law.omega), T);

  const double factor = law.t_ramp / 2 + (law.t_brake_start - law.t_ramp) +
                        (law.t_stop - law.t_brake_start) / 2; // 0.25 + 0.7 + 0.4 = 1.35 s
  for (double t : {law.t_stop, law.t_stop + 1e-9, 3.0, 100.0}) {
    INFO("t = " << t);
    const RigidState s = rigid_state(law, t);
    CHECK(s.velocity.norm() <= 1e-15 * U);
    CHECK(s.omega == Approx(0.0).margin(1e-15));
    CHECK(s.acceleration.norm() <= 1e-15 * U);
    CHECK(s.alpha == Approx(0.0).margin(1e-15));
    CHECK((s.position - factor * law.velocity).norm() <= 1e-14 * U);
    CHECK(s.angle == Approx(factor * law.omega).epsilon(1e-14));
  }
  // Full speed on the plateau, half speed half-way through the braking.
  CHECK((rigid_state(law, 1.0).velocity - law.velocity).norm() == 0.0);
  const RigidState braking = rigid_state(law, 0.5 * (law.t_brake_start + law.t_stop));
  CHECK((braking.velocity - 0.5 * law.velocity).norm() <= 1e-15 * U);
  CHECK((braking.acceleration + 2.0 * law.velocity / (law.t_stop - law.t_brake_start)).norm() <=
        1e-14 * U);
  // Velocity and acceleration continuous at every phase boundary.
  for (double b : {law.t_ramp, law.t_brake_start, law.t_stop}) {
    INFO("boundary " << b);
    const RigidState before = rigid_state(law, b - 1e-9);
    const RigidState after = rigid_state(law, b + 1e-9);
    CHECK((after.velocity - before.velocity).norm() <= 1e-12 * U);
    CHECK((after.acceleration - before.acceleration).norm() <= 1e-6 * U / T);
  }
}

TEST_CASE("Invalid ramp and ramp-brake times, erf widths and tables are refused") {
  MotionLaw law = ramp_brake_law();
  const auto refused = [](const MotionLaw& l, const std::string& message) {
    CHECK_THROWS_AS(rigid_state(l, 1.0), std::invalid_argument);
    CHECK_THROWS_WITH(check_motion_law(l), Catch::Contains(message));
  };
  const std::string rule = "0 < t_ramp <= t_brake_start < t_stop";
  law.t_ramp = 0;
  refused(law, rule);
  law = ramp_brake_law();
  law.t_brake_start = 0.4; // before the end of the ramp
  refused(law, rule);
  law = ramp_brake_law();
  law.t_stop = law.t_brake_start;
  refused(law, rule);
  law = ramp_brake_law();
  law.t_stop = 1.0;
  refused(law, "t_stop = 1");
  law = ramp_brake_law();
  law.t_stop = std::nan("");
  refused(law, "t_stop = nan is not a finite number");
  // The defaults t_brake_start = t_stop = 0 do not make a ramp-brake law.
  MotionLaw defaults;
  defaults.law = MotionLawKind::ramp_brake;
  refused(defaults, rule);
  // A ramp-brake with no plateau (t_brake_start = t_ramp) is allowed.
  law = ramp_brake_law();
  law.t_brake_start = law.t_ramp;
  CHECK_NOTHROW(check_motion_law(law));

  MotionLaw ramp = ramp_law();
  ramp.t_ramp = -1;
  refused(ramp, "t_ramp > 0");
  MotionLaw erf = erf_law();
  erf.sigma = 0;
  refused(erf, "sigma > 0");
  MotionLaw harmonic = harmonic_law();
  harmonic.period = 0;
  refused(harmonic, "period > 0");
  harmonic.period = std::nan("");
  refused(harmonic, "period = nan is not a finite number");
  MotionLaw table = table_law();
  table.table[2].t = 1.5;
  refused(table, "strictly increasing");
  table.table.clear();
  refused(table, "no rows");
  CHECK_THROWS_AS(rigid_state(ramp_law(), std::nan("")), std::invalid_argument);
}

TEST_CASE("Erf: the benchmark start reaches U, starting from rest with a small acceleration") {
  const MotionLaw law = erf_law();
  CHECK(law.sigma == Approx(0.2));
  CHECK(law.t0 == Approx(0.2 * 2.6282608848).epsilon(1e-9));
  const double U = law.velocity.norm();
  check_derivatives(law, sample_times(3.0, {0.0, law.t0}), U, law.omega, law.sigma);

  // f(0) = [erf(-t0/sigma) + erf(t0/sigma)] / 2 = 0 (exactly, erf being odd).
  const RigidState start = rigid_state(law, 0.0);
  CHECK(start.velocity.norm() <= 1e-3 * U);
  CHECK(start.position.norm() == 0.0);
  CHECK(start.angle == 0.0);
  // t0 = sigma sqrt(ln 1000) puts the starting acceleration at 1/1000 of the peak (at t0).
  const RigidState peak = rigid_state(law, law.t0);
  CHECK(start.acceleration.norm() / peak.acceleration.norm() == Approx(1e-3).epsilon(1e-12));
  CHECK(peak.acceleration.x() == Approx(U / (law.sigma * std::sqrt(M_PI))).epsilon(1e-14));
  // Large t: f -> [1 + erf(t0/sigma)] / 2 = 0.99990, within 1e-3 of U, and the distance
  // grows at that speed.
  const RigidState late = rigid_state(law, 20.0);
  CHECK(std::abs(late.velocity.x() - U) <= 1e-3 * U);
  CHECK(late.velocity.x() == Approx(0.5 * (1 + std::erf(std::sqrt(std::log(1000.0))))));
  CHECK(late.velocity.y() == 0.0);
  CHECK(late.acceleration.norm() <= 1e-12 * U / law.sigma);
  const RigidState later = rigid_state(law, 21.0);
  CHECK(later.position.x() - late.position.x() == Approx(late.velocity.x()).epsilon(1e-12));
  // Omega follows the same factor: angle / Omega = x / U at every time.
  for (double t : {0.1, 0.3, 1.0, 5.0}) {
    const RigidState s = rigid_state(law, t);
    CHECK(s.angle / law.omega == Approx(s.position.x() / U).epsilon(1e-14));
  }
}

TEST_CASE("Harmonic: from rest, swinging with the amplitude U T / 2 pi about c(0) + U T / 2 pi") {
  const MotionLaw law = harmonic_law();
  const double U = 1.0, T = 5.0, A = U * T / (2 * M_PI);
  check_derivatives(law, sample_times(2 * T, {}), U, law.omega, T / (2 * M_PI));
  const RigidState start = rigid_state(law, 0.0);
  CHECK(start.position.norm() == 0.0);
  CHECK(start.velocity.norm() == 0.0);
  CHECK(start.acceleration.x() == Approx(2 * M_PI * U / T).epsilon(1e-15));
  // Half a period on, at rest at the far end, 2A away; back at the start after each period.
  const RigidState half = rigid_state(law, 0.5 * T);
  CHECK(half.position.x() == Approx(2 * A).epsilon(1e-15));
  CHECK(std::abs(half.velocity.x()) <= 1e-15);
  CHECK(rigid_state(law, 0.25 * T).velocity.x() == Approx(U).epsilon(1e-15));
  CHECK(rigid_state(law, 0.25 * T).position.x() == Approx(A).epsilon(1e-15));
  for (int n : {1, 2, 7})
    CHECK(std::abs(rigid_state(law, n * T).position.x()) <= 1e-13 * A);
  CHECK(rigid_state(law, 0.3 * T).position.y() == 0.0);
  // Omega swings with the same factor.
  const RigidState s = rigid_state(law, 0.3 * T);
  CHECK(s.angle / law.omega == Approx(s.position.x() / U).epsilon(1e-14));
}

TEST_CASE("Table: linear velocity, exact integral from t = 0, slopes as accelerations") {
  const MotionLaw law = table_law();
  // Hand-computed. Before the first row (0.5 s) the first row's (1, 0, 0) holds; the
  // trapezoid areas of the segments then add up.
  const RigidState early = rigid_state(law, 0.25);
  CHECK(early.position.x() == Approx(0.25).epsilon(1e-15));
  CHECK(early.position.y() == 0.0);
  CHECK(early.velocity == Vec(1, 0));
  CHECK(early.acceleration.norm() == 0.0);
  // t = 2: x = 0.5 + 2 + 1.5 = 4, y = 0 + 1 + 0.5 = 1.5, angle = 0 + 0.5 + 0.25 = 0.75.
  const RigidState two = rigid_state(law, 2.0);
  CHECK(two.position.x() == Approx(4.0).epsilon(1e-15));
  CHECK(two.position.y() == Approx(1.5).epsilon(1e-15));
  CHECK(two.angle == Approx(0.75).epsilon(1e-15));
  CHECK(two.velocity.x() == Approx(3.0).epsilon(1e-15));
  CHECK(two.velocity.y() == Approx(0.0).margin(1e-15));
  CHECK(two.omega == Approx(0.0).margin(1e-15));
  CHECK(two.acceleration.x() == 0.0);
  CHECK(two.acceleration.y() == Approx(-4.0).epsilon(1e-15));
  CHECK(two.alpha == Approx(-2.0).epsilon(1e-15));
  // t = 3, past the last row: x = 4 + 1.5 + 1.5 = 7, y = 1.5 - 0.5 - 1 = 0, angle = 0.
  const RigidState three = rigid_state(law, 3.0);
  CHECK(three.position.x() == Approx(7.0).epsilon(1e-15));
  CHECK(three.position.y() == Approx(0.0).margin(1e-15));
  CHECK(three.angle == Approx(0.0).margin(1e-15));
  CHECK(three.velocity == Vec(3, -2));
  CHECK(three.omega == -1.0);
  CHECK(three.acceleration.norm() == 0.0);
  CHECK(three.alpha == 0.0);
  // At a row the slope is that of the segment starting there.
  CHECK(rigid_state(law, 1.5).acceleration.y() == Approx(-4.0));
  CHECK(rigid_state(law, 0.5).acceleration.x() == Approx(2.0));

  // Derivatives off the rows (where the acceleration jumps, see h above).
  std::vector<double> times;
  for (double t = 0.05; t < 3.0; t += 0.1)
    times.push_back(t);
  for (double row : {0.5, 1.5, 2.5})
    for (double d : {-1e-3, 1e-3, -1e-4, 1e-4})
      times.push_back(row + d);
  check_derivatives(law, times, 3.0, 1.0, 1.0);
  // The velocity is continuous at the rows.
  for (double row : {0.5, 1.5, 2.5}) {
    const Vec jump =
        rigid_state(law, row + 1e-12).velocity - rigid_state(law, row - 1e-12).velocity;
    CHECK(jump.norm() <= 1e-11);
  }

  // A table starting before 0 is integrated from 0, not from its first row:
  // u = 1 + t on [-1, 1], so x(1) = int_0^1 (1 + t) dt = 1.5.
  MotionLaw before;
  before.law = MotionLawKind::table;
  before.table = {{-1, 0, 0, 0}, {1, 2, 0, 0}};
  CHECK(rigid_state(before, 0.0).position.norm() == 0.0);
  CHECK(rigid_state(before, 0.0).velocity.x() == Approx(1.0));
  CHECK(rigid_state(before, 1.0).position.x() == Approx(1.5).epsilon(1e-15));
  // A single row is a constant velocity.
  MotionLaw one;
  one.law = MotionLawKind::table;
  one.table = {{2.0, 0.5, -1, 0.25}};
  CHECK(rigid_state(one, 4.0).position.x() == Approx(2.0));
  CHECK(rigid_state(one, 4.0).angle == Approx(1.0));
}

TEST_CASE("Rotation turns counter-clockwise") {
  const Vec r = rotate(M_PI / 2, Vec(1, 0));
  CHECK(r.x() == Approx(0.0).margin(1e-16));
  CHECK(r.y() == Approx(1.0));
  const Vec q = rotate(0.7, rotate(-0.7, Vec(0.3, -2)));
  CHECK((q - Vec(0.3, -2)).norm() <= 1e-15);
}

TEST_CASE("A material point of a translating and turning body moves as c(t) + R(angle) r") {
  const Vec c0(0.4, -0.1);     // reference point at t = 0 [m]
  const Vec r_body(0.3, -0.2); // the point in the body frame [m]
  const auto point = [&](const MotionLaw& law, double t) {
    const RigidState s = rigid_state(law, t);
    return Vec(c0 + s.position + rotate(s.angle, r_body));
  };
  const auto velocity = [&](const MotionLaw& law, double t) {
    const RigidState s = rigid_state(law, t);
    return point_velocity(s, rotate(s.angle, r_body));
  };
  MotionLaw fixed_turning;
  fixed_turning.omega = 2.0;
  for (const MotionLaw& law :
       {ramp_law(), ramp_brake_law(), erf_law(), harmonic_law(), table_law(), fixed_turning}) {
    INFO("law " << motion_law_name(law.law));
    for (double t : {0.13, 0.35, 0.61, 0.9, 1.37, 1.8, 2.2}) {
      INFO("t = " << t);
      const RigidState s = rigid_state(law, t);
      const Vec r = rotate(s.angle, r_body);
      const Vec u = point_velocity(s, r);
      const Vec a = point_acceleration(s, r);
      const double scale_v = 3.0 + 2.0 * r_body.norm();
      const Vec du = (point(law, t + h) - point(law, t - h)) / (2 * h);
      CHECK((du - u).norm() <= rel * scale_v);
      const Vec da = (velocity(law, t + h) - velocity(law, t - h)) / (2 * h);
      CHECK((da - a).norm() <= rel * (a.norm() + scale_v));
      // The second difference of the position itself: round-off eps |x| / h^2 with
      // h = 1e-4 s is about 1e-7, hence the looser 1e-5.
      const double H = 1e-4;
      const Vec d2 = (point(law, t + H) - 2 * point(law, t) + point(law, t - H)) / (H * H);
      CHECK((d2 - a).norm() <= 1e-5 * (a.norm() + scale_v));
    }
  }
  // Pure rotation: the centripetal acceleration -omega^2 r.
  const RigidState s = rigid_state(fixed_turning, 1.0);
  const Vec r = rotate(s.angle, r_body);
  CHECK((point_acceleration(s, r) + 4.0 * r).norm() <= 1e-15);
  CHECK(point_velocity(s, r).dot(r) == Approx(0.0).margin(1e-15));
}
