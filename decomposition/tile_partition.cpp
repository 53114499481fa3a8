// Recursive coordinate bisection of the tiles' cost.
#include "tile_partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dsph::decomposition {

TilePartition::TilePartition(PerAxis<int> tiles, const std::vector<double>& cost, int ranks)
    : tiles_(tiles), box_(static_cast<std::size_t>(std::max(ranks, 0))),
      owner_(static_cast<std::size_t>(tiles[0]) * tiles[1], -1) {
  const long count = static_cast<long>(tiles[0]) * tiles[1];
  if (ranks < 1 || count < ranks)
    throw std::invalid_argument("cannot cut " + std::to_string(count) + " tiles into " +
                                std::to_string(ranks) + " boxes: there must be a tile a rank");
  if (cost.size() != owner_.size())
    throw std::invalid_argument("the tile costs have " + std::to_string(cost.size()) +
                                " values for " + std::to_string(count) + " tiles");
  bisect(TileBox{{0, 0}, tiles}, 0, ranks, cost);
  for (int r = 0; r < ranks; ++r) {
    const TileBox& b = box_[r];
    for (int ty = b.lo[1]; ty < b.hi[1]; ++ty)
      for (int tx = b.lo[0]; tx < b.hi[0]; ++tx)
        owner_[static_cast<std::size_t>(ty) * tiles[0] + tx] = r;
  }
}

namespace {

// Where to cut the box across axis a, as the number of its tiles along a on the low
// side: the slab boundary whose cost below comes nearest to the low ranks' share, each
// side keeping at least a tile per rank; 0 if no cut leaves that.
int find_cut(const TileBox& box, int a, int low_ranks, int ranks, PerAxis<int> tiles,
             const std::vector<double>& cost) {
  const int b = 1 - a;
  // The cost of each slab of tiles across axis a; without any cost, their tile count.
  std::vector<double> slab(static_cast<std::size_t>(box.size(a)), 0.0);
  double total = 0.0;
  for (int k = 0; k < box.size(a); ++k) {
    for (int m = box.lo[b]; m < box.hi[b]; ++m) {
      const int tx = a == 0 ? box.lo[0] + k : m, ty = a == 0 ? m : box.lo[1] + k;
      slab[k] += cost[static_cast<std::size_t>(ty) * tiles[0] + tx];
    }
    total += slab[k];
  }
  if (!(total > 0.0)) {
    std::fill(slab.begin(), slab.end(), static_cast<double>(box.size(b)));
    total = static_cast<double>(box.count());
  }
  const double target = total * low_ranks / ranks;
  int best = 0;
  double best_gap = std::numeric_limits<double>::infinity(), below = 0.0;
  for (int k = 1; k < box.size(a); ++k) {
    below += slab[k - 1];
    if (k * box.size(b) < low_ranks || (box.size(a) - k) * box.size(b) < ranks - low_ranks)
      continue;
    const double gap = std::abs(below - target);
    if (gap < best_gap) {
      best_gap = gap;
      best = k;
    }
  }
  return best;
}

} // namespace

void TilePartition::bisect(const TileBox& box, int first_rank, int ranks,
                           const std::vector<double>& cost) {
  if (ranks == 1) {
    box_[first_rank] = box;
    return;
  }
  const int low_ranks = ranks / 2;
  // Across the longer side first, then the other.
  int a = box.size(0) >= box.size(1) ? 0 : 1;
  int cut = find_cut(box, a, low_ranks, ranks, tiles_, cost);
  if (cut == 0) {
    a = 1 - a;
    cut = find_cut(box, a, low_ranks, ranks, tiles_, cost);
  }
  if (cut == 0)
    throw std::invalid_argument("cannot cut a box of " + std::to_string(box.size(0)) + " x " +
                                std::to_string(box.size(1)) + " tiles among " +
                                std::to_string(ranks) + " ranks; use fewer ranks");
  TileBox low = box, high = box;
  low.hi[a] = high.lo[a] = box.lo[a] + cut;
  bisect(low, first_rank, low_ranks, cost);
  bisect(high, first_rank + low_ranks, ranks - low_ranks, cost);
}

std::vector<int> TilePartition::tiles_of(int rank) const {
  std::vector<int> tiles;
  for (std::size_t t = 0; t < owner_.size(); ++t)
    if (owner_[t] == rank)
      tiles.push_back(static_cast<int>(t));
  return tiles;
}

double TilePartition::imbalance(const std::vector<double>& cost) const {
  std::vector<double> per_rank(box_.size(), 0.0);
  double total = 0.0;
  for (std::size_t t = 0; t < owner_.size(); ++t) {
    per_rank[owner_[t]] += cost[t];
    total += cost[t];
  }
  double largest = 0.0;
  for (double c : per_rank)
    largest = std::max(largest, c);
  return total > 0.0 ? largest * ranks() / total : 1.0;
}

} // namespace dsph::decomposition
