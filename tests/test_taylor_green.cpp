// Taylor-Green vortex at Re = 100 (docs/references.md): the kinetic energy
// decays as exp(-16 pi^2 nu t), E/E0 = 0.206 at t = 1.
//
// Measured (see the foundation issue's note and issue 15's): with the paper's scheme
// at h/dx = 2 the Monaghan-Cleary viscous operator on a lattice converges to +3.9 % of
// the exact Laplacian (a quadrature error that does not vanish at fixed h/dx), and the
// stretched lattice near the stagnation points goes unstable at t ~ 0.2, which raises
// the decay over [0, 1] by +86 % at dx = 1/50 and +13.1 % at 1/100. At h/dx = 3 it is
// +52 % at 1/50 and +2.4 % at 1/100. The default delta_plus shifting keeps the lattice
// from stretching: at h/dx = 2 the decay is within 1 % at 1/50 and 1/100.
#include "fluid/initial_conditions.hpp"
#include "periodic_box.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace dsph;

namespace {

// The paper's scheme is shifting none with eq. (2)'s viscous operator (monaghan).
Case taylor_green(int n, double h_over_dx, Shifting shifting,
                  ViscousOperator op = Case::Scheme{}.viscous_operator) {
  Case c = test::taylor_green_box(n, h_over_dx);
  c.scheme.shifting = shifting;
  c.scheme.viscous_operator = op;
  return c;
}

// Least-squares slope of -ln(E_K / E_K0) against t over the whole run.
double decay_rate(const Case& c) {
  Simulation sim(c, fill_tank(c));
  const double E0 = sim.initial_energies().E_K;
  double st = 0, sy = 0, stt = 0, sty = 0;
  int samples = 0;
  auto add = [&](double t, double E) {
    const double y = -std::log(E / E0);
    st += t;
    sy += y;
    stt += t * t;
    sty += t * y;
    ++samples;
  };
  add(0.0, E0);
  while (sim.step_index() < sim.time_step().steps) {
    const bool sample = sim.step_index() % 10 == 0;
    sim.step(sample);
    if (sample && sim.step_index() > 1)
      add(sim.sampled_row().t, sim.sampled_row().energies.E_K);
  }
  add(sim.time(), sim.current_row().energies.E_K);
  CHECK(sim.max_relative_identity_residual() < 1e-10);
  return (samples * sty - st * sy) / (samples * stt - st * st);
}

} // namespace

// Both resolutions within 1 % (measured: +0.66 % at 1/50, -0.87 % at 1/100; the paper's
// scheme at this h/dx: +86 % and +13.1 %). The error is no longer dominated by dx and
// changes sign between them, so no order is asserted.
TEST_CASE("Taylor-Green decay rate with the defaults (h/dx = 2, delta_plus): within 5 % of "
          "16 pi^2 nu at dx = 1/100 and 1/50") {
  const double analytic = 16.0 * M_PI * M_PI * 0.01;
  const double fine = decay_rate(taylor_green(100, 2.0, Shifting::delta_plus)); // the shipped case
  const double coarse = decay_rate(taylor_green(50, 2.0, Shifting::delta_plus));
  const double fine_error = std::abs(fine / analytic - 1.0);
  const double coarse_error = std::abs(coarse / analytic - 1.0);
  INFO("decay rate " << fine << " at dx = 1/100, " << coarse << " at 1/50; analytic " << analytic);
  CHECK(fine_error < 0.05);
  CHECK(coarse_error < 0.05);
  WARN("Taylor-Green decay-rate error, delta_plus, h/dx = 2: "
       << 100 * (coarse / analytic - 1.0) << " % at dx = 1/50, " << 100 * (fine / analytic - 1.0)
       << " % at dx = 1/100");
}

TEST_CASE("Taylor-Green decay rate with the paper's scheme at h/dx = 3: within 5 % of "
          "16 pi^2 nu, and closer as dx halves") {
  const double analytic = 16.0 * M_PI * M_PI * 0.01;
  const double fine = decay_rate(taylor_green(100, 3.0, Shifting::none, ViscousOperator::monaghan));
  const double coarse =
      decay_rate(taylor_green(50, 3.0, Shifting::none, ViscousOperator::monaghan));
  const double fine_error = std::abs(fine / analytic - 1.0);
  const double coarse_error = std::abs(coarse / analytic - 1.0);
  INFO("decay rate " << fine << " at dx = 1/100, " << coarse << " at 1/50; analytic " << analytic);
  CHECK(fine_error < 0.05);
  CHECK(fine_error < coarse_error);
  WARN("Taylor-Green decay-rate error, paper's scheme, h/dx = 3: "
       << 100 * coarse_error << " % at dx = 1/50, " << 100 * fine_error << " % at dx = 1/100");
}

// The paper's scheme at h/dx = 2: the stretched lattice near the stagnation points goes
// unstable at t ~ 0.2 and raises the decay over [0, 1] (see the top of this file). The
// limit is the measured error (+13.1 %) plus 3 points, so that the figure behind the
// paper's settings is guarded; delta_plus (above) brings it under 5 %.
TEST_CASE("Taylor-Green with the paper's scheme at h/dx = 2, dx = 1/100: the decay-rate error "
          "as measured") {
  const double analytic = 16.0 * M_PI * M_PI * 0.01;
  const double rate = decay_rate(taylor_green(100, 2.0, Shifting::none, ViscousOperator::monaghan));
  const double error = rate / analytic - 1.0;
  WARN("Taylor-Green decay-rate error at h/dx = 2, dx = 1/100: " << 100 * error << " %");
  CHECK(error > 0.0);
  CHECK(error < 0.16);
}
