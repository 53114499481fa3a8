// Boundary physics that the ledger's identities cannot see: forces summed over the
// fluid-ghost pairs (eq. 12) against independent numbers: buoyancy of a body at rest and
// the added mass of one accelerated from rest (which needs the ghosts' u_B).
#include "boundary_scene.hpp"
#include "fluid/initial_conditions.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace dsph;
using namespace dsph::boundary_test;

namespace {

Case::Body circle(const std::string& name, const Vec& centre, double radius) {
  Case::Body b;
  b.shape.name = name;
  b.shape.shape = "circle";
  b.shape.center = centre;
  b.shape.radius = radius;
  return b;
}

} // namespace

// Archimedes: the fluid at rest pushes a submerged body up with rho0 g A. Once settled
// the fluid is in equilibrium, which fixes the force the body gives it: without the
// Neumann term of eq. (3)-(4) (p_g = p*) the figures below come out the same to six
// digits, so this checks the force sum of eq. (12) and the scene, and the hydrostatic
// tank test guards the Neumann term (5.3 % off without it). Measured, once the start's transient
// has settled (mean over t in [1, 2]), with the lattice cut at the surface: +3.71 % at dx = 1/20
// (R = 4 dx), +3.81 % at 1/40 (+3.87 % and +3.95 % with corner_continuity = mirror: at
// R = 4 dx every ghost of the disc is split between two faces). The scene with a dx/2 gap round the
// body gave +11.4 %, +6.6 % and +4.3 % at 1/80: its convergence was the gap closing. The 4 % left
// does not fall with dx, so the force is not yet within 1 % (issue 15). The limits are the measured
// errors plus 0.5 % of rho0 g A; the gap's scene fails both. The surface pressure read at the
// body's nodes (surface_stress.hpp) at t = 2 is within 1.09 % (dx = 1/20) and 0.31 % (1/40) of rho0
// g H of rho0 g (H - y) at every node (1.49 % and 1.00 % with corner_continuity = mirror; relative
// to the local rho0 g (H - y) that was about 5 % and 3 % at the top of the disc, because the
// fluid's own pressure sat below the hydrostatic one by 0.0140 and 0.0093 rho0 g H all through the
// tank, what the tank test allows up to 2 %). The integral of the surface pressure round the
// outline is rho0 g A within 1.01 % and 0.40 % (0.66 % and 0.81 % with mirror): closer than eq.
// (12). Its limit, as eq. (12)'s, is the larger measured error plus 0.5 % of rho0 g A.
TEST_CASE("Buoyancy: a body at rest in the hydrostatic tank is pushed up by rho0 g A") {
  const double g = 1.0, R = 0.2, H = 1.0;
  const double buoyancy = 1.0 * g * M_PI * R * R;
  struct Settled {
    double lift = 0;          // eq. (12), mean over t in [1, 2]
    double surface_error = 0; // max over the nodes of |p - rho0 g (H - y)| / (rho0 g H)
    double surface_lift = 0;  // the surface pressure's integral round the outline
  };
  auto settle = [&](double dx) {
    Case c;
    c.domain = Domain{{0.0, 0.0}, {2.0, H}, {false, false}};
    c.resolution.dx = dx;
    c.fluid.c0 = 10.0;
    c.fluid.nu = 0.01;
    c.fluid.gravity = Vec(0.0, -g);
    c.initial.flow = InitialFlow::hydrostatic;
    c.bodies = {circle("disc", Vec(1.0, 0.5), R)};
    c.time.end = 2.0;
    Simulation sim = make_simulation(c);
    run_to(sim, 1.0);
    double lift = 0.0;
    long samples = 0;
    sim.set_stage_observer([&](double, const StagePowers& p) {
      // The force of the fluid on the body is minus that of the body on the fluid.
      lift -= p.force[0].pressure[1] + p.force[0].viscous[1];
      ++samples;
    });
    run_to(sim, 2.0);
    CHECK(sim.extension_counts().empty == 0);
    Settled s;
    s.lift = lift / static_cast<double>(samples);
    sim.output_fields();
    const Simulation::BodySurface surface = sim.body_surface(0);
    for (std::size_t k = 0; k < surface.node.size(); ++k) {
      const double expected = c.fluid.rho0 * g * (H - surface.node[k][1]);
      s.surface_error = std::max(s.surface_error, std::abs(surface.stress[k].pressure - expected) /
                                                      (c.fluid.rho0 * g * H));
    }
    s.surface_lift =
        surface_force(surface.normal, node_lengths(surface.node), surface.stress, 0.0).pressure[1];
    return s;
  };
  const Settled coarse = settle(1.0 / 20), fine = settle(1.0 / 40);
  const double coarse_lift = coarse.lift / buoyancy - 1.0, fine_lift = fine.lift / buoyancy - 1.0;
  WARN("buoyancy of a disc R = 0.2, mean over t in [1, 2]: "
       << 100 * coarse_lift << " % off rho0 g A at dx = 1/20, " << 100 * fine_lift
       << " % at 1/40; at t = 2 the surface pressure is within " << 100 * coarse.surface_error
       << " % and " << 100 * fine.surface_error << " % of rho0 g H at every node, and its "
       << "integral " << 100 * (coarse.surface_lift / buoyancy - 1.0) << " % and "
       << 100 * (fine.surface_lift / buoyancy - 1.0) << " % off rho0 g A");
  CHECK(std::abs(coarse_lift) < 0.044);
  CHECK(std::abs(fine_lift) < 0.045);
  for (const Settled& s : {coarse, fine}) {
    CHECK(s.surface_error < 0.02);
    CHECK(s.surface_lift == Approx(buoyancy).epsilon(0.015));
  }
}

// A circle accelerated from rest in fluid at rest: potential flow gives the pressure
// force -m_a a with the added mass m_a = rho0 pi R^2 unbounded. In a closed tank the
// fluid the body displaces must flow back past it, which raises m_a: for a circle at the
// centre of a circular tank of radius R_o, m_a = rho0 pi R^2 (R_o^2 + R^2)/(R_o^2 - R^2),
// 1.016-1.020 for R_o between the square tank's half side (10 R) and its equal-area
// radius (11.3 R); 1.018 is taken. The ramp law's acceleration rises and falls
// smoothly over t_ramp = 0.5 s, in which the body moves only 0.05 R, so the drag (~U^2) stays
// below 1 % of the inertial force; with nu = 0 there is no Stokes layer either. The
// acoustic time of the tank, L / c0 = 0.1 s, is a fifth of t_ramp. Measured: 1.008
// at D/dx = 10 (and 1.009 at 16 with t_ramp = 1 s).
TEST_CASE("Added mass: a circle accelerated from rest feels -rho0 pi R^2 a, tank included") {
  const double R = 0.1, t_ramp = 0.5, U = 0.1 * R / t_ramp;
  Case c;
  c.domain = Domain{{0.0, 0.0}, {2.0, 2.0}, {false, false}};
  c.resolution.dx = 2.0 * R / 10;
  c.fluid.c0 = 10.0;
  c.fluid.nu = 0.0;
  c.reference.U = 1.0;
  c.reference.L = 2.0 * R;
  Case::Body b = circle("disc", Vec(1.0, 1.0), R);
  b.motion.law = MotionLawKind::ramp;
  b.motion.velocity = Vec(U, 0.0);
  b.motion.t_ramp = t_ramp;
  c.bodies = {b};
  c.time.end = t_ramp;
  Simulation sim = make_simulation(c);
  const double added_mass = c.fluid.rho0 * M_PI * R * R * 1.018;
  // Least-squares fit F = -m a over the middle of the ramp (tau in [0.2, 0.8]), where the
  // acceleration is at least 35 % of its peak; a = a_B from the motion law.
  double fa = 0.0, aa = 0.0;
  sim.set_stage_observer([&](double t, const StagePowers& p) {
    const double tau = t / t_ramp;
    if (tau < 0.2 || tau > 0.8)
      return;
    const double a = rigid_state(b.motion, t).acceleration[0];
    const double F = -p.force[0].pressure[0]; // of the fluid on the body
    fa += F * a;
    aa += a * a;
  });
  run_to(sim, t_ramp);
  const double measured = -fa / aa;
  WARN("added mass of a circle at D/dx = 10 in a 20 R square tank: "
       << measured / (c.fluid.rho0 * M_PI * R * R) << " rho0 pi R^2 (expected 1.018)");
  CHECK(measured == Approx(added_mass).epsilon(0.03)); // issue 35: within 3 %
}
