// Results that do not depend on the thread count, on a system where the threads really
// share the work: a moving body with ghosts, thousands of cells, both threads in the loops.
#include "boundary_scene.hpp"
#include "initial_conditions.hpp"
#include "neighbour_loop.hpp"
#include "simulation.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>

using namespace dsph;
using namespace dsph::boundary_test;

namespace {

// The ledger tests' moving ellipse, finer (60 x 30 cells of side h, 29 chunks of 64),
// with trackers.
Case stirred_tank() {
  Case c = moving_body_case(ViscousExtension::u0m);
  c.resolution.dx = 1.0 / 40;
  c.trackers.lo = Vec(1.5, 0.3);
  c.trackers.hi = Vec(2.5, 1.2);
  c.trackers.spacing = 0.05;
  return c;
}

} // namespace

TEST_CASE("The neighbour loop hands chunks of a many-cell grid to both threads") {
  const Case c = stirred_tank();
  const geometry::Scene scene = geometry::build_scene(c);
  const FluidParticles fluid = initial_particles(c, scene.fluid);
  NeighbourGrid grid(c.domain, 2.0 * c.h());
  const PerAxis<const double*> r{fluid.r[0].data(), fluid.r[1].data()};
  grid.build(r, fluid.size());
  REQUIRE(grid.cell_count() > 1500);
  set_thread_count(2);
  // On a loaded machine the second thread may wake only after the first has taken every
  // chunk of a short pass: the first particle visited waits (up to 5 s) until the other
  // thread has begun a chunk of its own, which it can only do if the loop shares them.
  std::vector<int> thread_of(fluid.size(), -1);
  std::atomic<int> arrived{0};
  std::atomic<bool> waited{false};
  for_each_particle(grid, r, OtherPoints{}, 0,
                    [&](std::int32_t i, const NeighbourList&, const NeighbourList&, double*) {
                      const int me = omp_get_thread_num();
                      thread_of[i] = me;
                      arrived |= 1 << me;
                      if (waited.exchange(true))
                        return;
                      const auto start = std::chrono::steady_clock::now();
                      while (arrived != 3 &&
                             std::chrono::steady_clock::now() - start < std::chrono::seconds(5))
                        std::this_thread::yield();
                    });
  const std::set<int> threads(thread_of.begin(), thread_of.end());
  CHECK(threads == std::set<int>{0, 1});
}

TEST_CASE(
    "A moving body with ghosts: bitwise the same state, ledger and forces on 1 and 2 threads") {
  const Case c = stirred_tank();
  std::vector<double> state[2];
  std::vector<double> ledger[2];
  for (const int threads : {1, 2}) {
    set_thread_count(threads);
    REQUIRE(thread_count() == threads);
    Simulation sim = make_simulation(c);
    REQUIRE(sim.ghosts().size() > 1000);
    for (int s = 0; s < 12; ++s)
      sim.step(s % 4 == 3);
    const StateView<const double> y = sim.state();
    state[threads - 1].assign(y.r[0], y.r[0] + sim.layout().size());
    const LedgerRow& row = sim.sampled_row();
    std::vector<double>& l = ledger[threads - 1];
    l = {row.energies.E_K,  row.energies.E_C, row.powers.dEM_dt,
         row.powers.dEC_dt, row.powers.P_V,   row.powers.P_delta,
         row.W_bf,          row.W_s,          row.dW};
    for (const SolidForce& f : row.powers.force)
      l.insert(l.end(), {f.pressure[0], f.pressure[1], f.viscous[0], f.viscous[1]});
    for (const BoundaryPowers& b : row.powers.solid)
      l.insert(l.end(), {b.Ps_V, b.Ps_P, b.Ps_C, b.Pbf_P, b.Pbf_V, b.dP_V, b.dP_P, b.dP_C});
    l.push_back(static_cast<double>(sim.extension_counts().shepard));
    l.push_back(static_cast<double>(sim.tracker_projections()));
  }
  set_thread_count(2);
  CHECK(state[0].size() == state[1].size());
  CHECK(state[0] == state[1]);
  CHECK(ledger[0] == ledger[1]);
}
