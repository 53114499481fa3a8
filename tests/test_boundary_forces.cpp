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
// Neumann term of eq. (3)-(4) (p_g = p*) the figures come out the same to six digits, so
// this checks the force sum of eq. (12) and the scene (the hydrostatic tank test guards the
// Neumann term, 5.3 % off without it). The scheme's body is what its ghosts fill: with every
// cell whole (scheme.surface_cells = "whole", the paper's) the disc's 52 lattice points
// inside it fill 1.0345 A (its centre on a cell corner, R = 4 and 8 dx alike), and eq. (12)
// gave +3.71 % and +3.81 % over t in [1, 2] (+3.61 % and +3.34 % over [4, 8]), not falling
// with dx. With the cells split at the outline (the default, surface_cells.hpp), measured over
// t in [2, 4]: +0.28 % at dx = 1/20 (R = 4 dx), +0.41 % at 1/40 (+0.38 % and +0.55 % over
// [1, 2]: it settles slowly). The limit is issue 38's 0.5 %, what a neutrally buoyant body
// needs to stay put. The surface pressure read at the body's nodes (surface_stress.hpp) at
// t = 4 against rho0 g (y_probe - y) above the pressure at a probe beside the body at its
// centre's depth, the tank's pressure level being the fluid's (a closed tank full to its lid:
// mass over the space its particles fill, which drifts by up to 0.3 rho0 g H over 8 s at dx =
// 1/20): within 0.15 % and 0.20 % of rho0 g H at every node; its integral round the outline
// rho0 g A within 0.04 % and 0.32 %. The limits: 1 % for both.
TEST_CASE("Buoyancy: a body at rest in the hydrostatic tank is pushed up by rho0 g A") {
  const double g = 1.0, R = 0.2, H = 1.0;
  const double buoyancy = 1.0 * g * M_PI * R * R;
  struct Settled {
    double lift = 0;          // eq. (12), mean over t in [2, 4]
    double surface_error = 0; // max over the nodes of |p - p(probe) - rho0 g dy| / (rho0 g H)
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
    c.time.end = 4.0;
    Simulation sim = make_simulation(c);
    run_to(sim, 2.0);
    double lift = 0.0;
    long samples = 0;
    sim.set_stage_observer([&](double, const StagePowers& p) {
      // The force of the fluid on the body is minus that of the body on the fluid.
      lift -= p.force[0].pressure[1] + p.force[0].viscous[1];
      ++samples;
    });
    run_to(sim, 4.0);
    CHECK(sim.extension_counts().empty == 0);
    Settled s;
    s.lift = lift / static_cast<double>(samples);
    sim.output_fields();
    const Vec beside(0.4, 0.5);
    const double p_beside = sim.probe({beside})[0].p;
    const Simulation::BodySurface surface = sim.body_surface(0);
    for (std::size_t k = 0; k < surface.node.size(); ++k) {
      const double expected = p_beside + c.fluid.rho0 * g * (beside[1] - surface.node[k][1]);
      s.surface_error = std::max(s.surface_error, std::abs(surface.stress[k].pressure - expected) /
                                                      (c.fluid.rho0 * g * H));
    }
    s.surface_lift =
        surface_force(surface.normal, node_lengths(surface.node), surface.stress, 0.0).pressure[1];
    return s;
  };
  const Settled coarse = settle(1.0 / 20), fine = settle(1.0 / 40);
  const double coarse_lift = coarse.lift / buoyancy - 1.0, fine_lift = fine.lift / buoyancy - 1.0;
  WARN("buoyancy of a disc R = 0.2, mean over t in [2, 4]: "
       << 100 * coarse_lift << " % off rho0 g A at dx = 1/20, " << 100 * fine_lift
       << " % at 1/40; at t = 4 the surface pressure is within " << 100 * coarse.surface_error
       << " % and " << 100 * fine.surface_error << " % of rho0 g H of the probe's at every node, "
       << "and its integral " << 100 * (coarse.surface_lift / buoyancy - 1.0) << " % and "
       << 100 * (fine.surface_lift / buoyancy - 1.0) << " % off rho0 g A");
  CHECK(std::abs(coarse_lift) < 0.005);
  CHECK(std::abs(fine_lift) < 0.005);
  for (const Settled& s : {coarse, fine}) {
    CHECK(s.surface_error < 0.01);
    CHECK(s.surface_lift == Approx(buoyancy).epsilon(0.01));
  }
}

// A circle accelerated from rest in fluid at rest: potential flow gives the pressure
// force -m_a a with the added mass m_a = rho0 pi R^2 unbounded. In a closed tank the
// fluid the body displaces must flow back past it, which raises m_a: for a circle at the
// centre of a circular tank of radius R_o, m_a = rho0 pi R^2 (R_o^2 + R^2)/(R_o^2 - R^2),
// 1.016-1.020 for R_o between the square tank's half side (10 R) and its equal-area
// radius (11.3 R); 1.018 is taken. The ramp law's acceleration rises and falls
// smoothly over t_ramp = 1 s, in which the body moves only 0.05 R, so the drag (~U^2) stays
// below 1 % of the inertial force; with nu = 0 there is no Stokes layer either. The
// acoustic time of the tank, L / c0 = 0.2 s, is a fifth of t_ramp. At D/dx = 16, with the
// disc's centre on a cell corner and on a lattice point: the force may not depend on where
// the lattice falls. Measured (the defaults): 1.0047 and 1.0071 (-1.3 %, -1.1 %), 0.2 % apart;
// at D/dx = 10 0.986 and 0.980, at 20 1.014 and 1.015. With every cell whole (the paper's)
// 1.030 and 0.990, 4 % apart: the body was the lattice's staircase of cells, 3.45 % larger
// than the disc in the first place and 4.0 % smaller in the second.
TEST_CASE("Added mass: a circle accelerated from rest feels -rho0 pi R^2 a, tank included") {
  const double R = 0.1, t_ramp = 1.0, U = 0.1 * R / t_ramp, dx = 2.0 * R / 16;
  const double added_mass = 1.0 * M_PI * R * R * 1.018;
  auto measure = [&](const Vec& centre) {
    Case c;
    c.domain = Domain{{0.0, 0.0}, {2.0, 2.0}, {false, false}};
    c.resolution.dx = dx;
    c.fluid.c0 = 10.0;
    c.fluid.nu = 0.0;
    c.reference.U = 1.0;
    c.reference.L = 2.0 * R;
    Case::Body b = circle("disc", centre, R);
    b.motion.law = MotionLawKind::ramp;
    b.motion.velocity = Vec(U, 0.0);
    b.motion.t_ramp = t_ramp;
    c.bodies = {b};
    c.time.end = t_ramp;
    Simulation sim = make_simulation(c);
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
    return -fa / aa;
  };
  const double on_corner = measure(Vec(1.0, 1.0)),
               on_point = measure(Vec(1.0 + dx / 2, 1.0 + dx / 2));
  WARN("added mass of a circle at D/dx = 16 in a 20 R square tank: "
       << on_corner / (M_PI * R * R) << " rho0 pi R^2 centred on a cell corner, "
       << on_point / (M_PI * R * R) << " on a lattice point (expected 1.018)");
  CHECK(on_corner == Approx(added_mass).epsilon(0.03)); // issue 35: within 3 %
  CHECK(on_point == Approx(added_mass).epsilon(0.03));
  CHECK(on_point == Approx(on_corner).epsilon(0.01));
}
