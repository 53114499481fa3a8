// A Simulation cut among the ranks (DistributedFluid) against one process's: the
// Taylor-Green box over many steps, with migrations, gives every sampled ledger row and
// the final state of every particle bitwise the same.
#include "decomposition/distributed_fluid.hpp"
#include "side_by_side.hpp"
#include "tests/periodic_box.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace dsph;
using namespace dsph::decomposition;

TEST_CASE("A Taylor-Green run cut among the ranks is bitwise one process's") {
  Case c = test::taylor_green_box(64, 2.0);
  c.time.end = 0.25;
  // The paper's scheme, and with shifting (its velocity goes with the halo's gradient).
  const Shifting shifting = GENERATE(Shifting::none, Shifting::delta_plus);
  c.scheme.shifting = shifting;
  INFO("shifting " << (shifting == Shifting::none ? "none" : "delta_plus"));
  const FluidParticles all = fill_tank(c);

  Simulation one(c, all);
  auto cut = std::make_shared<DistributedFluid>(c, all);
  Simulation mine(c, cut->own_particles(), {}, cut);
  const test::SideBySide compared = test::step_side_by_side(one, mine, 40, 5);
  CHECK(compared.rows == 8);
  CHECK(compared.differing_rows == 0);
  CHECK(one.sampled_row().powers.P_V < 0.0); // the flow is dissipating: the row is not empty
  if (shifting != Shifting::none) {          // the particles were shifted
    double largest = 0.0;
    for (double v : one.fluid_fields().shift_velocity[0])
      largest = std::max(largest, std::abs(v));
    CHECK(largest > 1e-6);
  }
  const long migrated = sum_over_ranks(cut->migrated()), halo = sum_over_ranks(cut->halo_sent());
  WARN(world_size() << " ranks: " << migrated << " particles migrated in 40 steps, " << halo
                    << " halo rows a stage (of " << all.size() << " particles)");
  CHECK(migrated > 100);
  CHECK(sum_over_ranks(static_cast<long>(mine.fluid_count())) == static_cast<long>(all.size()));
  const auto cut_states = test::particle_states(mine, true);
  if (world_rank() == 0)
    CHECK(cut_states == test::particle_states(one, false));
  // A rank's snapshot restored into it mid-run (as rank 0's copy of a run hands its
  // counters back after a frame), some particles having left their owners' tiles since
  // the step's migration: an evaluation outside the step still gives them to their
  // owners first, and the probes read what one process reads.
  const NeighbourGrid layout(c.domain, 2.0 * c.h(), grid_pad(c));
  long off_owner = 0;
  for (std::size_t i = 0; i < mine.fluid_count(); ++i) {
    const Vec x(c.domain.wrap(0, mine.state().r[0][i]), c.domain.wrap(1, mine.state().r[1][i]));
    off_owner += cut->partition().owner(layout.tile_of(layout.cell_of(x))) != world_rank();
  }
  REQUIRE(sum_over_ranks(off_owner) > 0);
  mine.restore(mine.snapshot());
  std::vector<Vec> points;
  for (int k = 0; k < 40; ++k)
    points.push_back(Vec(0.0125 + 0.025 * k, 0.5 + 0.4 * std::sin(0.7 * k)));
  const std::vector<ProbeValues> read = mine.probe(points), expected = one.probe(points);
  long differ = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    differ += read[k].u != expected[k].u || read[k].v != expected[k].v ||
              read[k].p != expected[k].p || read[k].omega != expected[k].omega;
  CHECK(differ == 0);
}
