// Passive Lagrangian trackers: seeding, transport by the interpolated SPH velocity, and
// projection out of bodies.
#include "fluid/initial_conditions.hpp"
#include "neighbours/parallel.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;

namespace {

Case periodic_box(int n) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  c.resolution.dx = 1.0 / n;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  c.time.end = 0.1;
  c.trackers.lo = Vec(0.1, 0.1);
  c.trackers.hi = Vec(0.9, 0.9);
  c.trackers.spacing = 0.8 / 13; // off the particle lattice
  c.trackers.bands = 4;
  return c;
}

Solid circle(const Vec& centre, double radius, int sides) {
  Solid s;
  s.name = "disc";
  s.reference_point = centre;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    s.outline.push_back(radius * Vec(std::cos(a), std::sin(a)));
  }
  return s;
}

// The Taylor-Green velocity field is steady in shape and decays as exp(-8 pi^2 nu t):
// trackers follow dx/dt = u(x, t), integrated here with small RK4 steps.
Vec analytic_path(Vec x, double nu, double t_end) {
  const int steps = 2000;
  const double dt = t_end / steps;
  auto u = [nu](const Vec& p, double t) { return taylor_green_velocity(p, 1.0, 1.0, nu, t); };
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const Vec k1 = u(x, t);
    const Vec k2 = u(x + 0.5 * dt * k1, t + 0.5 * dt);
    const Vec k3 = u(x + 0.5 * dt * k2, t + 0.5 * dt);
    const Vec k4 = u(x + dt * k3, t + dt);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

} // namespace

TEST_CASE("Trackers are seeded on the region's lattice, outside bodies, in bands by height") {
  Case c = periodic_box(20);
  const TrackerSeeds none = seed_trackers(Case{}, {});
  CHECK(none.size() == 0);
  const TrackerSeeds all = seed_trackers(c, {});
  CHECK(all.size() == 13 * 13);
  int per_band[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < all.size(); ++k) {
    const int expected = static_cast<int>((all.r[1][k] - 0.1) / 0.2);
    CHECK(all.band[k] == expected);
    ++per_band[all.band[k]];
  }
  for (int b : per_band)
    CHECK(b > 0);
  const std::vector<Solid> disc = {circle(Vec(0.5, 0.5), 0.2, 64)};
  const TrackerSeeds around = seed_trackers(c, disc);
  CHECK(around.size() < all.size());
  for (std::size_t k = 0; k < around.size(); ++k)
    CHECK((Vec(around.r[0][k], around.r[1][k]) - Vec(0.5, 0.5)).norm() > 0.19);
}

TEST_CASE("In a uniform stream every tracker moves with the stream to round-off") {
  Case c = periodic_box(20);
  c.fluid.nu = 0.0;
  c.scheme.delta = 0.0;
  c.initial.velocity = Vec(1.0, 0.5);
  Simulation sim(c, fill_tank(c));
  const TrackerSeeds start = seed_trackers(c, {});
  REQUIRE(sim.tracker_count() == start.size());
  for (int k = 0; k < 10; ++k)
    sim.step();
  double worst = 0.0;
  for (std::size_t k = 0; k < start.size(); ++k)
    for (int a = 0; a < dim; ++a)
      worst = std::max(worst, std::abs(sim.state().tracker[a][k] -
                                       (start.r[a][k] + c.initial.velocity[a] * sim.time())));
  CHECK(worst < 1e-12);
}

// Largest distance between a tracker and its analytic path after t = 0.2, and the
// longest analytic path, in the Taylor-Green vortex at dx = 1/n, h/dx = 3.
static std::pair<double, double> taylor_green_tracker_error(int n) {
  Case c = periodic_box(n);
  c.resolution.h_over_dx = 3.0;
  c.initial.flow = InitialFlow::taylor_green;
  c.time.end = 0.2;
  Simulation sim(c, fill_tank(c));
  const TrackerSeeds start = seed_trackers(c, {});
  while (sim.step_index() < sim.time_step().steps)
    sim.step();
  double worst = 0.0, longest = 0.0;
  for (std::size_t k = 0; k < start.size(); ++k) {
    const Vec x0(start.r[0][k], start.r[1][k]);
    const Vec exact = analytic_path(x0, c.fluid.nu, sim.time());
    const Vec got(sim.state().tracker[0][k], sim.state().tracker[1][k]);
    worst = std::max(worst, (got - exact).norm());
    longest = std::max(longest, (exact - x0).norm());
  }
  return {worst, longest};
}

// Measured: worst error 4.1 % of the longest path at dx = 1/50 and 1.1 % at 1/100, an
// observed order of 1.9 (the SPH flow's own error, mostly its faster decay, included).
TEST_CASE("In the Taylor-Green vortex trackers converge to the analytic particle paths") {
  const auto [coarse, longest] = taylor_green_tracker_error(50);
  const auto [fine, longest_fine] = taylor_green_tracker_error(100);
  INFO("worst error " << coarse << " (1/50), " << fine << " (1/100); longest path " << longest);
  REQUIRE(longest > 0.15);
  CHECK(longest_fine == longest);
  CHECK(fine < 0.015 * longest);
  CHECK(std::log2(coarse / fine) > 1.5);
}

TEST_CASE("A tracker inside a body is moved to the nearest point of its surface") {
  const Domain box{{0.0, 0.0}, {1.0, 1.0}, {false, false}};
  const std::vector<Solid> disc = {circle(Vec(0.5, 0.5), 0.2, 256)};
  const std::vector<RigidState> states(1);
  std::vector<double> x = {0.55, 0.9, 1.2}, y = {0.5, 0.9, 0.5};
  const std::size_t moved = keep_trackers_in_fluid(box, disc, states, {x.data(), y.data()}, 3);
  CHECK(moved == 2);
  CHECK(distance_to_outline(disc[0], states[0], Vec(x[0], y[0])) < 1e-12); // onto the outline
  CHECK((Vec(x[0], y[0]) - Vec(0.5, 0.5)).norm() == Approx(0.2).epsilon(1e-4));
  CHECK(x[1] == 0.9); // in the fluid: left alone
  CHECK(x[2] == 1.0); // beyond the wall: back onto it
}

TEST_CASE("Tracker paths are bitwise the same with 1 and 2 threads") {
  Case c = periodic_box(20);
  c.initial.flow = InitialFlow::taylor_green;
  auto run = [&](int threads) {
    set_thread_count(threads);
    Simulation sim(c, fill_tank(c));
    for (int k = 0; k < 5; ++k)
      sim.step();
    const StateView<const double> y = sim.state();
    return std::vector<double>(y.tracker[0], y.tracker[0] + 2 * sim.tracker_count());
  };
  const std::vector<double> one = run(1), two = run(2);
  set_thread_count(0);
  CHECK(one == two);
}
