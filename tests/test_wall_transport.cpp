// The transport at the walls (wall_transport.hpp) on a tilted, sliding plate: what carries
// a particle within dx/2 of the surface (its power in P_shift: test_ledger_boundaries.cpp).
#include "ghost_plates.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace dsph;
using namespace dsph::ghost_test;

TEST_CASE("Within dx/2 of a surface a particle is not carried into it, in proportion to its "
          "depth in that layer: moving away, or above it, it is carried by u") {
  // A plate through (1, 0.3) at 17 degrees, sliding at u_B = (0.25, -0.1); fluid above
  // it from 0.6 dx on, and test particles over its middle at heights z (in dx) moving
  // into it, or away, at 0.7 m/s relative to it, with 0.3 m/s along it.
  const double angle = 17.0 * M_PI / 180.0;
  const Vec centre(1.0, 0.3), t = unit(angle), n(-t[1], t[0]);
  MotionLaw slide;
  slide.law = MotionLawKind::table;
  slide.table = {{0.0, 0.25, -0.1, 0.0}};
  const Vec u_B(0.25, -0.1);
  const std::vector<Solid> solids = {plate(centre, angle, columns(1.6), centre, slide)};
  Case c = box_case();
  c.scheme.shifting = Shifting::none; // carried by u alone but for the walls' correction
  c.scheme.wall_transport = WallTransport::no_penetration;
  std::vector<Vec> x = lattice(c.domain, [&](const Vec& p) {
    const double z = (p - centre).dot(n);
    return z > 0.6 * dx && (p - centre).norm() < 0.6;
  });
  const std::size_t first_test = x.size();
  const std::vector<double> heights = {-0.1, 0.0, 0.1, 0.25, 0.4, 0.49, 0.51, 0.8};
  std::vector<Vec> u(x.size(), Vec::Zero());
  for (const double into : {-0.7, 0.5}) // into the plate, away from it
    for (std::size_t k = 0; k < heights.size(); ++k) {
      const double along = (into < 0 ? -0.3 : 0.06) + 0.03 * static_cast<double>(k);
      x.push_back(centre + along * t + heights[k] * dx * n);
      u.push_back(u_B + 0.3 * t + into * n);
    }
  FluidParticles fluid;
  for (std::size_t i = 0; i < x.size(); ++i)
    fluid.push_back(x[i], u[i], 1.0, dx * dx);
  Simulation sim(c, fluid, solids);
  std::vector<double> dydt;
  const StagePowers powers = sim.derivative(dydt);
  const StateView<const double> rate(sim.layout(), dydt.data());
  for (std::size_t i = first_test; i < x.size(); ++i) {
    const std::size_t k = (i - first_test) % heights.size();
    const double z = heights[k];
    const Vec relative = u[i] - u_B;
    const double into = relative.dot(n);
    const double w = std::clamp(z / 0.5, 0.0, 1.0); // the depth in the layer of dx/2
    const Vec expected = into < 0.0 ? u[i] - ((1.0 - w) * into) * n : u[i];
    const Vec carried(rate.r[0][i], rate.r[1][i]);
    INFO("z = " << z << " dx, (u - u_B) . n = " << into << ": carried at " << carried.transpose()
                << ", expected " << expected.transpose());
    CHECK((carried - expected).norm() < 1e-12);
    CHECK(std::abs((carried - u[i]).dot(t)) < 1e-12); // nothing along the surface
  }
  // The law does act: at the surface the motion into it is gone.
  const Vec at_surface(rate.r[0][first_test + 1], rate.r[1][first_test + 1]);
  CHECK(std::abs((at_surface - u_B).dot(n)) < 1e-12);
  // Counted: the six test particles below dx/2 moving into the plate, and no other.
  CHECK(powers.transport_held == 6);
}
