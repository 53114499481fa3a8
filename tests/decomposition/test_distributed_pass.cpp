// A neighbour pass cut among the ranks against the same pass in one process, over two
// steps with a migration between them: every particle's sum bitwise the same, and the
// tile partials' total too. This is the order the decomposition promises: a rank holds
// its particles and its halo in key order (order_keys.hpp), so each cell's particles and
// each particle's neighbours come in the order one process visits them.
#include "decomposition/halo_plan.hpp"
#include "decomposition/mpi_session.hpp"
#include "decomposition/order_keys.hpp"
#include "decomposition/row_exchange.hpp"
#include "decomposition/tile_reduction.hpp"
#include "fluid/kernel.hpp"
#include "neighbours/neighbour_loop.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace dsph;
using namespace dsph::decomposition;

namespace {

const Domain tank{{0.0, 0.0}, {3.0, 1.0}, {true, false}};
const WendlandC2 kernel(0.025);
const double pad = 2.0 * kernel.support();
constexpr long particle_count = 6000;

struct Particles {
  std::vector<long> id;
  std::vector<std::uint64_t> key;
  PerAxis<std::vector<double>> r;

  std::size_t size() const { return id.size(); }
  PerAxis<const double*> view() const { return {r[0].data(), r[1].data()}; }
  void add(long i, std::uint64_t k, double x, double y) {
    id.push_back(i);
    key.push_back(k);
    r[0].push_back(x);
    r[1].push_back(y);
  }
  // The rows the exchange carries: id, key, x, y (ids and keys below 2^53).
  void add_row(std::vector<double>& rows, std::size_t i) const {
    rows.insert(rows.end(),
                {static_cast<double>(id[i]), static_cast<double>(key[i]), r[0][i], r[1][i]});
  }
  static Particles from_rows(const std::vector<double>& rows) {
    Particles p;
    for (std::size_t k = 0; k + 4 <= rows.size(); k += 4)
      p.add(static_cast<long>(rows[k]), static_cast<std::uint64_t>(rows[k + 1]), rows[k + 2],
            rows[k + 3]);
    return p;
  }
  Particles permuted(const std::vector<std::int32_t>& order) const {
    Particles p;
    for (std::int32_t i : order)
      p.add(id[i], key[i], r[0][i], r[1][i]);
    return p;
  }
};

// Where particle `id` starts, and where it has moved to in the second step (by up to a
// cell along each axis, so that many change rank).
Vec start(long id) {
  std::mt19937 rng(static_cast<unsigned>(1000 + id));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return {tank.lo[0] + u(rng) * tank.length(0), tank.lo[1] + u(rng) * tank.length(1)};
}
Vec moved(long id, const Vec& x) {
  std::mt19937 rng(static_cast<unsigned>(5000 + id));
  std::uniform_real_distribution<double> u(-0.5 * kernel.h(), 0.5 * kernel.h());
  const double y = x[1] + u(rng);
  return {tank.wrap(0, x[0] + u(rng)), y};
}

// Sums whose bits depend on the order of the terms: each neighbour's weight times a
// value of its own. Tile partials: the sums and their first moment in x.
struct Pass {
  std::vector<double> sum; // per point
  std::vector<double> partials;
};
Pass kernel_sums(const NeighbourGrid& grid, const Particles& p, const HomeTiles& home) {
  Pass pass;
  pass.sum.assign(p.size(), std::numeric_limits<double>::quiet_NaN());
  pass.partials = tile_partials(
      grid, p.view(), OtherPoints{}, nullptr, NeighbourLists::Use::search, 2, home,
      [&](std::int32_t i, const NeighbourList& list, const NeighbourList&, double* partial) {
        double s = 0.0;
        for (std::size_t n = 0; n < list.size; ++n) {
          const std::int32_t slot = list.slot[n];
          s += kernel.value(std::sqrt(list.r2[slot])) * (1.0 + 1e-3 * p.id[list.j[slot]]);
        }
        pass.sum[i] = s;
        partial[0] += s;
        partial[1] += s * p.r[0][i];
      });
  return pass;
}

std::vector<std::int32_t> tiles_of_cells(const NeighbourGrid& grid, const Particles& p) {
  std::vector<std::int32_t> tile(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    tile[i] = grid.tile_of(grid.cell_of(Vec(p.r[0][i], p.r[1][i])));
  return tile;
}

// One process. At a step's start: sorted by cell (stably, from the current order), each
// particle's home tile noted. At a stage: the pass, its sums by particle id and the total
// of the home tiles' partials in tile order.
struct OneProcess {
  Particles all;
  std::vector<std::int32_t> home;

  void start_step() {
    NeighbourGrid grid(tank, kernel.support(), pad);
    grid.build(all.view(), all.size());
    all = all.permuted(grid.sorted());
    home = tiles_of_cells(grid, all);
  }
  std::vector<double> sum_by_id, total;
  void stage() {
    NeighbourGrid grid(tank, kernel.support(), pad);
    grid.build(all.view(), all.size());
    const Pass pass = kernel_sums(grid, all, HomeTiles{home.data(), nullptr});
    sum_by_id.assign(particle_count, 0.0);
    for (std::size_t i = 0; i < all.size(); ++i)
      sum_by_id[all.id[i]] = pass.sum[i];
    total = sum_in_order(pass.partials, 2);
  }
};

// This rank: its own particles, kept in key order.
struct Rank {
  const TilePartition& partition;
  const HaloPlan& plan;
  Particles own;
  std::vector<std::int32_t> home;

  // Sorted by cell, new keys (their places in one process's sorted order), home tiles.
  void start_step() {
    NeighbourGrid grid(tank, kernel.support(), pad);
    grid.build(own.view(), own.size());
    own.key = order_keys(grid);
    own = own.permuted(grid.sorted());
    home = tiles_of_cells(grid, own);
  }
  // The halo at the particles' positions now: each of its particles goes to every other
  // rank whose box reaches its cell by the plan's width, and to the owner of the cell it
  // has moved into. Then the pass over the points in key order, its own computed.
  // Returns the particles whose sum differs from one process's (summed over the ranks)
  // and in `total` the reduced partials.
  long stage(const OneProcess& ref, std::vector<double>& total) {
    const int rank = world_rank();
    NeighbourGrid grid(tank, kernel.support(), pad);
    std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
    for (std::size_t i = 0; i < own.size(); ++i) {
      const int cell = grid.cell_of(Vec(own.r[0][i], own.r[1][i]));
      const auto [first, last] = plan.receivers(cell);
      for (const int* r = first; r != last; ++r)
        if (*r != rank)
          own.add_row(outgoing[*r], i);
      if (plan.owner(cell) != rank && std::find(first, last, plan.owner(cell)) == last)
        own.add_row(outgoing[plan.owner(cell)], i);
    }
    const Particles halo = Particles::from_rows(exchange_rows(outgoing, 4));
    Particles local = own;
    std::vector<std::int32_t> local_home = home;
    for (std::size_t i = 0; i < halo.size(); ++i) {
      local.add(halo.id[i], halo.key[i], halo.r[0][i], halo.r[1][i]);
      local_home.push_back(-1);
    }
    const std::vector<std::int32_t> order = key_order(local.key);
    local = local.permuted(order);
    std::vector<std::int32_t> ordered_home;
    for (std::int32_t i : order)
      ordered_home.push_back(local_home[i]);
    grid.build(local.view(), local.size());
    const std::vector<int> tiles = partition.tiles_of(rank);
    const Pass pass = kernel_sums(grid, local, HomeTiles{ordered_home.data(), &tiles});
    long mismatches = 0, visited = 0;
    for (std::size_t i = 0; i < local.size(); ++i) {
      if (ordered_home[i] < 0)
        continue;
      ++visited;
      if (!(pass.sum[i] == ref.sum_by_id[local.id[i]]))
        ++mismatches;
    }
    CHECK(sum_over_ranks(visited) == particle_count); // each particle summed by one rank
    total = sum_over_tiles(tiles, pass.partials, 2, grid.tile_count());
    return sum_over_ranks(mismatches);
  }
  // Each particle to the rank that owns its cell now, arriving in key order.
  long migrate() {
    std::vector<std::vector<double>> leaving(static_cast<std::size_t>(world_size()));
    long migrated = 0;
    for (std::size_t i = 0; i < own.size(); ++i) {
      const int to = plan.owner_of(Vec(own.r[0][i], own.r[1][i]));
      migrated += to != world_rank();
      own.add_row(leaving[static_cast<std::size_t>(to)], i);
    }
    own = Particles::from_rows(exchange_rows(leaving, 4));
    own = own.permuted(key_order(own.key));
    return sum_over_ranks(migrated);
  }
};

void move(Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec x = moved(p.id[i], Vec(p.r[0][i], p.r[1][i]));
    p.r[0][i] = x[0];
    p.r[1][i] = x[1];
  }
}

} // namespace

TEST_CASE(
    "A pass cut among the ranks is bitwise one process's, within a step and after migration") {
  const int rank = world_rank();
  OneProcess one;
  for (long i = 0; i < particle_count; ++i) {
    const Vec x = start(i);
    one.all.add(i, static_cast<std::uint64_t>(i), x[0], x[1]);
  }
  const NeighbourGrid layout(tank, kernel.support(), pad);
  std::vector<double> cost(static_cast<std::size_t>(layout.tile_count()), 0.0);
  for (std::int32_t t : tiles_of_cells(layout, one.all))
    cost[t] += 1.0;
  const TilePartition partition(layout.tiles_per_axis(), cost, world_size());
  const HaloPlan plan(layout, partition, NeighbourGrid::block_radius + 1);
  INFO("rank " << rank << " of " << world_size() << ", imbalance " << partition.imbalance(cost));
  // The particles in id order at first, each rank taking its own.
  Rank mine{partition, plan, {}, {}};
  for (std::size_t i = 0; i < one.all.size(); ++i)
    if (plan.owner_of(Vec(one.all.r[0][i], one.all.r[1][i])) == rank)
      mine.own.add(one.all.id[i], one.all.key[i], one.all.r[0][i], one.all.r[1][i]);

  // A step: a stage where the step starts, then one after everyone moved by up to half
  // a cell along each axis (a rank keeps its particles through the step).
  std::vector<double> total;
  one.start_step();
  mine.start_step();
  one.stage();
  CHECK(mine.stage(one, total) == 0);
  CHECK(total == one.total);
  move(one.all);
  move(mine.own);
  one.stage();
  CHECK(mine.stage(one, total) == 0);
  CHECK(total == one.total);

  // Its end: each particle to the rank of its cell, keeping its key; none lost, none
  // doubled, each where it belongs; the test moved some. Then the next step's start.
  CHECK(mine.migrate() > 10); // 29 with 2 ranks
  long ids = 0, foreign = 0;
  for (std::size_t i = 0; i < mine.own.size(); ++i) {
    ids += mine.own.id[i];
    foreign += plan.owner_of(Vec(mine.own.r[0][i], mine.own.r[1][i])) != rank;
  }
  CHECK(sum_over_ranks(static_cast<long>(mine.own.size())) == particle_count);
  CHECK(sum_over_ranks(ids) == particle_count * (particle_count - 1) / 2);
  CHECK(sum_over_ranks(foreign) == 0);
  one.start_step();
  mine.start_step();
  one.stage();
  CHECK(mine.stage(one, total) == 0);
  CHECK(total == one.total);
}
