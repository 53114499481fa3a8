// The owner and the halo receivers of every cell, from the boxes of the partition.
#include "halo_plan.hpp"

#include <algorithm>
#include <stdexcept>

namespace dsph::decomposition {

namespace {

// The cell indices along one axis within `width` cells of [first, last), each once:
// wrapped along a periodic axis, cut at the ends of an open one.
std::vector<int> dilated(int first, int last, int width, int cells, bool periodic) {
  std::vector<int> index;
  if (periodic && last - first + 2 * width >= cells) {
    for (int c = 0; c < cells; ++c)
      index.push_back(c);
    return index;
  }
  for (int c = first - width; c < last + width; ++c) {
    if (periodic)
      index.push_back((c % cells + cells) % cells);
    else if (c >= 0 && c < cells)
      index.push_back(c);
  }
  return index;
}

} // namespace

HaloPlan::HaloPlan(const NeighbourGrid& grid, const TilePartition& partition, int width)
    : grid_(&grid), width_(width) {
  const PerAxis<int> cells = grid.cells_per_axis();
  if (partition.tiles() != grid.tiles_per_axis())
    throw std::invalid_argument("the partition is of another grid's tiles");
  const std::size_t count = static_cast<std::size_t>(cells[0]) * cells[1];
  owner_.resize(count);
  for (std::size_t c = 0; c < count; ++c)
    owner_[c] = partition.owner(grid.tile_of(static_cast<int>(c)));
  // Each rank's dilated box, visited twice: to count the receivers of each cell, then to
  // list them (ranks in ascending order).
  std::vector<std::int64_t> filled(count + 1, 0);
  auto visit = [&](auto&& add) {
    for (int r = 0; r < partition.ranks(); ++r) {
      const TileBox& box = partition.box(r);
      PerAxis<std::vector<int>> index;
      for (int a = 0; a < dim; ++a)
        index[a] = dilated(box.lo[a] * NeighbourGrid::tile_side,
                           std::min(box.hi[a] * NeighbourGrid::tile_side, cells[a]), width,
                           cells[a], grid.domain().periodic[a]);
      for (int cy : index[1])
        for (int cx : index[0]) {
          const std::size_t c = static_cast<std::size_t>(cy) * cells[0] + cx;
          if (owner_[c] != r)
            add(c, r);
        }
    }
  };
  visit([&](std::size_t c, int) { ++filled[c + 1]; });
  for (std::size_t c = 0; c < count; ++c)
    filled[c + 1] += filled[c];
  start_ = filled;
  receiver_.resize(static_cast<std::size_t>(start_[count]));
  visit([&](std::size_t c, int r) { receiver_[static_cast<std::size_t>(filled[c]++)] = r; });
}

} // namespace dsph::decomposition
