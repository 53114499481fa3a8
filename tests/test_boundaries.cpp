// Solid boundaries against analytic solutions: the hydrostatic tank (wall pressure
// by the Neumann condition), Poiseuille flow between plates (no-slip by the ghost
// velocities), and Galilean invariance of a moving body.
#include "boundary_scene.hpp"
#include "fluid/initial_conditions.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

using namespace dsph;
using namespace dsph::boundary_test;

namespace {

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

constexpr double poiseuille_L = 1e-3, poiseuille_nu = 1e-6, poiseuille_F = 1e-4;
constexpr double poiseuille_u_max =
    poiseuille_F * poiseuille_L * poiseuille_L / (8 * poiseuille_nu);

} // namespace

TEST_CASE("Hydrostatic tank: p = rho g (H - y) within 2 % and no spurious flow") {
  Case c; // docs/references.md: g = 1, H = 1, c0 = 10 sqrt(g H)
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

namespace {

const char* viscous_extension_name(ViscousExtension e) {
  for (const ViscousExtensionName& n : viscous_extensions())
    if (n.value == e)
      return n.name;
  return "?";
}

// Morris et al. 1997 (docs/references.md): Re = 0.0125 between plates L apart,
// driven by F along x, periodic along x over 24 dx.
Case poiseuille_case(double h_over_dx, ViscousExtension extension,
                     ViscousOperator op = Case::Scheme{}.viscous_operator) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {24 * poiseuille_L / 40, poiseuille_L}, {true, false}};
  c.resolution.dx = poiseuille_L / 40;
  c.resolution.h_over_dx = h_over_dx;
  c.fluid.rho0 = 1000.0;
  c.fluid.nu = poiseuille_nu;
  c.fluid.c0 = 10 * poiseuille_u_max;
  c.reference.U = poiseuille_u_max;
  c.reference.L = poiseuille_L;
  c.fluid.gravity = Vec(poiseuille_F, 0.0);
  c.time.end = 1.0;
  c.scheme.viscous_extension = extension;
  c.scheme.viscous_operator = op;
  return c;
}

// max |u - u_series| over the fluid, relative to u_max.
double poiseuille_error(const Simulation& sim) {
  const StateView<const double> y = sim.state();
  double worst = 0.0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i)
    worst = std::max(worst, std::abs(y.u[0][i] - poiseuille(y.r[1][i], sim.time(), poiseuille_F,
                                                            poiseuille_L, poiseuille_nu)));
  return worst / poiseuille_u_max;
}

// The wall shear stress of the series solution, rho0 nu du/dy at y = 0: rho0 F L / 2 once
// steady.
double poiseuille_wall_shear(double rho0, double t) {
  const double F = poiseuille_F, L = poiseuille_L;
  double tau = F * L / 2.0;
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    tau -= 4.0 * F * L / (M_PI * M_PI * k * k) *
           std::exp(-k * k * M_PI * M_PI * poiseuille_nu * t / (L * L));
  }
  return rho0 * tau;
}

// The largest relative error of the wall shear stress of the walls' ghosts
// (ghost_traction.hpp) at 16 points of each wall, each standing for a 16th of it,
// against the series' at the current time.
double surface_shear_error(Simulation& sim) {
  sim.output_fields();
  const double L = poiseuille_L, length = sim.case_data().domain.length(0);
  const double expected = poiseuille_wall_shear(sim.case_data().fluid.rho0, sim.time());
  std::vector<SurfaceStation> stations;
  for (const double wall : {0.0, L})
    for (int k = 0; k < 16; ++k) {
      SurfaceStation st;
      st.x = Vec((k + 0.5) * length / 16, wall);
      st.normal = Vec(0.0, wall == 0.0 ? 1.0 : -1.0);
      stations.push_back(st);
    }
  const std::size_t walls = sim.solids().size() - 1;
  const std::vector<SurfaceStress> stress =
      sim.surface_stress(walls, stations, std::vector<double>(stations.size(), length / 16));
  double worst = 0.0;
  for (std::size_t k = 0; k < stations.size(); ++k)
    // The traction on each wall points along +x, the flow's direction; t = n turned +90°
    // is -x on the floor and +x on the roof.
    worst = std::max(worst, std::abs(-stations[k].normal[1] * stress[k].shear / expected - 1.0));
  return worst;
}

} // namespace

// Measured: 0.26 %, 1.0 % and 1.1 % of u_max at t = 0.1, 0.5, 1. With h/dx = 2 the
// steady profile is 4.3 % low (lattice error of the viscous operator); with u0m ghosts
// (u_g^V = u_B) 10.7 %, with normal_kept 9.3 % at h/dx = 3.
TEST_CASE("Poiseuille flow between plates: the series solution within 2 % of u_max") {
  Simulation sim = make_simulation(poiseuille_case(3.0, ViscousExtension::noslip_mirror));
  for (const double t : {0.1, 0.5, 1.0}) {
    run_to(sim, t);
    const double error = poiseuille_error(sim);
    WARN("Poiseuille at t = " << sim.time() << ": max |u - u_series| / u_max = " << error);
    CHECK(error < 0.02);
  }
  CHECK(sim.max_relative_identity_residual() < 1e-10);

  // The wall shear stress of the walls' ghosts at points of both walls
  // (ghost_traction.hpp), against the series' rho0 F L / 2 once steady.
  const double worst = surface_shear_error(sim);
  WARN("Poiseuille at t = " << sim.time() << ": wall shear within " << 100 * worst
                            << " % of rho0 F L / 2 at 32 points of the walls");
  CHECK(worst < 0.02);
}

// The paper's settings (h/dx = 2) with each viscous extension. The walls hold the
// driving force: the viscous force of the ghosts on the fluid (eq. 12) per unit wall
// length is the wall shear of the series solution, rho0 F L / 2 within 0.6 % at t = 0.5
// (5 diffusion times L^2 / (pi^2 nu)), whatever the profile's error: a force sum of
// eq. (12) that is not the momentum the ghosts give the fluid (a missing mu, a lost
// term) moves it. A wrong u_g^V moves the profile instead, which the second check
// guards. The profile's own error at h/dx = 2 is
// the lattice error of the viscous operator plus that of the extension; measured at
// t = 0.5 (max over the fluid, of u_max): u0m 10.2 %, noslip_mirror 4.1 %,
// normal_kept 10.2 %. The limits are these plus 1 % of u_max, so that the figures behind
// the paper's settings are guarded. The wall shear stress of the ghosts at 32 points
// of the walls (ghost_traction.hpp, the Cf of body outputs) is within 0.39 % of the
// series' with u0m and normal_kept, 0.13 % with noslip_mirror; at h/dx = 3 (the test
// above) 0.001 %. Limit: the 2 %. (The fluid's own velocity gradient at the
// wall, fitted over the kernel support, read it within 1.5 %, 3.8 % and 0.12 %.) With
// Morris's operator (viscous_operator.hpp), whose lattice error is 0.08 % at h/dx = 2, and
// noslip_mirror: the profile within 0.22 % of u_max, the ghosts' wall shear within
// 0.007 % (with u0m 7.5 % and 0.27 %); its limits are the same measured + 1 % and 2 %.
TEST_CASE(
    "Poiseuille at h/dx = 2: the wall shear of the series, and the profile error, each extension") {
  const double t = 0.5;
  struct Limits {
    ViscousExtension extension;
    double profile, surface_shear;
    ViscousOperator op = ViscousOperator::monaghan;
  };
  const std::vector<Limits> limits = {
      {ViscousExtension::u0m, 0.112, 0.02},
      {ViscousExtension::noslip_mirror, 0.052, 0.02},
      {ViscousExtension::normal_kept, 0.112, 0.02},
      {ViscousExtension::noslip_mirror, 0.0122, 0.02, ViscousOperator::morris}};
  REQUIRE(limits.size() == viscous_extensions().size() + 1);
  for (const auto& [extension, limit, shear_limit, op] : limits) {
    INFO("viscous extension " << viscous_extension_name(extension) << ", viscous operator "
                              << viscous_operator_name(op));
    const Case c = poiseuille_case(2.0, extension, op);
    Simulation sim = make_simulation(c);
    run_to(sim, t);
    std::vector<double> dydt;
    const StagePowers p = sim.derivative(dydt);
    REQUIRE(p.force.size() == 1); // the walls
    const double wall_length = 2.0 * c.domain.length(0);
    const double shear = -p.force[0].viscous[0] / wall_length;
    const double expected = poiseuille_wall_shear(c.fluid.rho0, sim.time());
    const double error = poiseuille_error(sim);
    const double surface_error = surface_shear_error(sim);
    WARN(viscous_extension_name(extension)
         << ", " << viscous_operator_name(op) << " at h/dx = 2, t = " << sim.time()
         << ": wall shear " << shear / expected
         << " of the series', max |u - u_series| / u_max = " << error
         << ", the ghosts' wall shear at 32 points within " << 100 * surface_error << " %");
    CHECK(shear == Approx(expected).epsilon(0.01));
    CHECK(std::abs(p.force[0].pressure[0]) < 1e-6 * std::abs(p.force[0].viscous[0]));
    CHECK(error < limit);
    CHECK(surface_error < shear_limit);
  }
}

// Seen from a frame moving at constant V, the body's motion is its own minus V and the
// fluid starts at -V; every particle must then be the same up to x - V t and u - V. The
// body accelerates and turns (omega and alpha not zero), so the ghosts' rigid velocity
// u_B, their extended velocities and the pressure's a_B all enter. A ghost velocity
// taken about the wrong point (the world origin instead of the body's reference point)
// breaks the invariance; without ghosts both fluids would stay uniform, hence the check
// that the body has stirred the fluid.
TEST_CASE("Galilean invariance: an accelerating, turning body, seen from a moving frame") {
  const double V = 0.5;
  Case c;
  c.domain = Domain{{0.0, 0.0}, {3.0, 2.0}, {true, true}};
  c.resolution.dx = 0.05;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  c.fluid.p_background = 1.0;
  Case::Body body;
  body.shape.name = "ellipse";
  body.shape.shape = "ellipse";
  body.shape.center = Vec(1.2, 1.0);
  body.shape.semi_axes = Vec(0.35, 0.15);
  body.shape.angle_deg = 15.0;
  body.motion.law = MotionLawKind::table;
  Case moving = c, seen = c;
  body.motion.table = {{0.0, 0.0, 0.0, 0.0}, {0.4, 0.8, 0.3, 2.5}};
  moving.bodies = {body};
  body.motion.table = {{0.0, -V, 0.0, 0.0}, {0.4, 0.8 - V, 0.3, 2.5}};
  seen.bodies = {body};
  seen.initial.velocity = Vec(-V, 0.0);
  Simulation a = make_simulation(moving);
  Simulation b = make_simulation(seen);
  for (int s = 0; s < 40; ++s) {
    a.step();
    b.step();
  }
  // Both started from the same lattice but are reordered by cell each step: compare
  // copies sorted by position instead.
  const double t = a.time();
  REQUIRE(b.time() == t);
  auto fields = [&](const Simulation& sim, double shift, double du) {
    const StateView<const double> y = sim.state();
    std::vector<std::array<double, 5>> rows;
    for (std::size_t i = 0; i < sim.fluid_count(); ++i)
      rows.push_back({y.r[0][i] - shift, y.r[1][i], y.u[0][i] - du, y.u[1][i], y.rho[i]});
    std::sort(rows.begin(), rows.end(), [](const auto& l, const auto& r) {
      const double lx = std::round(l[0] * 1e6), rx = std::round(r[0] * 1e6);
      return lx != rx ? lx < rx : l[1] < r[1];
    });
    return rows;
  };
  const auto ra = fields(a, 0.0, 0.0);
  const auto rb = fields(b, -V * t, -V);
  REQUIRE(ra.size() == rb.size());
  std::array<double, 5> worst{}, scale{};
  double stirred = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    stirred = std::max(stirred, std::hypot(ra[i][2], ra[i][3]));
    for (int k = 0; k < 5; ++k) {
      worst[k] = std::max(worst[k], std::abs(ra[i][k] - rb[i][k]));
      scale[k] = std::max(scale[k], std::abs(ra[i][k]));
    }
  }
  const double body_speed = rigid_state(moving.bodies[0].motion, t).velocity.norm();
  WARN("Galilean check at t = " << t << ": max difference x " << worst[0] << ", y " << worst[1]
                                << ", ux " << worst[2] << ", uy " << worst[3] << ", rho "
                                << worst[4] << "; fluid stirred to " << stirred / body_speed
                                << " of the body's speed");
  CHECK(stirred > 0.3 * body_speed);
  for (int k = 0; k < 5; ++k) {
    INFO("component " << k << " (x, y, ux, uy, rho)");
    CHECK(worst[k] < 1e-9 * scale[k]);
  }
}
