// The initial fluid particles: a Cartesian lattice at dx filling the tank, with
// the case's initial flow (rest, or the Taylor-Green vortex) and m_i = rho_i dx^2.
#pragma once

#include "base/case.hpp"
#include "base/dimension.hpp"

#include <vector>

namespace dsph {

struct FluidParticles {
  PerAxis<std::vector<double>> r;
  PerAxis<std::vector<double>> u;
  std::vector<double> rho;
  std::vector<double> mass;

  std::size_t size() const { return rho.size(); }
  void push_back(const Vec& x, const Vec& v, double density, double m);
};

// The lattice points of the tank, offset by dx/2 from its sides.
FluidParticles fill_tank(const Case& c);
// Fluid particles at the given positions (geometry/'s lattice around bodies), with the
// case's initial flow and m_i = rho_i dx^2.
FluidParticles initial_particles(const Case& c, const std::vector<Vec>& positions);
// The same with m_i = rho_i V_i, V_i the area each point stands for (Scene::fluid_volume).
FluidParticles initial_particles(const Case& c, const std::vector<Vec>& positions,
                                 const std::vector<double>& volumes);

// Moves every particle by a uniform random offset of at most amplitude * dx per
// axis (deterministic for a seed), for tests and benchmarks off the lattice.
void perturb_positions(FluidParticles& p, double amplitude, double dx, unsigned seed);

// Taylor-Green vortex on the periodic unit square (docs/references.md), at t.
Vec taylor_green_velocity(const Vec& x, double U, double L, double nu, double t);
double taylor_green_pressure(const Vec& x, double rho0, double U, double L, double nu, double t);

} // namespace dsph
