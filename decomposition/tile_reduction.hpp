// A global sum whose value does not depend on the number of ranks: every tile's partial
// (neighbour_loop.hpp's tile_partials) comes to rank 0, which adds them in tile order as
// one process does (sum_in_order), and the total goes back to every rank.
#pragma once

#include <cstddef>
#include <vector>

namespace dsph::decomposition {

// tiles: this rank's tiles; partials: theirs, `slots` doubles a tile, in that order. The
// ranks' tiles together are each of [0, tile_count) once. Returns the sum over all tiles
// in tile order, the same on every rank and bitwise the same as sum_in_order over the
// partials of all tiles in one process. Collective.
std::vector<double> sum_over_tiles(const std::vector<int>& tiles,
                                   const std::vector<double>& partials, std::size_t slots,
                                   int tile_count);

} // namespace dsph::decomposition
