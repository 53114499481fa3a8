// The one loop over particles and their neighbours that every pass uses: cells in
// fixed chunks (deterministic sums), the block of cells around each cell gathered
// once into contiguous arrays, and for each particle the list of its neighbours.
#pragma once

#include "neighbour_grid.hpp"
#include "parallel.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace dsph {

// The neighbours of one particle, as slots into its cell block: for the n-th
// neighbour, s = slot[n], its index is j[s] and r_ij = r_i - r_j is (dx[s], dy[s]).
struct NeighbourList {
  std::vector<std::int32_t> slot;
  std::size_t size = 0;
  const std::int32_t* j = nullptr;
  const double* dx = nullptr;
  const double* dy = nullptr;
  const double* r2 = nullptr;
};

// The points of the block of cells around one cell, with the periodic shift of each
// cell, so that r_i - r_j = (x_i - x_j) - shift exactly as the grid computes it.
struct CellBlock {
  std::vector<std::int32_t> index;
  std::vector<double> x, y, shift_x, shift_y;
  std::vector<double> normal_x, normal_y, plane; // with gather(..., side) only
  std::size_t size = 0;
  bool sided = false; // neighbours only on the side of their plane (OtherPoints)
  // Scratch for the displacements of every point of the block from one particle.
  mutable std::vector<double> dx, dy, r2;

  // With `sides` (the OtherPoints), a point of the block is a neighbour of r_i only if
  // (r_i - r_j) . n_j > plane_j.
  void gather(const NeighbourGrid& grid, int cell, const PerAxis<const double*>& r,
              const struct OtherPoints* sides = nullptr);
  // Fills the neighbours of the point (xi, yi) within the support (r2 > 0).
  void neighbours_of(double xi, double yi, double support2, NeighbourList& out) const;
};

// The points of a second grid (the ghosts) that a pass visits beside the fluid;
// its grid must have the same cell layout as the fluid's. With `normal` and `plane`, a
// point j is seen only from r_i with (r_i - r_j) . n_j > plane_j (see ghost_sides()).
struct OtherPoints {
  const NeighbourGrid* grid = nullptr;
  PerAxis<const double*> r{};
  PerAxis<const double*> normal{};
  const double* plane = nullptr;
};

// Calls body(i, fluid_neighbours, ghost_neighbours, partial) for every point i of
// `grid`, cell by cell, with its neighbours among the points of `grid` and of
// `ghosts`; `partial` holds `slots` doubles, and the partial sums are added in a fixed
// order, so the result is the same for any thread count.
template <class Body>
std::vector<double> for_each_particle(const NeighbourGrid& grid, const PerAxis<const double*>& r,
                                      const OtherPoints& ghosts, std::size_t slots, Body&& body) {
  const std::ptrdiff_t cells = static_cast<std::ptrdiff_t>(grid.cell_count());
  const double support2 = grid.support() * grid.support();
  return deterministic_sum(
      cells, slots,
      [&](std::ptrdiff_t begin, std::ptrdiff_t end, double* partial) {
        // Kept per thread between chunks and passes: no allocation in a step once warm.
        thread_local CellBlock block, ghost_block;
        thread_local NeighbourList list, ghost_list;
        for (std::ptrdiff_t c = begin; c < end; ++c) {
          const auto [first, last] = grid.cell_range(static_cast<int>(c));
          if (first == last)
            continue;
          block.gather(grid, static_cast<int>(c), r);
          if (ghosts.grid)
            ghost_block.gather(*ghosts.grid, static_cast<int>(c), ghosts.r,
                               ghosts.plane ? &ghosts : nullptr);
          for (std::int32_t k = first; k < last; ++k) {
            const std::int32_t i = grid.sorted()[k];
            block.neighbours_of(r[0][i], r[1][i], support2, list);
            ghost_block.neighbours_of(r[0][i], r[1][i], support2, ghost_list);
            body(i, list, ghost_list, partial);
          }
        }
      },
      64);
}

} // namespace dsph
