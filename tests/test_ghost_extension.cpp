// The ghost-fluid extension of section II-A against its definitions: MLS and Shepard at the
// mirror nodes, the continuity velocity u_g^C and each viscous extension u_g^V.
#include "ghost_plates.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace dsph;
using namespace dsph::ghost_test;

TEST_CASE("MLS at the mirror nodes reproduces linear p and u exactly", "[ghost_extension]") {
  const Case c = box_case();
  // The floor y = 0 under the middle of the box: every mirror node has fluid all round
  // above it, and at rest without gravity p_g = p* (eq. 4 with dp/dn = 0).
  const std::vector<Solid> floor = {plate(Vec(1.0, 0.0), 0.0, columns(1.2), Vec(1.0, 0.0))};
  const auto p_exact = [](const Vec& x) { return 2.0 + 0.7 * x[0] - 1.3 * x[1]; };
  const auto u_exact = [](const Vec& x) {
    return Vec(0.4 + 0.5 * x[0] - 0.8 * x[1], -0.3 + 0.9 * x[0] + 0.6 * x[1]);
  };
  for (const double amplitude : {0.0, 0.25}) {
    INFO("fluid perturbed by " << amplitude << " dx");
    std::vector<Vec> x = whole_box(c.domain);
    if (amplitude > 0.0)
      x = perturbed(x, amplitude, 11);
    Simulation sim(c, fluid_at(c, x, p_exact, u_exact), floor);
    std::vector<double> dydt;
    sim.derivative(dydt);
    CHECK(sim.extension_counts().shepard == 0);
    CHECK(sim.extension_counts().empty == 0);
    const GhostParticles& g = sim.ghosts();
    REQUIRE(g.size() == 12 * layers);
    double p_error = 0.0, u_error = 0.0;
    for (std::size_t k = 0; k < g.size(); ++k) {
      const Vec mirror = at(g.mirror, k);
      const Vec u_star = u_exact(mirror);
      p_error = std::max(p_error, std::abs(g.pressure[k] - p_exact(mirror)) / p_exact(mirror));
      // u_g^C with u_B = 0 and n = (0, 1): the tangential component kept, the normal reversed.
      u_error = std::max(u_error, std::abs(g.u_C[0][k] - u_star[0]));
      u_error = std::max(u_error, std::abs(g.u_C[1][k] + u_star[1]));
    }
    CHECK(p_error < 1e-10);
    CHECK(u_error < 1e-10);
  }
}

namespace {

// The floor under the middle of the box, seen by one row of fluid at y ~ dx/2 only, and a
// lid at y = 1 sliding at u_B = (0.25, -0.1), whose mirror nodes (y <= 0.65) lie beyond the
// support of the row: no fluid at all.
std::vector<Solid> floor_and_lid() {
  MotionLaw drift;
  drift.law = MotionLawKind::table;
  drift.table = {{0.0, 0.25, -0.1, 0.0}}; // u_B = (0.25, -0.1) for all t
  return {plate(Vec(1.0, 0.0), 0.0, columns(1.2), Vec(1.0, 0.0)),
          plate(Vec(1.0, 1.0), M_PI, columns(0.4), Vec(1.0, 1.0), drift)};
}
constexpr std::size_t floor_ghosts = 12 * layers, lid_ghosts = 4 * layers;

// One row of fluid along y = dx/2, each particle moved up or down by `wiggle`.
std::vector<Vec> fluid_row(const Domain& d, double wiggle) {
  std::vector<Vec> row = lattice(d, [](const Vec& x) { return x[1] < dx; });
  for (std::size_t j = 0; j < row.size(); ++j)
    row[j][1] += j % 2 == 0 ? wiggle : -wiggle;
  return row;
}

} // namespace

TEST_CASE("Shepard takes over where MLS is ill-conditioned, and an empty support gives p_b, u_B",
          "[ghost_extension]") {
  Case c = box_case();
  c.fluid.p_background = 1.5;
  const WendlandC2 kernel(c.h());
  // The floor's mirror nodes (y <= 3.5 dx) see only the row, nearly collinear (1e-3 dx off
  // a line): the MLS moment matrix has rcond ~ 1e-7, far below the 1e-3 accepted.
  const std::vector<Vec> row = fluid_row(c.domain, 1e-3 * dx);
  const std::vector<Solid> solids = floor_and_lid();
  // p and u constant, then bent along the row, so that the kernel-weighted mean differs
  // from the value at the mirror node's abscissa.
  for (const double bend : {0.0, 1.0}) {
    INFO("p and u bent along the row by " << bend);
    const auto p_of = [&](const Vec& x) { return 3.0 + 2.0 * bend * (x[0] - 1.0) * (x[0] - 1.0); };
    const auto u_of = [&](const Vec& x) {
      return Vec(Vec(0.3, -0.2) + bend * (x[0] - 1.0) * (x[0] - 1.0) * Vec(0.5, -0.4));
    };
    const FluidParticles fluid = fluid_at(c, row, p_of, u_of);
    Simulation sim(c, fluid, solids);
    std::vector<double> dydt;
    sim.derivative(dydt);
    const GhostParticles& g = sim.ghosts();
    REQUIRE(g.size() == floor_ghosts + lid_ghosts);
    CHECK(sim.extension_counts().shepard == static_cast<std::int64_t>(floor_ghosts));
    CHECK(sim.extension_counts().empty == static_cast<std::int64_t>(lid_ghosts));
    double p_error = 0.0, u_error = 0.0, off_pointwise = 0.0;
    for (std::size_t k = 0; k < floor_ghosts; ++k) {
      // The Shepard value sum W V f / sum W V, from the fluid's own p and u.
      const Vec mirror = at(g.mirror, k);
      double sum = 0.0, p_sum = 0.0;
      Vec u_sum = Vec::Zero();
      for (std::size_t j = 0; j < fluid.size(); ++j) {
        const Vec xj(fluid.r[0][j], fluid.r[1][j]);
        const double w = kernel.value((mirror - xj).norm()) * fluid.mass[j] / fluid.rho[j];
        sum += w;
        p_sum += w * p_of(xj);
        u_sum += w * u_of(xj);
      }
      REQUIRE(sum > 0.0);
      const double p_star = bend == 0.0 ? 3.0 : p_sum / sum;
      const Vec u_star = bend == 0.0 ? Vec(0.3, -0.2) : Vec(u_sum / sum);
      off_pointwise = std::max(off_pointwise, std::abs(p_star - p_of(mirror)));
      p_error = std::max(p_error, std::abs(g.pressure[k] - p_star) / p_star);
      u_error = std::max(u_error, std::abs(g.u_C[0][k] - u_star[0])); // at rest, n = (0, 1)
      u_error = std::max(u_error, std::abs(g.u_C[1][k] + u_star[1]));
    }
    if (bend > 0.0)
      CHECK(off_pointwise > 1e-2); // the Shepard mean is not the pointwise value
    CHECK(p_error < 1e-12);
    CHECK(u_error < 1e-12);
    for (std::size_t k = floor_ghosts; k < g.size(); ++k) {
      CHECK(g.pressure[k] == c.fluid.p_background); // no gravity, no acceleration: p_g = p*
      CHECK(g.density[k] == c.fluid.rho0);
      CHECK(at(g.u_B, k) == Vec(0.25, -0.1));
      CHECK(at(g.u_C, k) == at(g.u_B, k));
      CHECK(at(g.u_V, k) == at(g.u_B, k));
    }
    // The counts add up over the stages evaluated.
    sim.derivative(dydt);
    CHECK(sim.extension_counts().shepard == static_cast<std::int64_t>(2 * floor_ghosts));
    CHECK(sim.extension_counts().empty == static_cast<std::int64_t>(2 * lid_ghosts));
  }
}

// With the row exactly collinear the moment matrix is exactly singular, but Eigen's LDLT
// solves with the pseudo-inverse of D, so rcond() is that of the nonzero pivots
// (0.19-0.46 here): without the pivot test 15 of the 48 nodes were taken as MLS.
TEST_CASE("An exactly singular MLS matrix falls back to Shepard", "[ghost_extension]") {
  Case c = box_case();
  const std::vector<Solid> solids = floor_and_lid();
  Simulation sim(c,
                 fluid_at(
                     c, fluid_row(c.domain, 0.0), [](const Vec&) { return 3.0; },
                     [](const Vec&) { return Vec(0.3, -0.2); }),
                 solids);
  std::vector<double> dydt;
  sim.derivative(dydt);
  CHECK(sim.extension_counts().shepard == static_cast<std::int64_t>(floor_ghosts));
}

TEST_CASE("u_g^C and each u_g^V follow their definitions", "[ghost_extension]") {
  SECTION("pointwise, for a normal off the axes") {
    const Vec n(0.6, 0.8), u_star(1.3, -0.7), u_B(0.4, 0.9);
    // u* - u_B = (0.9, -1.6): normal part -0.74 n = (-0.444, -0.592), tangential part
    // (1.344, -1.008).
    const Vec uC = continuity_ghost_velocity(u_star, u_B, n);
    CHECK(uC[0] == Approx(0.4 + 1.344 + 0.444).margin(1e-14)); // tangential kept,
    CHECK(uC[1] == Approx(0.9 - 1.008 + 0.592).margin(1e-14)); // normal reversed
    const Vec u0m = viscous_ghost_velocity(ViscousExtension::u0m, u_star, u_B, n);
    CHECK(u0m[0] == 0.4);
    CHECK(u0m[1] == 0.9);
    const Vec mirror = viscous_ghost_velocity(ViscousExtension::noslip_mirror, u_star, u_B, n);
    CHECK(mirror[0] == Approx(0.4 - 0.444 - 1.344).margin(1e-14)); // normal kept,
    CHECK(mirror[1] == Approx(0.9 - 0.592 + 1.008).margin(1e-14)); // tangential reversed
    const Vec kept = viscous_ghost_velocity(ViscousExtension::normal_kept, u_star, u_B, n);
    CHECK(kept[0] == Approx(0.4 - 0.444).margin(1e-14)); // normal kept, tangential u_B's
    CHECK(kept[1] == Approx(0.9 - 0.592).margin(1e-14));
  }

  SECTION("through a whole extension, for every entry of the table") {
    std::vector<std::string> names;
    for (const ViscousExtensionName& e : viscous_extensions())
      names.push_back(e.name);
    CHECK(names == std::vector<std::string>{"u0m", "noslip_mirror", "normal_kept"});
    // A tilted plate turning and sliding at t = 0 (u_B differs from ghost to ghost), with
    // linear u on its fluid side: u* is the exact u at each mirror node.
    MotionLaw law;
    law.law = MotionLawKind::table;
    law.table = {{-1.0, 0.1, 0.3, 0.5}, {1.0, 0.5, -0.1, 1.5}};
    const double angle = 0.5;
    const Vec centre(1.0, 0.45), t = unit(angle), n(-t[1], t[0]);
    const Vec reference = centre - 0.3 * n;
    const std::vector<Solid> solids = {plate(centre, angle, columns(0.6), reference, law)};
    const auto u_exact = [](const Vec& x) {
      return Vec(0.4 + 0.5 * x[0] - 0.8 * x[1], -0.3 + 0.9 * x[0] + 0.6 * x[1]);
    };
    for (const ViscousExtensionName& e : viscous_extensions()) {
      INFO("viscous_extension = " << e.name);
      Case c = box_case();
      c.scheme.viscous_extension = e.value;
      const std::vector<Vec> x =
          lattice(c.domain, [&](const Vec& p) { return (p - centre).dot(n) > 0.0; });
      Simulation sim(c,
                     fluid_at(
                         c, x, [](const Vec&) { return 2.0; }, u_exact),
                     solids);
      std::vector<double> dydt;
      sim.derivative(dydt);
      CHECK(sim.extension_counts().shepard == 0);
      const GhostParticles& g = sim.ghosts();
      double uC_error = 0.0, uV_error = 0.0, u_B_spread = 0.0;
      for (std::size_t k = 0; k < g.size(); ++k) {
        const Vec u_B = at(g.u_B, k);
        const Vec relative = u_exact(at(g.mirror, k)) - u_B;
        const double un = relative.dot(n), ut = relative.dot(t);
        const Vec uC = u_B + ut * t - un * n;
        Vec uV = u_B;
        if (std::string(e.name) == "noslip_mirror")
          uV = u_B + un * n - ut * t;
        else if (std::string(e.name) == "normal_kept")
          uV = u_B + un * n;
        uC_error = std::max(uC_error, (at(g.u_C, k) - uC).norm());
        uV_error = std::max(uV_error, (at(g.u_V, k) - uV).norm());
        u_B_spread = std::max(u_B_spread, (u_B - at(g.u_B, 0)).norm());
      }
      CHECK(u_B_spread > 0.1);
      CHECK(uC_error < 1e-10);
      CHECK(uV_error < 1e-10);
    }
  }
}
