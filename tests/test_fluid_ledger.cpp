// The fluid part of the energy ledger: the identity of eq. (16) at every stage to
// round-off, the signs of P_V and P_delta, and results independent of the thread count.
#include "fluid/initial_conditions.hpp"
#include "neighbours/parallel.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace dsph;

namespace {

// A perturbed periodic box with a random velocity field, random densities and
// gravity along the diagonal: every term of the ledger is exercised.
Case ledger_case(bool renormalised) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {1.0, 0.75}, {true, true}};
  c.resolution.dx = 1.0 / 32;
  c.fluid.nu = 0.005;
  c.fluid.c0 = 10.0;
  c.fluid.gravity = Vec(0.3, -1.0);
  c.fluid.p_background = 2.0;
  c.scheme.delta_renormalised = renormalised;
  c.time.end = 0.05;
  return c;
}

FluidParticles disturbed(const Case& c, unsigned seed) {
  FluidParticles p = fill_tank(c);
  perturb_positions(p, 0.15, c.resolution.dx, seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> w(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.r[0][i], y = p.r[1][i];
    p.u[0][i] = std::sin(2 * M_PI * y / 0.75) + 0.1 * w(rng);
    p.u[1][i] = std::cos(2 * M_PI * x) + 0.1 * w(rng);
    p.rho[i] *= 1.0 + 0.005 * w(rng);
  }
  return p;
}

} // namespace

TEST_CASE("Fluid energy identity dEM/dt + dEC/dt - P_V - P_delta = 0 at every stage") {
  const ViscousOperator op = GENERATE(ViscousOperator::morris, ViscousOperator::monaghan);
  INFO("viscous operator " << viscous_operator_name(op));
  for (const bool renormalised : {true, false}) {
    Case c = ledger_case(renormalised);
    c.scheme.viscous_operator = op;
    Simulation sim(c, disturbed(c, 3));
    long positive_delta = 0;
    const long steps = 20;
    for (long s = 0; s < steps; ++s) {
      sim.step(false);
      const StagePowers& p = sim.last_stage_powers();
      CHECK(p.P_V < 0.0);
      if (p.P_delta > 0.0)
        ++positive_delta;
    }
    CHECK(sim.stages_evaluated() == 4 * steps);
    INFO("renormalised " << renormalised);
    CHECK(sim.max_relative_identity_residual() < 1e-10);
    if (!renormalised)
      CHECK(positive_delta == 0); // exactly dissipative with psi = rho_j - rho_i
  }
}

TEST_CASE("P_V <= 0 and, for the plain delta-term, P_delta <= 0 at every stage") {
  const ViscousOperator op = GENERATE(ViscousOperator::morris, ViscousOperator::monaghan);
  Case c = ledger_case(false);
  c.scheme.viscous_operator = op;
  Simulation sim(c, disturbed(c, 8));
  std::vector<double> dydt;
  for (int s = 0; s < 12; ++s) {
    const StagePowers p = sim.derivative(dydt);
    CHECK(p.P_V <= 0.0);
    CHECK(p.P_delta <= 0.0);
    sim.step(false);
  }
}

TEST_CASE("The same case gives bitwise identical results with 1 and 2 threads") {
  const Case c = ledger_case(true);
  std::vector<double> state[2];
  LedgerRow rows[2];
  for (int threads : {1, 2}) {
    set_thread_count(threads);
    Simulation sim(c, disturbed(c, 5));
    for (int s = 0; s < 10; ++s)
      sim.step(s == 9);
    rows[threads - 1] = sim.sampled_row();
    const StateView<const double> y = sim.state();
    state[threads - 1].assign(y.r[0], y.r[0] + sim.layout().size());
  }
  set_thread_count(2);
  CHECK(state[0] == state[1]);
  CHECK(ledger_values(rows[0]) == ledger_values(rows[1]));
}
