// Bodies the fluid moves (free_motion.hpp) against numbers the code does not make: a body at
// rest stays at rest, a spring's frequency sqrt(k / m) and with the added mass of potential
// flow, the ledger of the whole fluid-body system, and a restart.
#include "boundary_scene.hpp"
#include "fluid/initial_conditions.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace dsph;
using namespace dsph::boundary_test;

namespace {

Case::Body free_circle(const Vec& centre, double radius, std::array<bool, 3> free, double mass) {
  Case::Body b;
  b.shape.name = "disc";
  b.shape.shape = "circle";
  b.shape.center = centre;
  b.shape.radius = radius;
  b.free.free = free;
  b.free.mass = mass;
  b.free.inertia = 0.5 * mass * radius * radius;
  b.inertia_given = true;
  return b;
}

Case closed_tank(double side, double dx) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {side, side}, {false, false}};
  c.resolution.dx = dx;
  c.fluid.c0 = 10.0;
  c.fluid.nu = 0.01;
  return c;
}

// The period of the first free body's swing in y, from the zero crossings of its velocity
// (interpolated between steps) over t in [from, to].
struct Swing {
  double period = 0.0;
  std::size_t zeros = 0;
};
Swing swing_in_y(Simulation& sim, double from, double to) {
  std::vector<double> zeros;
  double t_prev = sim.time(), v_prev = sim.free_body_values()[0][kVy];
  while (sim.time() < to) {
    sim.step();
    const double v = sim.free_body_values()[0][kVy];
    if (t_prev >= from && v_prev != 0.0 && (v > 0) != (v_prev > 0))
      zeros.push_back(t_prev + (sim.time() - t_prev) * v_prev / (v_prev - v));
    t_prev = sim.time();
    v_prev = v;
  }
  Swing s;
  s.zeros = zeros.size();
  if (zeros.size() > 1)
    s.period = 2.0 * (zeros.back() - zeros.front()) / static_cast<double>(zeros.size() - 1);
  return s;
}

} // namespace

// Nothing pushes it: the fluid at rest in a closed tank without gravity, the body free in
// x, y and rotation. The fluid's lattice round the disc relaxes (shifting moves particles,
// the pressure ripples) and the body answers that; the bound is what those ripples give it.
TEST_CASE("A free body in fluid at rest without gravity stays where it is") {
  Case c = closed_tank(2.0, 0.05);
  c.bodies = {free_circle(Vec(1.0, 1.0), 0.25, {true, true, true}, 0.2)};
  Simulation sim = make_simulation(c);
  run_to(sim, 0.5);
  const FreeBodyValues& v = sim.free_body_values()[0];
  WARN("free disc in fluid at rest, t = 0.5 s: displacement (" << v[kQx] << ", " << v[kQy]
                                                               << ") m, angle " << v[kQr]);
  CHECK(std::hypot(v[kQx], v[kQy]) < 1e-12);
  CHECK(std::abs(v[kQr]) < 1e-12);
}

// A disc of m = 1 kg/m on a spring k = 4 pi^2 N/m^2 in a fluid of density 1e-3 (its added
// mass 8e-4 m): under gravity it swings about the spring's sag m g / k with the period
// 2 pi sqrt(m / k) = 1 s. Read from the zero crossings of its velocity over three periods.
TEST_CASE("A body on a spring in a light fluid swings at sqrt(k / m)") {
  Case c = closed_tank(4.0, 0.1);
  c.fluid.rho0 = 1e-3;
  c.fluid.gravity = Vec(0.0, -1.0);
  c.initial.flow = InitialFlow::hydrostatic;
  Case::Body b = free_circle(Vec(2.0, 2.0), 0.5, {false, true, false}, 1.0);
  const double k = 4.0 * M_PI * M_PI;
  b.free.stiffness = {0.0, k, 0.0};
  c.bodies = {b};
  Simulation sim = make_simulation(c);
  const Swing swing = swing_in_y(sim, 0.0, 3.2);
  REQUIRE(swing.zeros >= 5);
  const double period = swing.period;
  const double expected = 2.0 * M_PI * std::sqrt(1.0 / k);
  WARN("spring in a light fluid: period " << period << " s from " << swing.zeros
                                          << " velocity zeros, sqrt(m/k) gives " << expected);
  CHECK(period == Approx(expected).epsilon(0.005));
}

// A disc as dense as the fluid on a spring, in fluid at rest without gravity (so without
// the ambient pressure whose drag on moving bodies docs/free_bodies.md measures), its anchor
// moved by 0.2 R and stopped: it swings at omega^2 = k / (m + C_a rho_f pi R^2), C_a =
// 1.018 in this tank (the added-mass test's figure), k chosen for a period of 1 s with it;
// without the added mass the period would be 0.71 s. Read from the zero crossings of its
// velocity over t in [0.4, 1.9] s. The fluid is inviscid (nu = 0) and the swing's KC =
// 2 pi A / D is 0.6: no drag to speak of. Measured at D/dx = 20: C_a = 1.011 (with c0 = 20
// instead of 10: 1.015; over [0.4, 2.4] s: 1.015); at D/dx = 10, c0 = 20: 0.977.
TEST_CASE("A body on a spring in fluid swings with its added mass") {
  const double R = 0.1, rho = 1.0;
  Case c = closed_tank(2.0, 2.0 * R / 20);
  c.fluid.nu = 0.0;
  c.reference.L = 2.0 * R;
  const double m = rho * M_PI * R * R, m_a = 1.018 * rho * M_PI * R * R;
  const double k = 4.0 * M_PI * M_PI * (m + m_a);
  Case::Body b = free_circle(Vec(1.0, 1.0), R, {false, true, false}, m);
  b.motion.law = MotionLawKind::ramp_brake;
  b.motion.velocity = Vec(0.0, 0.2);
  b.motion.t_ramp = 0.05;
  b.motion.t_brake_start = 0.05;
  b.motion.t_stop = 0.15; // the anchor moves by 0.02 m = 0.2 R
  b.free.stiffness = {0.0, k, 0.0};
  c.bodies = {b};
  Simulation sim = make_simulation(c);
  const Swing swing = swing_in_y(sim, 0.4, 1.9);
  REQUIRE(swing.zeros >= 3);
  const double period = swing.period;
  const double added = k * period * period / (4.0 * M_PI * M_PI) - m;
  WARN("spring in fluid: period " << period << " s from " << swing.zeros
                                  << " velocity zeros (1 s with C_a = 1.018); C_a "
                                  << added / (rho * M_PI * R * R));
  CHECK(added / (rho * M_PI * R * R) == Approx(1.018).epsilon(0.03));
}

// A disc twice as dense as the fluid released from rest in a closed tank, inviscid: until the
// wake matters it falls at a = (rho_s - rho_f) g / (rho_s + C_a rho_f), C_a = 1.018 with the
// tank's blockage (the added-mass test's figure). The gravity acts on the body alone, reduced
// by its buoyancy, g (1 - rho_f / rho_s) = 0.5 m/s^2, the fluid's gravity zero: the same
// motion in an incompressible fluid, and what cases/cylinder_settling.toml does. The mean
// acceleration over t in [0.1, 0.3] s (c0 = 20: sound crosses the tank and back in 0.2 s).
// Measured: +1.9 % at D/dx = 10, +0.5 % at 20. With the fluid's own gravity instead (a
// hydrostatic start) 0.88 of it: the ambient pressure's drag of docs/free_bodies.md.
TEST_CASE("A heavy disc released from rest falls with its added mass") {
  const double R = 0.1, rho = 1.0, rho_s = 2.0;
  Case c = closed_tank(2.0, 2.0 * R / 10);
  c.fluid.nu = 0.0;
  c.fluid.c0 = 20.0;
  c.reference.L = 2.0 * R;
  Case::Body b = free_circle(Vec(1.0, 1.0), R, {false, true, false}, rho_s * M_PI * R * R);
  b.free.gravity = Vec(0.0, -1.0 * (1.0 - rho / rho_s));
  b.gravity_given = true;
  c.bodies = {b};
  Simulation sim = make_simulation(c);
  const auto velocity_at = [&](double t) {
    while (sim.time() < t - 1e-12)
      sim.step();
    return sim.free_body_values()[0][kVy];
  };
  const double v0 = velocity_at(0.1), t0 = sim.time();
  const double v1 = velocity_at(0.3), t1 = sim.time();
  const double a = -(v1 - v0) / (t1 - t0);
  const double expected = (rho_s - rho) * 1.0 / (rho_s + 1.018 * rho);
  WARN("heavy disc released: mean acceleration " << a << " m/s^2 over [0.1, 0.3] s, "
                                                 << a / expected << " of potential flow's");
  CHECK(a == Approx(expected).epsilon(0.03));
}

// A towed disc free in y on a spring and a damper and free to turn on a torsion spring,
// in fluid under gravity: the body's identity (2) at every stage to round-off, its balance
// (3) the Runge-Kutta error (halving dt divides its largest value over the rows by 16: the
// largest is at the start; measured 16, 17 and 14 from cfl 1 to 1/8), and the whole system's
// balance the sum of the fluid's and the body's.
TEST_CASE("The ledger of a towed body on springs closes, its balance like dt^4") {
  auto run = [](double cfl) {
    Case c = closed_tank(3.0, 0.05);
    c.domain.hi = {3.0, 1.5};
    c.fluid.gravity = Vec(0.0, -1.0);
    c.fluid.p_background = 1.0;
    c.scheme.cfl = cfl;
    c.initial.flow = InitialFlow::hydrostatic;
    Case::Body b = free_circle(Vec(1.0, 0.75), 0.2, {false, true, true}, 0.15);
    b.motion.law = MotionLawKind::ramp;
    b.motion.velocity = Vec(1.0, 0.0);
    b.motion.t_ramp = 0.2;
    b.free.stiffness = {0.0, 2.0, 0.05};
    b.free.damping = {0.0, 0.3, 0.01};
    c.bodies = {b};
    Simulation sim = make_simulation(c);
    double worst = 0.0; // the largest |balance (3)| over the rows
    while (sim.time() < 0.4 - 0.5 * sim.time_step().dt) {
      sim.step(true);
      worst = std::max(worst, std::abs(sim.sampled_row().free[0].balance_residual));
    }
    const LedgerRow row = sim.current_row();
    CHECK(sim.max_relative_free_identity_residual() < 1e-10);
    CHECK(row.free[0].W_drive != 0.0);
    CHECK(row.free[0].Q_D > 0.0);
    CHECK(row.free[0].W_A == 0.0); // the anchor does not move along y or turn
    CHECK(row.system_balance_residual ==
          Approx(row.balance_residual + row.free[0].balance_residual).margin(1e-15));
    WARN("towed body on springs, cfl "
         << cfl << ": identity (2) " << sim.max_relative_free_identity_residual()
         << " relative, balance (3) up to " << worst << " J/m (E_K " << row.free[0].E_K
         << ", W_drive " << row.free[0].W_drive << ")");
    return worst;
  };
  const double coarse = run(1.0), fine = run(0.5);
  CHECK(coarse > 8.0 * fine);
}

TEST_CASE("A run with a free body restored from a snapshot continues bit for bit") {
  Case c = closed_tank(2.0, 0.1);
  c.fluid.gravity = Vec(0.0, -1.0);
  c.initial.flow = InitialFlow::hydrostatic;
  c.bodies = {free_circle(Vec(1.0, 1.0), 0.25, {true, true, true}, 0.5)};
  c.bodies[0].free.stiffness = {1.0, 1.0, 0.1};
  Simulation whole = make_simulation(c);
  for (int k = 0; k < 8; ++k)
    whole.step(k % 2 == 0);
  Simulation first = make_simulation(c);
  for (int k = 0; k < 4; ++k)
    first.step(k % 2 == 0);
  Simulation second = make_simulation(c);
  second.restore(first.snapshot());
  for (int k = 4; k < 8; ++k)
    second.step(k % 2 == 0);
  const FreeBodyValues& a = whole.free_body_values()[0];
  const FreeBodyValues& b = second.free_body_values()[0];
  CHECK(a[kQy] != 0.0);
  CHECK(std::memcmp(a.data(), b.data(), sizeof a) == 0);
  CHECK(std::memcmp(whole.snapshot().state.data(), second.snapshot().state.data(),
                    whole.snapshot().state.size() * sizeof(double)) == 0);
}

// Issue 38: a body as dense as the fluid, at rest in the hydrostatic tank under the fluid's
// gravity, free in x, y and rotation, drifts less than 1 % of its size over 2 s. Its weight is
// rho0 A g; the fluid's push, eq. (12)'s buoyancy, must match it (the buoyancy test above: within
// 0.5 % once settled). Measured at t = 2 s (D = 0.4 m, g = 1 m/s^2): 1.47 mm (0.37 % of D) at
// dx = 1/20, 2.09 mm (0.52 %) at 1/40. With every cell whole (the paper's) 16.2 and 13.9 mm: the
// staircase's 3.45 % more buoyancy. Not met under g = 9.81 m/s^2 (c0 = 31.3 m/s), where the
// same force error moves it 8.5 and 12.7 mm (2.1 % and 3.2 % of D).
TEST_CASE("A neutrally buoyant body in the hydrostatic tank stays where it is") {
  for (double dx : {1.0 / 20, 1.0 / 40}) {
    Case c;
    c.domain = Domain{{0.0, 0.0}, {2.0, 1.0}, {false, false}};
    c.resolution.dx = dx;
    c.fluid.c0 = 10.0;
    c.fluid.nu = 0.01;
    c.fluid.gravity = Vec(0.0, -1.0);
    c.initial.flow = InitialFlow::hydrostatic;
    c.time.end = 2.0;
    const double D = 0.4;
    Case::Body b = free_circle(Vec(1.0, 0.5), D / 2, {true, true, true}, 1.0);
    b.density = c.fluid.rho0; // the mass and inertia from the outline
    b.inertia_given = false;
    c.bodies = {b};
    Simulation sim = make_simulation(c);
    run_to(sim, 2.0);
    const FreeBodyValues& v = sim.free_body_values()[0];
    WARN("neutrally buoyant disc D = 0.4 m at dx = " << dx << ", t = 2 s: displacement (" << v[kQx]
                                                     << ", " << v[kQy] << ") m, angle " << v[kQr]
                                                     << " rad");
    CHECK(std::hypot(v[kQx], v[kQy]) < 0.01 * D);
    CHECK(std::abs(v[kQr]) < 0.01);
  }
}
