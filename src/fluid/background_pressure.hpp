// The background pressure p_b of the state equation p = c0^2 (rho - rho0) + p_b that a case
// gets when it names none: enough to keep the fluid out of tension (p >= 0) for its flow.
//
// Why it matters: where p < 0 the pressure term pulls particles together (the tensile
// instability), voids open behind bodies and the run diverges (measured on the moving
// cylinder at D/dx = 20 with p_b = 0: voids at tU/D = 3, divergence at 8.4). The lowest
// pressure of a flow is fixed by its speeds, so the default is set from them:
//
//  - a body moving at speed U through the fluid (relative to the initial stream, with the
//    speed of its rotation at its farthest point and the Taylor-Green amplitude added)
//    in a tank it blocks by b = (its width across the motion) / (the tank's width), so
//    that the fluid passes it at U / (1 - b) (continuity), has its lowest pressure at its
//    shoulders: potential flow past a circle gives Cp = -3 there, p - p_inf = -1.5 rho0 U^2,
//    and the vortices of its wake reach about the same (measured -1.5 rho0 U^2 in the
//    cylinder's tank). Accelerating at a, a body of half width l is sucked at its rear by
//    rho0 a l more (the added-mass pressure of potential flow). So
//        p_b = max over bodies of rho0 [1.5 (U / (1 - b))^2 + a l];
//  - a flow that no body moves through (fluid at rest in the hydrostatic tank, a channel
//    driven by a body force, the Taylor-Green vortex): p_b = 0. There is no wake to open
//    voids in, and a background pressure only adds the error of the pressure term on a
//    disordered lattice: the Taylor-Green decay rate over [0, 1] at dx = 1/100 is +2.4 %
//    off the analytic one with p_b = 0 and +4.8 % with rho0 U^2 / 2 (the Bernoulli
//    bound of its suction) at h/dx = 3; +13.1 % and +16.8 % at h/dx = 2 (measured).
// Gravity's hydrostatic pressure only raises p and is left out (the estimate stays on the
// safe side).
#pragma once

#include "base/case.hpp"
#include "bodies/solid.hpp"

#include <string>
#include <vector>

namespace dsph {

struct BackgroundPressure {
  double value = 0; // [Pa]
  std::string why;  // the rule and the figures it was taken from, one line
};

// bodies: the case's bodies with their outlines (body frame) and motion laws, in case
// order (walls, if present, are skipped). The motion is sampled at t = k dt, k = 0 .. steps.
BackgroundPressure default_background_pressure(const Case& c, const std::vector<Solid>& bodies,
                                               double dt, long steps);

} // namespace dsph
