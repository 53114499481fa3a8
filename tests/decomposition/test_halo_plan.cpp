// The halo against brute force: every particle within the kernel support of a rank's
// particles is its own or in its halo, across a periodic side, also after the particles
// moved by up to a cell with the halo's extra cell.
#include "decomposition/halo_plan.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace dsph;
using namespace dsph::decomposition;

namespace {

struct Cloud {
  PerAxis<std::vector<double>> r;
  PerAxis<const double*> view() const { return {r[0].data(), r[1].data()}; }
  std::size_t size() const { return r[0].size(); }
};

Cloud random_cloud(const Domain& d, int n, unsigned seed) {
  std::mt19937 rng(seed);
  Cloud c;
  for (int a = 0; a < dim; ++a) {
    std::uniform_real_distribution<double> u(d.lo[a], d.hi[a]);
    for (int k = 0; k < n; ++k)
      c.r[a].push_back(u(rng));
  }
  return c;
}

// The particles per tile: the cost the run will cut by.
std::vector<double> particles_per_tile(const NeighbourGrid& grid, const Cloud& c) {
  std::vector<double> cost(static_cast<std::size_t>(grid.tile_count()), 0.0);
  for (std::size_t i = 0; i < c.size(); ++i)
    cost[grid.tile_of(grid.cell_of(Vec(c.r[0][i], c.r[1][i])))] += 1.0;
  return cost;
}

// Pairs (i owned by rank r, j within the support of i, j neither r's nor in r's halo),
// with the owners and the halo taken at `placed` and the pairs at `now`.
long missing_neighbours(const Domain& d, double support, const NeighbourGrid& grid,
                        const HaloPlan& plan, int ranks, const Cloud& placed, const Cloud& now) {
  long missing = 0;
  const std::size_t n = placed.size();
  std::vector<int> owner(n);
  for (std::size_t i = 0; i < n; ++i)
    owner[i] = plan.owner_of(Vec(placed.r[0][i], placed.r[1][i]));
  for (int rank = 0; rank < ranks; ++rank) {
    std::vector<char> held(n, 0);
    for (std::size_t j = 0; j < n; ++j) {
      const int cell = grid.cell_of(Vec(placed.r[0][j], placed.r[1][j]));
      const auto [first, last] = plan.receivers(cell);
      const bool in_halo = std::find(first, last, rank) != last;
      CHECK(!(in_halo && owner[j] == rank)); // a rank's own cells are not its halo
      held[j] = owner[j] == rank || in_halo;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (owner[i] != rank)
        continue;
      for (std::size_t j = 0; j < n; ++j) {
        const double dx = d.displacement(0, now.r[0][i], now.r[0][j]);
        const double dy = d.displacement(1, now.r[1][i], now.r[1][j]);
        if (dx * dx + dy * dy < support * support && !held[j])
          ++missing;
      }
    }
  }
  return missing;
}

} // namespace

TEST_CASE("A rank's halo holds every neighbour of its particles, across a periodic side") {
  const Domain d{{0.0, 0.0}, {3.0, 1.0}, {true, false}};
  const double support = 0.05;
  const NeighbourGrid grid(d, support, 2 * support);
  const Cloud cloud = random_cloud(d, 5000, 11);
  const std::vector<double> cost = particles_per_tile(grid, cloud);
  for (int ranks : {2, 3, 5}) {
    const TilePartition partition(grid.tiles_per_axis(), cost, ranks);
    const HaloPlan plan(grid, partition, NeighbourGrid::block_radius);
    INFO(ranks << " ranks");
    CHECK(missing_neighbours(d, support, grid, plan, ranks, cloud, cloud) == 0);
  }
}

TEST_CASE("One more cell of halo covers particles that moved by up to a cell") {
  const Domain d{{0.0, 0.0}, {3.0, 1.0}, {true, false}};
  const double support = 0.05, cell = support / NeighbourGrid::block_radius;
  const NeighbourGrid grid(d, support, 2 * support);
  const Cloud placed = random_cloud(d, 5000, 12);
  Cloud moved = placed;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> step(-0.49 * cell, 0.49 * cell); // |step| < a cell
  for (int a = 0; a < dim; ++a)
    for (double& x : moved.r[a])
      x = d.wrap(a, x + step(rng));
  const TilePartition partition(grid.tiles_per_axis(), particles_per_tile(grid, placed), 4);
  const HaloPlan wide(grid, partition, NeighbourGrid::block_radius + 1);
  CHECK(missing_neighbours(d, support, grid, wide, 4, placed, moved) == 0);
  // The bare width misses some: the extra cell is what holds them.
  const HaloPlan bare(grid, partition, NeighbourGrid::block_radius);
  CHECK(missing_neighbours(d, support, grid, bare, 4, placed, moved) > 0);
}
