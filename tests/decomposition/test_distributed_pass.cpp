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
#include "kernel.hpp"
#include "neighbour_loop.hpp"

#include <catch2/catch.hpp>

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
Pass kernel_sums(const NeighbourGrid& grid, const Particles& p, const std::vector<int>* tiles) {
  Pass pass;
  pass.sum.assign(p.size(), std::numeric_limits<double>::quiet_NaN());
  pass.partials = tile_partials(
      grid, p.view(), OtherPoints{}, nullptr, NeighbourLists::Use::search, 2, tiles,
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

// One process: sorted by cell (stably, from its current order) and the pass; the sums
// by particle id and the total in tile order.
struct Reference {
  std::vector<double> sum_by_id;
  std::vector<double> total;
};
Reference one_process(Particles& all) {
  NeighbourGrid grid(tank, kernel.support(), pad);
  grid.build(all.view(), all.size());
  all = all.permuted(grid.sorted()); // the step's sort by cell
  grid.build(all.view(), all.size());
  const Pass pass = kernel_sums(grid, all, nullptr);
  Reference ref;
  ref.sum_by_id.resize(particle_count);
  for (std::size_t i = 0; i < all.size(); ++i)
    ref.sum_by_id[all.id[i]] = pass.sum[i];
  ref.total = sum_in_order(pass.partials, 2);
  return ref;
}

// This rank: its particles (in key order) sorted by cell and given their new keys, its
// halo received in key order, the pass over its tiles. Returns the particles whose sum
// differs from one process's, summed over the ranks; `total` the reduced tile partials.
long distributed_mismatches(Particles& own, const TilePartition& partition, const HaloPlan& plan,
                            const Reference& ref, std::vector<double>& total) {
  const int rank = world_rank();
  NeighbourGrid grid(tank, kernel.support(), pad);
  grid.build(own.view(), own.size());
  own.key = order_keys(grid);
  own = own.permuted(grid.sorted());
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
  for (std::size_t i = 0; i < own.size(); ++i) {
    const auto [first, last] = plan.receivers(grid.cell_of(Vec(own.r[0][i], own.r[1][i])));
    for (const int* r = first; r != last; ++r)
      own.add_row(outgoing[*r], i);
  }
  Particles local = own;
  const Particles halo = Particles::from_rows(exchange_rows(outgoing, 4));
  for (std::size_t i = 0; i < halo.size(); ++i)
    local.add(halo.id[i], halo.key[i], halo.r[0][i], halo.r[1][i]);
  local = local.permuted(key_order(local.key));
  grid.build(local.view(), local.size());
  const std::vector<int> tiles = partition.tiles_of(rank);
  const Pass pass = kernel_sums(grid, local, &tiles);
  long mismatches = 0, visited = 0;
  for (std::size_t i = 0; i < local.size(); ++i) {
    if (plan.owner_of(Vec(local.r[0][i], local.r[1][i])) != rank)
      continue;
    ++visited;
    if (!(pass.sum[i] == ref.sum_by_id[local.id[i]]))
      ++mismatches;
  }
  CHECK(sum_over_ranks(visited) == particle_count); // each particle summed by one rank
  total = sum_over_tiles(tiles, pass.partials, 2, grid.tile_count());
  return sum_over_ranks(mismatches);
}

} // namespace

TEST_CASE("A pass cut among the ranks is bitwise one process's, before and after migration") {
  const int rank = world_rank();
  Particles all;
  for (long i = 0; i < particle_count; ++i) {
    const Vec x = start(i);
    all.add(i, static_cast<std::uint64_t>(i), x[0], x[1]);
  }
  const NeighbourGrid layout(tank, kernel.support(), pad);
  std::vector<double> cost(static_cast<std::size_t>(layout.tile_count()), 0.0);
  for (std::size_t i = 0; i < all.size(); ++i)
    cost[layout.tile_of(layout.cell_of(Vec(all.r[0][i], all.r[1][i])))] += 1.0;
  const TilePartition partition(layout.tiles_per_axis(), cost, world_size());
  const HaloPlan plan(layout, partition, NeighbourGrid::block_radius + 1);
  INFO("rank " << rank << " of " << world_size() << ", imbalance " << partition.imbalance(cost));

  // Step 1: the particles in id order, each rank taking its own.
  Particles own;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (plan.owner_of(Vec(all.r[0][i], all.r[1][i])) == rank)
      own.add(all.id[i], all.key[i], all.r[0][i], all.r[1][i]);
  const Reference first = one_process(all);
  std::vector<double> total;
  CHECK(distributed_mismatches(own, partition, plan, first, total) == 0);
  CHECK(total == first.total);

  // Step 2: everyone moves; the particles go to the rank that now owns their cell and
  // keep their key (their place in step 1's sorted order).
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Vec x = moved(all.id[i], Vec(all.r[0][i], all.r[1][i]));
    all.r[0][i] = x[0];
    all.r[1][i] = x[1];
  }
  std::vector<std::vector<double>> leaving(static_cast<std::size_t>(world_size()));
  long migrated = 0;
  for (std::size_t i = 0; i < own.size(); ++i) {
    const Vec x = moved(own.id[i], Vec(own.r[0][i], own.r[1][i]));
    own.r[0][i] = x[0];
    own.r[1][i] = x[1];
    const int to = plan.owner_of(x);
    migrated += to != rank;
    own.add_row(leaving[static_cast<std::size_t>(to)], i);
  }
  Particles arrived = Particles::from_rows(exchange_rows(leaving, 4));
  arrived = arrived.permuted(key_order(arrived.key));
  long ids = 0, foreign = 0;
  for (std::size_t i = 0; i < arrived.size(); ++i) {
    ids += arrived.id[i];
    foreign += plan.owner_of(Vec(arrived.r[0][i], arrived.r[1][i])) != rank;
  }
  // None lost, none doubled, each where it belongs; and the test moved some.
  CHECK(sum_over_ranks(static_cast<long>(arrived.size())) == particle_count);
  CHECK(sum_over_ranks(ids) == particle_count * (particle_count - 1) / 2);
  CHECK(sum_over_ranks(foreign) == 0);
  CHECK(sum_over_ranks(migrated) > 10); // 29 with 2 ranks
  const Reference second = one_process(all);
  CHECK(distributed_mismatches(arrived, partition, plan, second, total) == 0);
  CHECK(total == second.total);
}
