// The SPH vorticity written to the particle files, against the Taylor-Green vortex's
// omega = 2 k U cos(kx) cos(ky).
#include "initial_conditions.hpp"
#include "simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;

TEST_CASE("SPH vorticity of the Taylor-Green vortex within 3 % of 2 k U") {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  c.resolution.dx = 1.0 / 64;
  c.fluid.nu = 0.01;
  c.initial.flow = InitialFlow::taylor_green;
  Simulation sim(c, fill_tank(c));
  const OutputFields& out = sim.output_fields();
  const StateView<const double> y = sim.state();
  const double k = 2 * M_PI;
  double worst = 0.0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    const double exact = 2 * k * std::cos(k * y.r[0][i]) * std::cos(k * y.r[1][i]);
    worst = std::max(worst, std::abs(out.vorticity[i] - exact));
    CHECK(out.neighbours[i] >= 44);
  }
  // The kernel smooths the field by about (kh)^2 / 4 = 1 % at h = 2 dx.
  CHECK(worst < 0.03 * 2 * k);
}
