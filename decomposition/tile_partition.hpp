// The tiles of the neighbour grid (NeighbourGrid::tile_side cells a side) cut into one
// box a rank by recursive coordinate bisection of their cost: what each rank owns.
#pragma once

#include "base/dimension.hpp"

#include <vector>

namespace dsph::decomposition {

// The tiles [lo, hi) along each axis.
struct TileBox {
  PerAxis<int> lo{}, hi{};

  int size(int a) const { return hi[a] - lo[a]; }
  int count() const { return size(0) * size(1); }
  bool contains(int tx, int ty) const {
    return tx >= lo[0] && tx < hi[0] && ty >= lo[1] && ty < hi[1];
  }
};

class TilePartition {
public:
  // tiles: the grid's tiles per axis; cost: one value a tile, numbered row by row (the
  // grid's tile numbers), e.g. the particles in it. Each cut goes across the longer side
  // of a box (in tiles) where the cost on its low side comes nearest to the low half's
  // share of the ranks; a box without cost is cut by tile count. Throws
  // std::invalid_argument for fewer tiles than ranks or a cost of the wrong size.
  TilePartition(PerAxis<int> tiles, const std::vector<double>& cost, int ranks);

  int ranks() const { return static_cast<int>(box_.size()); }
  const TileBox& box(int rank) const { return box_[rank]; }
  int owner(int tile) const { return owner_[tile]; }
  // The tiles of a rank in the grid's tile order (row by row).
  std::vector<int> tiles_of(int rank) const;
  // The largest rank's cost over the mean (1 for a perfect balance).
  double imbalance(const std::vector<double>& cost) const;
  PerAxis<int> tiles() const { return tiles_; }

private:
  PerAxis<int> tiles_;
  std::vector<TileBox> box_;
  std::vector<int> owner_;

  void bisect(const TileBox& box, int first_rank, int ranks, const std::vector<double>& cost);
};

} // namespace dsph::decomposition
