// Which ranks hold each cell of the neighbour grid: its owner (the rank of its tile) and
// the ranks whose halo it is in, i.e. the cells within a given width of their box.
#pragma once

#include "neighbours/neighbour_grid.hpp"
#include "tile_partition.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace dsph::decomposition {

class HaloPlan {
public:
  // A rank's halo: the cells of other ranks within `width` cells of its box, across the
  // grid's periodic sides. With width = NeighbourGrid::block_radius its particles find
  // all their neighbours among its own and its halo's (the grid's blocks reach no
  // farther); each further cell covers particles that move by up to a cell after the
  // halo was sent.
  HaloPlan(const NeighbourGrid& grid, const TilePartition& partition, int width);

  int owner(int cell) const { return owner_[cell]; }
  int owner_of(const Vec& x) const { return owner_[grid_->cell_of(x)]; }
  // The ranks other than the owner whose halo holds the cell, ascending: [first, last).
  std::pair<const int*, const int*> receivers(int cell) const {
    return {receiver_.data() + start_[cell], receiver_.data() + start_[cell + 1]};
  }
  int width() const { return width_; }

private:
  const NeighbourGrid* grid_;
  int width_;
  std::vector<int> owner_;          // of each cell
  std::vector<std::int64_t> start_; // receivers of cell c: [start_[c], start_[c + 1])
  std::vector<int> receiver_;
};

} // namespace dsph::decomposition
