// Lattice filling and the analytic initial fields.
#include "initial_conditions.hpp"

#include "equation_of_state.hpp"

#include <cmath>
#include <random>

namespace dsph {

void FluidParticles::push_back(const Vec& x, const Vec& v, double density, double m) {
  for (int a = 0; a < dim; ++a) {
    r[a].push_back(x[a]);
    u[a].push_back(v[a]);
  }
  rho.push_back(density);
  mass.push_back(m);
}

void perturb_positions(FluidParticles& p, double amplitude, double dx, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-amplitude * dx, amplitude * dx);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < dim; ++a)
      p.r[a][i] += offset(rng);
}

Vec taylor_green_velocity(const Vec& x, double U, double L, double nu, double t) {
  const double k = 2.0 * M_PI / L;
  const double decay = U * std::exp(-2.0 * k * k * nu * t);
  return Vec(-decay * std::cos(k * x[0]) * std::sin(k * x[1]),
             decay * std::sin(k * x[0]) * std::cos(k * x[1]));
}

double taylor_green_pressure(const Vec& x, double rho0, double U, double L, double nu, double t) {
  const double k = 2.0 * M_PI / L;
  const double decay = std::exp(-4.0 * k * k * nu * t);
  return -0.25 * rho0 * U * U * decay * (std::cos(2.0 * k * x[0]) + std::cos(2.0 * k * x[1]));
}

FluidParticles initial_particles(const Case& c, const std::vector<Vec>& positions) {
  const double dx = c.resolution.dx;
  return initial_particles(c, positions, std::vector<double>(positions.size(), dx * dx));
}

FluidParticles initial_particles(const Case& c, const std::vector<Vec>& positions,
                                 const std::vector<double>& volumes) {
  const LinearEquationOfState eos{c.fluid.c0, c.fluid.rho0, c.fluid.p_background};
  FluidParticles p;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec& x = positions[i];
    Vec v = c.initial.velocity;
    double pressure = c.fluid.p_background;
    if (c.initial.flow == InitialFlow::taylor_green) {
      v += taylor_green_velocity(x, c.reference.U, c.reference.L, c.fluid.nu, 0.0);
      pressure +=
          taylor_green_pressure(x, c.fluid.rho0, c.reference.U, c.reference.L, c.fluid.nu, 0.0);
    } else if (c.initial.flow == InitialFlow::hydrostatic) {
      // The free level is the top of the tank along -g.
      const Vec top(c.fluid.gravity[0] > 0 ? c.domain.lo[0] : c.domain.hi[0],
                    c.fluid.gravity[1] > 0 ? c.domain.lo[1] : c.domain.hi[1]);
      pressure += c.fluid.rho0 * c.fluid.gravity.dot(x - top);
    }
    const double rho = eos.density(pressure);
    p.push_back(x, v, rho, rho * volumes[i]);
  }
  return p;
}

FluidParticles fill_tank(const Case& c) {
  const double dx = c.resolution.dx;
  const Domain& d = c.domain;
  PerAxis<long> count{};
  for (int a = 0; a < dim; ++a)
    count[a] = std::lround(std::floor(d.length(a) / dx + 1e-9));
  std::vector<Vec> positions;
  for (long iy = 0; iy < count[1]; ++iy)
    for (long ix = 0; ix < count[0]; ++ix)
      positions.emplace_back(d.lo[0] + (ix + 0.5) * dx, d.lo[1] + (iy + 0.5) * dx);
  return initial_particles(c, positions);
}

} // namespace dsph
