// Hand-made scenes for the tests of the ghost-fluid extension: a closed box of fluid on a
// lattice, flat plates of ghosts at any angle and motion, fields given as functions.
#pragma once

#include "fluid/initial_conditions.hpp"
#include "stepper/simulation.hpp"

#include <cmath>
#include <vector>

namespace dsph::ghost_test {

constexpr double dx = 0.1; // h = 2 dx = 0.2, support 0.4
constexpr int layers = 4;  // ghost rows at depths (j + 1/2) dx, all within the support 2h

// A closed 2 x 1 box without walls of its own: each test adds the solids it needs.
inline Case box_case() {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {2.0, 1.0}, {false, false}};
  c.resolution.dx = dx;
  c.fluid.c0 = 10.0;
  c.fluid.rho0 = 1.0;
  c.time.end = 0.01;
  return c;
}

inline Vec unit(double angle) {
  return Vec(std::cos(angle), std::sin(angle));
}

// The tangential offsets of the ghost columns of a plate of the given length, dx apart.
inline std::vector<double> columns(double length) {
  std::vector<double> s;
  const int count = static_cast<int>(std::lround(length / dx));
  for (int k = 0; k < count; ++k)
    s.push_back((k + 0.5) * dx - 0.5 * length);
  return s;
}

// A flat plate: ghosts in `layers` rows below the line through `centre` along t = unit(angle),
// with the normal n = z x t into the fluid, surface points on the line and mirror nodes at
// the ghost's depth above it; everything in the body frame about `reference`.
inline Solid plate(const Vec& centre, double angle, const std::vector<double>& offsets,
                   const Vec& reference, const MotionLaw& motion = MotionLaw{}) {
  Solid s;
  s.name = "plate";
  s.reference_point = reference;
  s.motion = motion;
  const Vec t = unit(angle);
  const Vec n(-t[1], t[0]);
  for (const double along : offsets)
    for (int j = 0; j < layers; ++j) {
      const double depth = (j + 0.5) * dx;
      const Vec surface = centre + along * t;
      s.ghost_position.push_back(surface - depth * n - reference);
      s.surface_point.push_back(surface - reference);
      s.normal.push_back(n);
      s.mirror_node.push_back(surface + depth * n - reference);
    }
  return s;
}

// The lattice points of the box, dx/2 from its sides, kept where keep(x).
template <class Keep> std::vector<Vec> lattice(const Domain& d, Keep keep) {
  std::vector<Vec> x;
  const long nx = std::lround(d.length(0) / dx), ny = std::lround(d.length(1) / dx);
  for (long iy = 0; iy < ny; ++iy)
    for (long ix = 0; ix < nx; ++ix) {
      const Vec p(d.lo[0] + (ix + 0.5) * dx, d.lo[1] + (iy + 0.5) * dx);
      if (keep(p))
        x.push_back(p);
    }
  return x;
}

inline std::vector<Vec> whole_box(const Domain& d) {
  return lattice(d, [](const Vec&) { return true; });
}

// The points moved off the lattice by perturb_positions (amplitude in units of dx).
inline std::vector<Vec> perturbed(const std::vector<Vec>& x, double amplitude, unsigned seed) {
  FluidParticles p;
  for (const Vec& xi : x)
    p.push_back(xi, Vec::Zero(), 1.0, 1.0);
  perturb_positions(p, amplitude, dx, seed);
  std::vector<Vec> moved;
  for (std::size_t i = 0; i < p.size(); ++i)
    moved.emplace_back(p.r[0][i], p.r[1][i]);
  return moved;
}

// Fluid particles at x with the pressure p(x) (through the state equation) and velocity u(x).
template <class Pressure, class Velocity>
FluidParticles fluid_at(const Case& c, const std::vector<Vec>& x, Pressure p, Velocity u) {
  const LinearEquationOfState eos{c.fluid.c0, c.fluid.rho0, c.fluid.p_background};
  FluidParticles f;
  for (const Vec& xi : x) {
    const double rho = eos.density(p(xi));
    f.push_back(xi, u(xi), rho, rho * dx * dx);
  }
  return f;
}

inline Vec at(const PerAxis<std::vector<double>>& v, std::size_t g) {
  return Vec(v[0][g], v[1][g]);
}

// Fluid at rest at the uniform pressure p0.
inline FluidParticles fluid_at_rest(const Case& c, const std::vector<Vec>& x, double p0) {
  return fluid_at(
      c, x, [=](const Vec&) { return p0; }, [](const Vec&) { return Vec(0.0, 0.0); });
}

// Evaluates one stage at time t with the state unchanged, where the bodies' motion is not
// at rest: sim.ghosts() then holds the ghosts' extended fields at t.
inline void evaluate_at(Simulation& sim, double t) {
  SimulationSnapshot s = sim.snapshot();
  s.t = t;
  sim.restore(s);
  std::vector<double> dydt;
  sim.derivative(dydt);
}

// omega z x r.
inline Vec turn(double omega, const Vec& r) {
  return omega * Vec(-r[1], r[0]);
}

} // namespace dsph::ghost_test
