// The recursive bisection: every tile owned once, boxes that tile the grid, and the
// balance of a cost gathered round a body against what the slabs' granularity allows.
#include "decomposition/tile_partition.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace dsph;
using namespace dsph::decomposition;

namespace {

// A tank's tiles with the cost of its fluid (1 a tile) and a body's ghosts and trackers
// beside it (5 more a tile in a disc of radius 4 tiles at (12, 8)).
std::vector<double> body_cost(PerAxis<int> tiles) {
  std::vector<double> cost;
  for (int ty = 0; ty < tiles[1]; ++ty)
    for (int tx = 0; tx < tiles[0]; ++tx)
      cost.push_back(1.0 + (std::hypot(tx - 12.0, ty - 8.0) < 4.0 ? 5.0 : 0.0));
  return cost;
}

} // namespace

TEST_CASE("Each tile has one owner, inside that rank's box") {
  const PerAxis<int> tiles{13, 7};
  const std::vector<double> uniform(13 * 7, 1.0);
  for (int ranks = 1; ranks <= 9; ++ranks) {
    const TilePartition p(tiles, uniform, ranks);
    REQUIRE(p.ranks() == ranks);
    int boxed = 0;
    for (int r = 0; r < ranks; ++r) {
      const TileBox& b = p.box(r);
      CHECK(b.count() > 0);
      boxed += b.count();
      for (int t : p.tiles_of(r))
        CHECK(b.contains(t % tiles[0], t / tiles[0]));
    }
    CHECK(boxed == 13 * 7); // disjoint boxes (each tile in its owner's box) that cover
    for (int t = 0; t < 13 * 7; ++t) {
      const int r = p.owner(t);
      REQUIRE(r >= 0);
      CHECK(p.box(r).contains(t % tiles[0], t / tiles[0]));
    }
  }
}

TEST_CASE("The bisection balances a cost gathered round a body") {
  const PerAxis<int> tiles{64, 16};
  const std::vector<double> cost = body_cost(tiles);
  double total = 0.0, widest_slab = 0.0;
  for (int tx = 0; tx < tiles[0]; ++tx) {
    double column = 0.0;
    for (int ty = 0; ty < tiles[1]; ++ty)
      column += cost[ty * tiles[0] + tx];
    widest_slab = std::max(widest_slab, column);
  }
  for (double c : cost)
    total += c;
  for (int ranks : {2, 3, 4, 8}) {
    const TilePartition p(tiles, cost, ranks);
    const double imbalance = p.imbalance(cost);
    // A cut misses its share by at most half a slab, a rank's box has at most
    // log2(ranks) + 1 cuts: the mean over the slab the imbalance may not exceed.
    const double levels = std::ceil(std::log2(ranks));
    const double bound = 1.0 + levels * 0.5 * widest_slab * ranks / total;
    INFO(ranks << " ranks: imbalance " << imbalance << ", bound " << bound);
    CHECK(imbalance < bound);
    CHECK(imbalance < 1.15);
  }
  // Cut by tile count alone, the body's ranks would carry far more.
  const TilePartition by_count(tiles, std::vector<double>(64 * 16, 1.0), 8);
  CHECK(by_count.imbalance(cost) > 1.3);
}

TEST_CASE("Too many ranks for the tiles are refused") {
  CHECK_THROWS_AS(TilePartition({3, 2}, std::vector<double>(6, 1.0), 7), std::invalid_argument);
  CHECK_THROWS_AS(TilePartition({3, 2}, std::vector<double>(5, 1.0), 2), std::invalid_argument);
  CHECK_NOTHROW(TilePartition({3, 2}, std::vector<double>(6, 1.0), 6));
}
