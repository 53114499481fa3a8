// Probes (src/readings/probes.hpp): the Shepard interpolation reads a uniform stream exactly and a
// Taylor-Green vortex to the accuracy of the flow itself.
#include "fluid/initial_conditions.hpp"
#include "periodic_box.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace dsph;

namespace {

// The Taylor-Green box with p_b = 0.75 and the flow left to each test.
Case periodic_box(int n, double h_over_dx) {
  Case c = test::taylor_green_box(n, h_over_dx);
  c.initial.flow = InitialFlow::rest;
  c.fluid.p_background = 0.75;
  return c;
}

} // namespace

TEST_CASE("A probe in a uniform stream reads the stream exactly") {
  Case c = periodic_box(40, 2.0);
  c.initial.velocity = Vec(0.7, -0.3);
  Simulation sim(c, fill_tank(c));
  for (int k = 0; k < 3; ++k)
    sim.step();
  // A lattice point (a particle at the probe), points between particles, and points
  // whose support wraps across the periodic sides.
  const std::vector<Vec> points = {Vec(0.5125, 0.5125), Vec(0.3, 0.71), Vec(0.001, 0.999),
                                   Vec(0.999, 0.5)};
  const std::vector<ProbeValues> v = sim.probe(points);
  REQUIRE(v.size() == points.size());
  for (const ProbeValues& p : v) {
    CHECK(p.u == Approx(0.7).margin(1e-12));
    CHECK(p.v == Approx(-0.3).margin(1e-12));
    CHECK(p.p == Approx(0.75).margin(1e-12));
    CHECK(p.omega == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("A probe line through a Taylor-Green vortex reads the analytic field within 1 %") {
  // dx = 1/100 at the default h/dx = 2, along y = 0.13 (x from 0 to 1) at the start, where
  // the particles carry the analytic field: what is left is the interpolation's error.
  Case c = periodic_box(100, 2.0);
  c.fluid.p_background = 0.0;
  c.initial.flow = InitialFlow::taylor_green;
  Simulation sim(c, fill_tank(c));
  std::vector<Vec> line;
  for (int k = 0; k < 50; ++k)
    line.emplace_back(k / 49.0, 0.13);
  const std::vector<ProbeValues> v = sim.probe(line);
  const double nu = c.fluid.nu;
  double u_error = 0, p_error = 0, omega_error = 0;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const Vec exact = taylor_green_velocity(line[k], 1.0, 1.0, nu, 0.0);
    const double p = taylor_green_pressure(line[k], 1.0, 1.0, 1.0, nu, 0.0);
    // omega = dv/dx - du/dy = 2 k U cos(kx) cos(ky), k = 2 pi.
    const double omega =
        4.0 * M_PI * std::cos(2.0 * M_PI * line[k][0]) * std::cos(2.0 * M_PI * line[k][1]);
    u_error = std::max({u_error, std::abs(v[k].u - exact[0]), std::abs(v[k].v - exact[1])});
    p_error = std::max(p_error, std::abs(v[k].p - p));
    omega_error = std::max(omega_error, std::abs(v[k].omega - omega));
  }
  // Of the amplitudes: U, rho0 U^2 / 2 and 2 k U.
  WARN("Taylor-Green, dx = 1/100, h/dx = 2: the probe line's largest error "
       << 100 * u_error << " % of U in u and v, " << 100 * p_error / 0.5
       << " % of rho0 U^2 / 2 in p, " << 100 * omega_error / (4.0 * M_PI)
       << " % of 2 k U in the vorticity");
  CHECK(u_error < 0.01);
  CHECK(p_error < 0.01 * 0.5);
  CHECK(omega_error < 0.01 * 4.0 * M_PI);
}

TEST_CASE("Probes are the Shepard sums over the nearest periodic images, particles having moved") {
  // After the particles have crossed the periodic sides, the probes against the sums taken
  // here over every particle at its nearest image (independent of the grid and its shifts).
  Case c = periodic_box(50, 3.0);
  c.initial.flow = InitialFlow::taylor_green;
  c.initial.velocity = Vec(0.4, 0.3); // carried across the sides
  Simulation sim(c, fill_tank(c));
  while (sim.time() < 0.1)
    sim.step();
  const std::vector<Vec> points = {Vec(0.001, 0.5), Vec(0.5, 0.999), Vec(0.999, 0.002),
                                   Vec(0.37, 0.61)};
  const std::vector<ProbeValues> v = sim.probe(points);
  const StateView<const double> y = sim.state();
  const FluidFields& f = sim.fluid_fields();
  const std::vector<double>& omega = sim.output_fields().vorticity;
  const WendlandC2 kernel(c.h());
  for (std::size_t k = 0; k < points.size(); ++k) {
    double w = 0, u = 0, vy = 0, p = 0, om = 0;
    for (std::size_t j = 0; j < sim.fluid_count(); ++j) {
      const double dx = c.domain.displacement(0, points[k][0], y.r[0][j]);
      const double dy = c.domain.displacement(1, points[k][1], y.r[1][j]);
      const double wj = kernel.value(std::sqrt(dx * dx + dy * dy)) * f.volume[j];
      w += wj;
      u += wj * y.u[0][j];
      vy += wj * y.u[1][j];
      p += wj * f.pressure[j];
      om += wj * omega[j];
    }
    INFO("probe at (" << points[k][0] << ", " << points[k][1] << ")");
    CHECK(v[k].u == Approx(u / w).margin(1e-12));
    CHECK(v[k].v == Approx(vy / w).margin(1e-12));
    CHECK(v[k].p == Approx(p / w).margin(1e-12));
    CHECK(v[k].omega == Approx(om / w).margin(1e-10));
  }
}
