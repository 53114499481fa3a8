// The SPH vorticity written to the particle files, against the Taylor-Green vortex's
// omega = 2 k U cos(kx) cos(ky).
#include "fluid/initial_conditions.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace dsph;

namespace {

// The unit periodic box at dx = 1/64, h = 2 dx, with the Taylor-Green vortex or at rest.
Case unit_box(InitialFlow flow) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  c.resolution.dx = 1.0 / 64;
  c.fluid.nu = 0.01;
  c.initial.flow = flow;
  return c;
}

} // namespace

TEST_CASE("SPH vorticity of the Taylor-Green vortex within 3 % of 2 k U") {
  const Case c = unit_box(InitialFlow::taylor_green);
  Simulation sim(c, fill_tank(c));
  const OutputFields& out = sim.output_fields();
  const StateView<const double> y = sim.state();
  const double k = 2 * M_PI;
  double worst = 0.0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    const double exact = 2 * k * std::cos(k * y.r[0][i]) * std::cos(k * y.r[1][i]);
    worst = std::max(worst, std::abs(out.vorticity[i] - exact));
    CHECK(out.neighbours[i] >= 44);
  }
  // The kernel smooths the field by about (kh)^2 / 4 = 1 % at h = 2 dx.
  CHECK(worst < 0.03 * 2 * k);
}

namespace {

// Over the lattice neighbours j != 0 of a particle (brute force, its images included):
// the Shepard weights w_j = W_0j / sum_k W_0k, and from them sum_j w_j^2 and the second
// moment m2 = sum_j w_j x_0j^2.
struct LatticeWeights {
  double sum_w2 = 0.0, m2 = 0.0;
};
LatticeWeights lattice_weights(const WendlandC2& kernel, double dx) {
  std::vector<double> W, x2;
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b) {
      const double r = dx * std::hypot(a, b);
      if ((a != 0 || b != 0) && r < kernel.support()) {
        W.push_back(kernel.value(r));
        x2.push_back(dx * dx * a * a);
      }
    }
  double sum = 0.0;
  for (double w : W)
    sum += w;
  LatticeWeights l;
  for (std::size_t j = 0; j < W.size(); ++j) {
    l.sum_w2 += (W[j] / sum) * (W[j] / sum);
    l.m2 += W[j] / sum * x2[j];
  }
  return l;
}

} // namespace

// A smooth field: <u>_i - u_i = m2 lap(u) / 2 + O(h^4) on the lattice, and lap u = -2 k^2 u
// for the Taylor-Green vortex, so the noise is k^2 m2 |u_i| (about 1 % of U at h = 2 dx).
TEST_CASE("Velocity noise of the smooth Taylor-Green lattice: k^2 m2 |u| of its Laplacian") {
  const Case c = unit_box(InitialFlow::taylor_green);
  Simulation sim(c, fill_tank(c));
  const OutputFields& out = sim.output_fields();
  const StateView<const double> y = sim.state();
  const double k = 2 * M_PI;
  const LatticeWeights l = lattice_weights(sim.scheme().kernel, c.resolution.dx);
  double worst = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    const double expected = k * k * l.m2 * std::hypot(y.u[0][i], y.u[1][i]);
    worst = std::max(worst, std::abs(out.velocity_noise[i] - expected));
    largest = std::max(largest, expected);
  }
  INFO("k^2 m2 U = " << largest << ", worst difference " << worst);
  CHECK(largest > 0.005);
  CHECK(worst < 0.05 * largest);
}

// Disorder: velocities u_i = U + e_i with e_i's components independent, of deviation s,
// have E |u_i - <u>_i|^2 = 2 s^2 (1 + sum_j w_j^2). Over 4096 particles the sample rms is
// within about 1 % of its expectation; velocity_noise counts only |omega| >= its bound.
TEST_CASE("Velocity noise of random velocities: the rms s sqrt(2 (1 + sum w^2)) of statistics") {
  const Case c = unit_box(InitialFlow::rest);
  FluidParticles p = fill_tank(c);
  std::mt19937 random(17);
  const double s = 0.01;
  std::normal_distribution<double> normal(0.0, s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.u[0][i] = 1.0 + normal(random);
    p.u[1][i] = -0.5 + normal(random);
  }
  Simulation sim(c, p);
  const LatticeWeights l = lattice_weights(sim.scheme().kernel, c.resolution.dx);
  const double expected = s * std::sqrt(2.0 * (1.0 + l.sum_w2));
  const Simulation::VelocityNoise all = sim.velocity_noise(0.0);
  INFO("rms " << all.rms << " against " << expected);
  CHECK(all.particles == sim.fluid_count());
  CHECK(std::abs(all.rms / expected - 1.0) < 0.03);
  const OutputFields& out = sim.output_fields();
  double largest_omega = 0.0;
  for (double w : out.vorticity)
    largest_omega = std::max(largest_omega, std::abs(w));
  CHECK(sim.velocity_noise(1.01 * largest_omega).particles == 0);
}
