// A snapshot restored into a fresh simulation of the same case continues the run bit
// for bit: the basis of checkpoints and restarts.
#include "fluid/initial_conditions.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <cstring>

using namespace dsph;

namespace {

Case vortex_with_trackers() {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  c.resolution.dx = 1.0 / 20;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  c.time.end = 0.1;
  c.initial.flow = InitialFlow::taylor_green;
  c.trackers.lo = Vec(0.2, 0.2);
  c.trackers.hi = Vec(0.8, 0.8);
  c.trackers.spacing = 0.05;
  return c;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace

TEST_CASE("A restored snapshot continues the run bit for bit") {
  const Case c = vortex_with_trackers();
  Simulation whole(c, fill_tank(c));
  for (int k = 0; k < 6; ++k)
    whole.step(k % 2 == 0);
  const LedgerRow whole_row = whole.current_row();

  Simulation first(c, fill_tank(c));
  for (int k = 0; k < 3; ++k)
    first.step(k % 2 == 0);
  const SimulationSnapshot snap = first.snapshot();
  Simulation second(c, fill_tank(c));
  second.restore(snap);
  CHECK(second.time() == first.time());
  for (int k = 3; k < 6; ++k)
    second.step(k % 2 == 0);
  const LedgerRow second_row = second.current_row();

  CHECK(same_bits(whole.snapshot().state, second.snapshot().state));
  CHECK(same_bits(whole.mass(), second.mass()));
  CHECK(same_bits(ledger_values(whole_row), ledger_values(second_row)));
  CHECK(whole.max_relative_identity_residual() == second.max_relative_identity_residual());
  CHECK(whole.stages_evaluated() == second.stages_evaluated());
}

TEST_CASE("A snapshot of another particle count is refused") {
  const Case c = vortex_with_trackers();
  Case other = c;
  other.resolution.dx = 1.0 / 25;
  Simulation sim(c, fill_tank(c));
  const Simulation different(other, fill_tank(other));
  CHECK_THROWS_WITH(sim.restore(different.snapshot()), Catch::Contains("fluid particles"));
}
