// The boundary tests' common set-up: a simulation of a case with its scene built by
// geometry/ (fluid lattice, bodies, walls), and the moving ellipse the ledger tests use.
#pragma once

#include "fluid/initial_conditions.hpp"
#include "geometry/case_scene.hpp"
#include "stepper/simulation.hpp"

namespace dsph::boundary_test {

inline Simulation make_simulation(const Case& c) {
  const geometry::Scene scene = geometry::build_scene(c);
  return Simulation(c, initial_particles(c, scene.fluid, scene.fluid_volume),
                    geometry::make_solids(c, scene));
}

// Steps until the time is t (to within half a step).
inline void run_to(Simulation& sim, double t) {
  while (sim.time() < t - 0.5 * sim.time_step().dt)
    sim.step();
}

// A closed tank with gravity and an ellipse that accelerates, cruises and turns: fluid-
// ghost pairs on every side of a body and at the walls.
inline Case moving_body_case(ViscousExtension e) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {3.0, 1.5}, {false, false}};
  c.resolution.dx = 0.05;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  c.fluid.p_background = 1.0;
  c.fluid.gravity = Vec(0.0, -1.0);
  c.initial.flow = InitialFlow::hydrostatic;
  c.scheme.viscous_extension = e;
  Case::Body b;
  b.shape.name = "ellipse";
  b.shape.shape = "ellipse";
  b.shape.center = Vec(1.0, 0.75);
  b.shape.semi_axes = Vec(0.3, 0.12);
  b.shape.angle_deg = 20.0;
  b.motion.law = MotionLawKind::ramp;
  b.motion.velocity = Vec(1.0, 0.1);
  b.motion.omega = 0.8;
  b.motion.t_ramp = 0.1;
  c.bodies = {b};
  return c;
}

} // namespace dsph::boundary_test
