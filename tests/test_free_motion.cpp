// A free body's equations (free_motion.hpp) on their own: the mass and inertia of uniform
// outlines against their closed forms, equation (1) and identity (2) term by term, and the
// refusals of a body that cannot move.
#include "bodies/free_motion.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;

TEST_CASE("A uniform outline's mass, centroid and polar moment are the closed forms") {
  // A rectangle a x b with a corner at the origin: m = rho a b, centroid (a/2, b/2), polar
  // moment about the origin m (a^2 + b^2) / 3.
  const double a = 2.0, b = 0.5, rho = 3.0;
  const OutlineInertia box = outline_inertia({{0, 0}, {a, 0}, {a, b}, {0, b}}, rho);
  CHECK(box.mass == Approx(rho * a * b));
  CHECK(box.centroid.x() == Approx(a / 2));
  CHECK(box.centroid.y() == Approx(b / 2));
  CHECK(box.inertia == Approx(box.mass * (a * a + b * b) / 3.0));
  // A regular 720-gon of radius R about its centre: m R^2 / 2 within the polygon's error.
  std::vector<Vec> circle;
  const double R = 0.5;
  for (int k = 0; k < 720; ++k)
    circle.emplace_back(R * std::cos(2 * M_PI * k / 720), R * std::sin(2 * M_PI * k / 720));
  const OutlineInertia disc = outline_inertia(circle, 1.0);
  CHECK(disc.mass == Approx(M_PI * R * R).epsilon(1e-4));
  CHECK(disc.inertia == Approx(0.5 * disc.mass * R * R).epsilon(1e-4));
  CHECK(disc.centroid.norm() < 1e-15);
}

TEST_CASE("Equation (1) of a free body and its identity (2), term by term") {
  MotionLaw law; // towed along x at 2 m/s from t = 0, no ramp
  law.law = MotionLawKind::ramp;
  law.velocity = Vec(2.0, 0.0);
  law.t_ramp = 0.5;
  FreeMotion f;
  f.free = {false, true, true};
  f.mass = 3.0;
  f.inertia = 0.4;
  f.stiffness = {0.0, 5.0, 0.7};
  f.damping = {0.0, 0.2, 0.05};
  FreeBodyValues y{};
  y[kQy] = 0.1, y[kVy] = -0.3, y[kQr] = 0.2, y[kVr] = 1.5;
  FluidLoad load;
  load.force = Vec(-0.8, 0.6);
  load.moment = 0.25;
  const double t = 0.2;
  const RigidState s = free_rigid_state(law, f, t, y, {0.0, 0.0, 0.0});
  // The fluid's power from the load at the body's velocity, as eq. (13) sums it.
  load.Pbf = -(load.force.dot(s.velocity) + load.moment * s.omega);
  f.gravity = Vec(0.0, -9.81);
  const FreeBodyRates r = free_body_rates(law, f, t, y, load);
  // y: m a = F + m g - k q - c v (the anchor does not move in y); rotation: I alpha = M - k
  // theta - c omega.
  CHECK(r.acceleration[1] == Approx((0.6 + 3.0 * -9.81 - 5.0 * 0.1 - 0.2 * -0.3) / 3.0));
  CHECK(r.acceleration[2] == Approx((0.25 - 0.7 * 0.2 - 0.05 * 1.5) / 0.4));
  CHECK(r.derivative[kQy] == -0.3);
  CHECK(r.derivative[kVy] == r.acceleration[1]);
  CHECK(r.derivative[kQdamp] == Approx(0.2 * 0.09 + 0.05 * 2.25));
  CHECK(r.derivative[kWanchor] == 0.0);
  // x is held to the law: the drive supplies m a_x - F_x.
  const RigidState p = rigid_state(law, t);
  CHECK(s.position[0] == p.position[0]);
  CHECK(s.position[1] == 0.1);
  CHECK(r.derivative[kWdrive] == Approx((3.0 * p.acceleration[0] + 0.8) * p.velocity[0]));
  CHECK(std::abs(r.identity_residual) < 1e-14 * r.scale);
  // The energies: kinetic of both directions and the turn, gravity's, the springs'.
  const FreeBodyEnergies e = free_body_energies(law, f, t, y);
  CHECK(e.E_K == Approx(0.5 * 3.0 * (p.velocity[0] * p.velocity[0] + 0.09) + 0.5 * 0.4 * 2.25));
  CHECK(e.E_P == Approx(3.0 * 9.81 * 0.1));
  CHECK(e.E_S == Approx(0.5 * 5.0 * 0.01 + 0.5 * 0.7 * 0.04));
}

TEST_CASE("An anchor that moves works on the body through its spring") {
  MotionLaw law; // the anchor swings in y
  law.law = MotionLawKind::harmonic;
  law.velocity = Vec(0.0, 1.0);
  law.period = 2.0;
  FreeMotion f;
  f.free = {false, true, false};
  f.mass = 1.0;
  f.stiffness = {0.0, 4.0, 0.0};
  f.damping = {0.0, 0.5, 0.0};
  FreeBodyValues y{};
  y[kQy] = 0.05, y[kVy] = 0.1;
  const double t = 0.3;
  const RigidState a = rigid_state(law, t);
  const FreeBodyRates r = free_body_rates(law, f, t, y, FluidLoad{});
  const double spring = -4.0 * (0.05 - a.position[1]) - 0.5 * (0.1 - a.velocity[1]);
  CHECK(r.acceleration[1] == Approx(spring));
  CHECK(r.derivative[kWanchor] == Approx(spring * a.velocity[1]));
  CHECK(std::abs(r.identity_residual) < 1e-14 * r.scale);
}

TEST_CASE("A free body without a positive mass, inertia or with a negative spring is refused") {
  FreeMotion f;
  f.free = {true, false, false};
  f.mass = 1.0;
  CHECK_NOTHROW(check_free_motion(f));
  f.mass = 0.0;
  CHECK_THROWS_WITH(check_free_motion(f), Catch::StartsWith("mass:"));
  f.mass = std::nan("");
  CHECK_THROWS_WITH(check_free_motion(f), Catch::StartsWith("mass:"));
  f.mass = 1.0;
  f.free[2] = true; // turning needs an inertia
  CHECK_THROWS_WITH(check_free_motion(f), Catch::StartsWith("inertia:"));
  f.inertia = 0.1;
  f.stiffness[0] = -1.0;
  CHECK_THROWS_WITH(check_free_motion(f), Catch::StartsWith("stiffness:"));
  f.stiffness[0] = 0.0;
  f.damping[2] = INFINITY;
  CHECK_THROWS_WITH(check_free_motion(f), Catch::StartsWith("damping:"));
  CHECK_NOTHROW(check_free_motion(FreeMotion{})); // nothing free: nothing to check
}
