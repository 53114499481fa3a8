// Solid boundaries against analytic solutions: the hydrostatic tank (wall pressure
// by the Neumann condition), Poiseuille flow between plates (no-slip by the ghost
// velocities), and Galilean invariance of a moving body.
#include "geometry/case_scene.hpp"
#include "initial_conditions.hpp"
#include "simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;

namespace {

Simulation make_simulation(const Case& c) {
  const geometry::Scene scene = geometry::build_scene(c);
  return Simulation(c, initial_particles(c, scene.fluid), geometry::make_solids(c, scene));
}

void run_to(Simulation& sim, double t) {
  while (sim.time() < t - 0.5 * sim.time_step().dt)
    sim.step();
}

// u(y, t) between plates at y = 0 and L driven by F from rest (Morris et al. 1997).
double poiseuille(double y, double t, double F, double L, double nu) {
  double u = F / (2.0 * nu) * y * (L - y);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4.0 * F * L * L / (nu * M_PI * M_PI * M_PI * k * k * k) * std::sin(k * M_PI * y / L) *
         std::exp(-k * k * M_PI * M_PI * nu * t / (L * L));
  }
  return u;
}

} // namespace

TEST_CASE("Hydrostatic tank: p = rho g (H - y) within 2 % and no spurious flow") {
  Case c; // reference/validation.md: g = 1, H = 1, c0 = 10 sqrt(g H)
  c.domain = Domain{{0.0, 0.0}, {2.0, 1.0}, {false, false}};
  c.resolution.dx = 1.0 / 40;
  c.fluid.c0 = 10.0;
  c.fluid.nu = 0.01;
  c.fluid.gravity = Vec(0.0, -1.0);
  c.time.end = 3.0;
  c.initial.flow = InitialFlow::hydrostatic;
  Simulation sim = make_simulation(c);
  run_to(sim, 3.0);
  const StateView<const double> y = sim.state();
  double worst_p = 0.0, worst_u = 0.0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    const double xi = y.r[0][i], yi = y.r[1][i];
    worst_u = std::max(worst_u, std::hypot(y.u[0][i], y.u[1][i]));
    const bool near_corner = std::min(xi, 2.0 - xi) < 0.15 && std::min(yi, 1.0 - yi) < 0.15;
    if (near_corner)
      continue;
    const double p = sim.scheme().eos.pressure(y.rho[i]);
    worst_p = std::max(worst_p, std::abs(p - (1.0 - yi)));
  }
  const StagePowers& powers = sim.last_stage_powers();
  WARN("hydrostatic at t = 3: max |p - rho g (H - y)| / (rho g H) = "
       << worst_p << ", max |u| / sqrt(gH) = " << worst_u << "; flat walls: Ps_C = "
       << powers.boundary.Ps_C << " against Ps_P = " << powers.boundary.Ps_P);
  CHECK(worst_p < 0.02);
  CHECK(worst_u < 0.01);
  CHECK(sim.max_relative_identity_residual() < 1e-10);
  CHECK(sim.extension_counts().empty == 0);
}

// Measured: 0.26 %, 1.0 % and 1.1 % of u_max at t = 0.1, 0.5, 1. With h/dx = 2 the
// steady profile is 4.3 % low (lattice error of the viscous operator); with u0m ghosts
// (u_g^V = u_B) 10.7 %, with normal_kept 9.3 % at h/dx = 3.
TEST_CASE("Poiseuille flow between plates: the series solution within 2 % of u_max") {
  const double L = 1e-3, nu = 1e-6, F = 1e-4, u_max = F * L * L / (8 * nu);
  Case c; // Morris et al. 1997: Re = 0.0125
  c.domain = Domain{{0.0, 0.0}, {24 * L / 40, L}, {true, false}};
  c.resolution.dx = L / 40;
  c.resolution.h_over_dx = 3.0;
  c.fluid.rho0 = 1000.0;
  c.fluid.nu = nu;
  c.fluid.c0 = 10 * u_max;
  c.reference.U = u_max;
  c.reference.L = L;
  c.fluid.gravity = Vec(F, 0.0);
  c.time.end = 1.0;
  c.scheme.viscous_extension = ViscousExtension::noslip_mirror; // as cases/poiseuille.toml
  Simulation sim = make_simulation(c);
  for (const double t : {0.1, 0.5, 1.0}) {
    run_to(sim, t);
    const StateView<const double> y = sim.state();
    double worst = 0.0;
    for (std::size_t i = 0; i < sim.fluid_count(); ++i)
      worst = std::max(worst, std::abs(y.u[0][i] - poiseuille(y.r[1][i], sim.time(), F, L, nu)));
    WARN("Poiseuille at t = " << sim.time() << ": max |u - u_series| / u_max = " << worst / u_max);
    CHECK(worst < 0.02 * u_max);
  }
  CHECK(sim.max_relative_identity_residual() < 1e-10);
}

TEST_CASE("Galilean invariance: a moving body in still fluid equals a fixed body in a stream") {
  const double U = 0.5;
  Case c;
  c.domain = Domain{{0.0, 0.0}, {3.0, 2.0}, {true, true}};
  c.resolution.dx = 0.05;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  Case::Body body;
  body.shape.name = "disc";
  body.shape.shape = "circle";
  body.shape.center = Vec(1.0, 1.0);
  body.shape.radius = 0.3;
  Case moving = c, fixed = c;
  body.motion.law = MotionLawKind::table;
  body.motion.table = {{0.0, U, 0.0, 0.0}, {1.0, U, 0.0, 0.0}};
  moving.bodies = {body};
  body.motion = MotionLaw{};
  fixed.bodies = {body};
  fixed.initial.velocity = Vec(-U, 0.0);
  Simulation a = make_simulation(moving);
  Simulation b = make_simulation(fixed);
  for (int s = 0; s < 20; ++s) {
    a.step();
    b.step();
  }
  // Match particles by their initial order: both started from the same lattice and
  // are reordered by cell each step, so compare sorted copies of the fields instead.
  const double t = a.time();
  auto fields = [&](const Simulation& sim, double shift, double du) {
    const StateView<const double> y = sim.state();
    std::vector<std::array<double, 5>> rows;
    for (std::size_t i = 0; i < sim.fluid_count(); ++i)
      rows.push_back({std::round((y.r[0][i] - shift) * 1e6) / 1e6, y.r[1][i], y.u[0][i] - du,
                      y.u[1][i], y.rho[i]});
    std::sort(rows.begin(), rows.end());
    return rows;
  };
  const auto ra = fields(a, U * t, U);
  const auto rb = fields(b, 0.0, 0.0);
  REQUIRE(ra.size() == rb.size());
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i)
    for (int k = 1; k < 5; ++k) {
      worst = std::max(worst, std::abs(ra[i][k] - rb[i][k]));
      scale = std::max(scale, std::abs(rb[i][k]));
    }
  WARN("Galilean check after 20 steps: max difference " << worst / scale << " relative");
  CHECK(worst < 1e-9 * scale);
}
