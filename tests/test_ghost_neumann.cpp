// The Neumann pressure of eq. (3)-(4) at the ghosts: hydrostatic, an accelerating and a
// turning plate, with a_B = a_c + alpha x r - omega^2 r taken at the surface point.
#include "ghost_plates.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace dsph;
using namespace dsph::ghost_test;

TEST_CASE("Neumann pressure, eq. (3)-(4): hydrostatic p at the ghost's own depth",
          "[ghost_extension]") {
  Case c = box_case();
  const double g = 9.81, H = 1.0;
  c.fluid.c0 = 20.0;
  c.fluid.gravity = Vec(0.0, -g);
  c.fluid.p_background = 0.5;
  const double rho0 = c.fluid.rho0, pb = c.fluid.p_background;
  const auto p_hydrostatic = [&](const Vec& x) { return rho0 * g * (H - x[1]) + pb; };
  const std::vector<Solid> floor = {plate(Vec(1.0, 0.0), 0.0, columns(1.2), Vec(1.0, 0.0))};
  for (const double amplitude : {0.0, 0.25}) {
    INFO("fluid perturbed by " << amplitude << " dx");
    std::vector<Vec> x = whole_box(c.domain);
    if (amplitude > 0.0)
      x = perturbed(x, amplitude, 5);
    Simulation sim(c, fluid_at(c, x, p_hydrostatic, [](const Vec&) { return Vec(0.0, 0.0); }),
                   floor);
    std::vector<double> dydt;
    sim.derivative(dydt);
    CHECK(sim.extension_counts().shepard == 0);
    const GhostParticles& gh = sim.ghosts();
    double p_error = 0.0, rho_error = 0.0;
    for (std::size_t k = 0; k < gh.size(); ++k) {
      // p* is exact at the mirror node; dp/dn = -rho0 g adds rho0 g (y* - y_g) = rho0 g 2d.
      const double expected = p_hydrostatic(at(gh.position, k));
      p_error = std::max(p_error, std::abs(gh.pressure[k] - expected) / expected);
      rho_error =
          std::max(rho_error,
                   std::abs(gh.density[k] - (rho0 + (expected - pb) / (c.fluid.c0 * c.fluid.c0))));
    }
    CHECK(p_error < 1e-10);
    CHECK(rho_error < 1e-12);
  }
}

TEST_CASE("Neumann pressure, eq. (3)-(4): an accelerating plate", "[ghost_extension]") {
  Case c = box_case();
  const double p0 = 2.0, rho0 = c.fluid.rho0;
  // A plate tilted by 0.5 rad, started by the ramp law; at t = 0.3 t_ramp it accelerates.
  MotionLaw ramp;
  ramp.law = MotionLawKind::ramp;
  ramp.velocity = Vec(0.8, -0.6);
  ramp.t_ramp = 1.0;
  const double t = 0.3, tau = t / ramp.t_ramp, w = 2.0 * M_PI * tau;
  const Vec v = ramp.velocity * (tau - std::sin(w) / (2.0 * M_PI));
  const Vec a = ramp.velocity * (1.0 - std::cos(w)) / ramp.t_ramp;
  const Vec moved =
      ramp.velocity * ramp.t_ramp * (0.5 * tau * tau + (std::cos(w) - 1.0) / (4.0 * M_PI * M_PI));
  const double angle = 0.5;
  const Vec centre(1.0, 0.45), n(-std::sin(angle), std::cos(angle));
  const std::vector<Solid> solids = {plate(centre, angle, columns(0.6), centre, ramp)};
  // Fluid at rest at uniform pressure on the plate's fluid side, where the plate is at t.
  const std::vector<Vec> x =
      lattice(c.domain, [&](const Vec& p) { return (p - centre - moved).dot(n) > 0.0; });
  Simulation sim(c, fluid_at_rest(c, x, p0), solids);
  evaluate_at(sim, t);
  const GhostParticles& g = sim.ghosts();
  REQUIRE(g.size() == 6 * layers);
  double p_error = 0.0, u_error = 0.0, a_error = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double d = (at(g.mirror, k) - at(g.position, k)).dot(n);
    CHECK(d == Approx(2.0 * (k % layers + 0.5) * dx).epsilon(1e-12));
    const double expected = p0 + rho0 * a.dot(n) * d; // dp/dn = -rho0 a_B.n (g = 0)
    p_error = std::max(p_error, std::abs(g.pressure[k] - expected) / p0);
    u_error = std::max(u_error, (at(g.u_B, k) - v).norm());
    a_error = std::max(a_error, std::abs(g.surface_acceleration[k] - a.dot(n)));
  }
  CHECK(std::abs(a.dot(n)) > 1.0); // the Neumann term is far from negligible
  CHECK(p_error < 1e-10);
  CHECK(u_error < 1e-12);
  CHECK(a_error < 1e-12);
}

TEST_CASE("Neumann pressure, eq. (3)-(4): a turning plate with a_B = a_c + alpha x r - omega^2 r",
          "[ghost_extension]") {
  Case c = box_case();
  const double p0 = 2.0, rho0 = c.fluid.rho0;
  // The table law's velocity and omega rise linearly through t = 0: at t = 0.25,
  // v = (0.45, -0.15), a_c = (0.2, -0.2), omega = 2.25 and alpha = 1.
  MotionLaw law;
  law.law = MotionLawKind::table;
  law.table = {{-1.0, 0.2, 0.1, 1.0}, {1.0, 0.6, -0.3, 3.0}};
  const double t = 0.25;
  const Vec a_c = (Vec(0.6, -0.3) - Vec(0.2, 0.1)) / 2.0;
  const double alpha = (3.0 - 1.0) / 2.0;
  const Vec v0 = Vec(0.2, 0.1) + 1.0 * a_c;
  const double omega0 = 1.0 + 1.0 * alpha;
  const Vec v = v0 + t * a_c;
  const double omega = omega0 + t * alpha;
  const Vec displacement = v0 * t + 0.5 * a_c * t * t;
  const double turned = omega0 * t + 0.5 * alpha * t * t;
  const auto R = [&](const Vec& r) {
    return Vec(std::cos(turned) * r[0] - std::sin(turned) * r[1],
               std::sin(turned) * r[0] + std::cos(turned) * r[1]);
  };
  // The reference point sits 0.25 behind the plate and 0.35 along it, so that (r_s - c) . n
  // = 0.25 (the centripetal term) and (r_s - c) . t (the alpha term) changes along it.
  const double angle = 0.3;
  const Vec centre(1.0, 0.45), t0 = unit(angle), n0(-t0[1], t0[0]);
  const Vec reference = centre + 0.35 * t0 - 0.25 * n0;
  const std::vector<Solid> solids = {plate(centre, angle, columns(0.6), reference, law)};
  const Solid& s = solids[0];
  const Vec origin = reference + displacement, n = R(n0);
  const Vec centre_now = origin + R(centre - reference);
  const std::vector<Vec> x =
      lattice(c.domain, [&](const Vec& p) { return (p - centre_now).dot(n) > 0.0; });
  Simulation sim(c, fluid_at_rest(c, x, p0), solids);
  evaluate_at(sim, t);
  const GhostParticles& g = sim.ghosts();
  REQUIRE(g.size() == s.ghost_position.size());
  double x_error = 0.0, u_error = 0.0, a_error = 0.0, p_error = 0.0;
  double centripetal = 0.0, tangential_min = 1e9, tangential_max = -1e9;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const Vec r_g = R(s.ghost_position[k]), r_s = R(s.surface_point[k]);
    x_error = std::max(x_error, (at(g.position, k) - (origin + r_g)).norm());
    x_error = std::max(x_error, (at(g.normal, k) - n).norm());
    u_error = std::max(u_error, (at(g.u_B, k) - (v + turn(omega, r_g))).norm());
    const Vec a_B = a_c + turn(alpha, r_s) - omega * omega * r_s;
    a_error = std::max(a_error, std::abs(g.surface_acceleration[k] - a_B.dot(n)));
    const double d = (at(g.mirror, k) - at(g.position, k)).dot(n);
    const double expected = p0 + rho0 * a_B.dot(n) * d;
    p_error = std::max(p_error, std::abs(g.pressure[k] - expected) / p0);
    centripetal = std::max(centripetal, std::abs(omega * omega * r_s.dot(n)));
    tangential_min = std::min(tangential_min, turn(alpha, r_s).dot(n));
    tangential_max = std::max(tangential_max, turn(alpha, r_s).dot(n));
  }
  // Both rotational terms matter: omega^2 (r_s . n) = 1.27, and alpha (z x r_s) . n runs
  // over [-0.6, -0.1] along the plate, so its sign (the sense of rotation) shows too.
  CHECK(centripetal == Approx(omega * omega * 0.25));
  CHECK(tangential_max - tangential_min > 0.4);
  CHECK(sim.extension_counts().shepard == 0);
  CHECK(x_error < 1e-12);
  CHECK(u_error < 1e-12);
  CHECK(a_error < 1e-12);
  CHECK(p_error < 1e-10);
}
