// Tile partials gathered to rank 0, summed in tile order, broadcast.
#include "tile_reduction.hpp"

#include "mpi_session.hpp"
#include "neighbours/parallel.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace dsph::decomposition {

namespace {

// A wrong set of tiles found on rank 0 alone: the other ranks wait in the broadcast, so
// the whole job ends here rather than hanging.
[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "deltasph: sum_over_tiles: %s\n", what.c_str());
  abort_all(1);
}

} // namespace

std::vector<double> sum_over_tiles(const std::vector<int>& tiles,
                                   const std::vector<double>& partials, std::size_t slots,
                                   int tile_count) {
  if (partials.size() != tiles.size() * slots)
    throw std::invalid_argument("sum_over_tiles: " + std::to_string(partials.size()) +
                                " partials for " + std::to_string(tiles.size()) + " tiles of " +
                                std::to_string(slots) + " slots");
  const int ranks = world_size(), rank = world_rank();
  const int mine = static_cast<int>(tiles.size());
  const std::vector<int> count = gather_counts_to_first(mine);
  std::vector<int> offset(ranks);
  std::vector<int> all_tiles;
  std::vector<double> all_partials;
  std::vector<int> value_count(ranks), value_offset(ranks);
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < ranks; ++r) {
      offset[r] = total;
      value_count[r] = count[r] * static_cast<int>(slots);
      value_offset[r] = total * static_cast<int>(slots);
      total += count[r];
    }
    if (total != tile_count)
      fail("the ranks hold " + std::to_string(total) + " tiles of " + std::to_string(tile_count));
    all_tiles.resize(static_cast<std::size_t>(total));
    all_partials.resize(static_cast<std::size_t>(total) * slots);
  }
  gather_to_first(tiles.data(), mine, all_tiles.data(), count, offset);
  gather_to_first(partials.data(), static_cast<int>(partials.size()), all_partials.data(),
                  value_count, value_offset);
  std::vector<double> total(slots, 0.0);
  if (rank == 0) {
    std::vector<double> in_order(static_cast<std::size_t>(tile_count) * slots, 0.0);
    std::vector<char> seen(static_cast<std::size_t>(tile_count), 0);
    for (std::size_t k = 0; k < all_tiles.size(); ++k) {
      const int t = all_tiles[k];
      if (t < 0 || t >= tile_count || seen[t]++)
        fail("tile " + std::to_string(t) + " is out of range or given twice");
      std::copy(all_partials.begin() + static_cast<std::ptrdiff_t>(k * slots),
                all_partials.begin() + static_cast<std::ptrdiff_t>((k + 1) * slots),
                in_order.begin() +
                    static_cast<std::ptrdiff_t>(t) * static_cast<std::ptrdiff_t>(slots));
    }
    total = sum_in_order(in_order, slots);
  }
  broadcast_from_first(total.data(), static_cast<int>(slots));
  return total;
}

} // namespace dsph::decomposition
