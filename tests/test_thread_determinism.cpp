// Results that do not depend on the thread count, on a system where the threads really
// share the work: a moving body with ghosts, thousands of cells, both threads in the loops.
#include "boundary_scene.hpp"
#include "fluid/initial_conditions.hpp"
#include "neighbours/neighbour_loop.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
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

// The stirred tank's fluid particles at their lattice points, and a grid over them.
struct TankPoints {
  Case c = stirred_tank();
  const geometry::Scene scene = geometry::build_scene(c);
  FluidParticles fluid = initial_particles(c, scene.fluid, scene.fluid_volume);
  NeighbourGrid grid{c.domain, 2.0 * c.h()};
  PerAxis<const double*> r{fluid.r[0].data(), fluid.r[1].data()};
  TankPoints() { grid.build(r, fluid.size()); }
};

} // namespace

TEST_CASE("The neighbour loop hands chunks of a many-cell grid to both threads") {
  const TankPoints tank;
  const FluidParticles& fluid = tank.fluid;
  const NeighbourGrid& grid = tank.grid;
  const PerAxis<const double*>& r = tank.r;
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

TEST_CASE("Work is cut into contiguous ranges whose boundaries are nearest equal shares") {
  // Work 5, 0, 5, 20, 1: the halves' boundary is the index whose work before it (10
  // at 3, 30 at 4) is nearest 15.5 of 31, not the first that reaches it.
  const std::int64_t before[] = {0, 5, 5, 10, 30, 31};
  CHECK(equal_work_ranges(5, before, 2) == std::vector<std::ptrdiff_t>{0, 3, 5});
  std::vector<std::int64_t> even(101);
  for (std::size_t i = 0; i < even.size(); ++i)
    even[i] = static_cast<std::int64_t>(i);
  CHECK(equal_work_ranges(100, even.data(), 3) == std::vector<std::ptrdiff_t>{0, 33, 67, 100});
  CHECK(equal_work_ranges(100, even.data(), 1) == std::vector<std::ptrdiff_t>{0, 100});
}

TEST_CASE(
    "A range's indices are claimed once each, by its owner from the front, others from the back") {
  RangeClaims claims;
  claims.reset(3, 7);
  CHECK(claims.from_front() == 3);
  CHECK(claims.from_back() == 6);
  CHECK(claims.from_front() == 4);
  CHECK(claims.from_back() == 5);
  CHECK(claims.from_front() == -1);
  CHECK(claims.from_back() == -1);
  // Two threads emptying one range from both ends take every index exactly once.
  claims.reset(0, 100000);
  std::vector<int> taken(100000, 0);
  set_thread_count(2);
#pragma omp parallel num_threads(2)
  {
    const bool front = omp_get_thread_num() == 0;
    for (std::ptrdiff_t i = front ? claims.from_front() : claims.from_back(); i >= 0;
         i = front ? claims.from_front() : claims.from_back())
      ++taken[static_cast<std::size_t>(i)];
  }
  CHECK(std::count(taken.begin(), taken.end(), 1) == 100000);
}

TEST_CASE("Each thread of a pass starts on its own run of tiles, of about half the points") {
  const TankPoints tank;
  const FluidParticles& fluid = tank.fluid;
  const NeighbourGrid& grid = tank.grid;
  const PerAxis<const double*>& r = tank.r;
  const std::vector<std::int64_t>& before = grid.points_before_tile();
  REQUIRE(before.size() == static_cast<std::size_t>(grid.tile_count()) + 1);
  REQUIRE(before.back() == static_cast<std::int64_t>(fluid.size()));
  set_thread_count(2);
  const std::vector<std::ptrdiff_t> start = equal_work_ranges(grid.tile_count(), before.data(), 2);
  // The halves' points differ by at most one tile's.
  std::int64_t largest_tile = 0;
  for (int t = 0; t < grid.tile_count(); ++t)
    largest_tile = std::max(largest_tile, before[t + 1] - before[t]);
  CHECK(std::abs((before[start[1]] - before[0]) - (before[start[2]] - before[start[1]])) <=
        largest_tile);
  // The first particle each thread visits waits (up to 5 s, on a loaded machine) until
  // the other has visited one too, so that neither takes the other's range first.
  std::vector<int> visits(fluid.size(), 0);
  int first_tile[2] = {-1, -1};
  std::atomic<int> arrived{0};
  for_each_particle(grid, r, OtherPoints{}, 0,
                    [&](std::int32_t i, const NeighbourList&, const NeighbourList&, double*) {
                      const int me = omp_get_thread_num();
                      ++visits[static_cast<std::size_t>(i)];
                      if (first_tile[me] >= 0)
                        return;
                      first_tile[me] = grid.tile_of(grid.cell_of(Vec(r[0][i], r[1][i])));
                      arrived |= 1 << me;
                      const auto wait = std::chrono::steady_clock::now();
                      while (arrived != 3 &&
                             std::chrono::steady_clock::now() - wait < std::chrono::seconds(5))
                        std::this_thread::yield();
                    });
  CHECK(std::count(visits.begin(), visits.end(), 1) == static_cast<std::ptrdiff_t>(fluid.size()));
  // Each began at the first tile of its own range that holds points.
  for (int k = 0; k < 2; ++k) {
    std::ptrdiff_t t = start[k];
    while (before[t + 1] == before[t])
      ++t;
    CHECK(first_tile[k] == t);
  }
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
