// The key that carries one process's particle order across ranks: a particle's cell and
// its place in that cell after the sort by cell. The order of the keys is the order of
// the particles in one process's sorted arrays, so a rank that holds its particles (and
// its halo's) in key order and sorts them by cell (stably, as NeighbourGrid::build does)
// visits every cell's particles in the order one process does.
#pragma once

#include "neighbours/neighbour_grid.hpp"

#include <cstdint>
#include <vector>

namespace dsph::decomposition {

// Room for 2^16 particles a cell (a few at h/dx = 2).
constexpr int key_cell_shift = 16;

// For each point of the grid's last build (by point index), cell << 16 | its place in
// its cell. The grid must hold every point of each cell it holds any of (a rank's own
// cells). Throws std::length_error for a cell of more than 2^16 points.
std::vector<std::uint64_t> order_keys(const NeighbourGrid& grid);

// The permutation that puts the keys in ascending order (keys are distinct). When the
// first `ascending` keys are in order already (a rank's own particles, sorted by cell,
// before its halo or its arrivals), only the others are sorted, and merged in.
std::vector<std::int32_t> key_order(const std::vector<std::uint64_t>& keys,
                                    std::size_t ascending = 0);

} // namespace dsph::decomposition
