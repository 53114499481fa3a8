// A cell-linked grid over one set of points, with cells of at least half the
// kernel support, for finding every point within the support of a query point.
#pragma once

#include "base/dimension.hpp"
#include "base/domain.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace dsph {

class NeighbourGrid {
public:
  // Cells span at least support / block_radius, so the neighbours of a point lie in
  // the (2 block_radius + 1)^2 cells around its own: 25 cells of side h hold about
  // 100 candidates for 50 neighbours at h/dx = 2, against 144 for 9 cells of side 2h.
  static constexpr int block_radius = 2;

  // Cell layout for the given domain and support radius. Along periodic axes the
  // cells tile the period exactly (at least 3 supports); along open axes they cover
  // [lo - pad, hi + pad] so that ghost points outside the tank are found too.
  NeighbourGrid(const Domain& domain, double support, double pad = 0.0);

  // Sorts the points into cells (counting sort, deterministic).
  void build(const PerAxis<const double*>& r, std::size_t n);

  std::size_t cell_count() const { return cell_start_.size() - 1; }
  // Positions in sorted() of the points of cell c: [first, last).
  std::pair<std::int32_t, std::int32_t> cell_range(int c) const {
    return {cell_start_[c], cell_start_[c + 1]};
  }
  // Calls f(c, shift_x, shift_y) for each cell of the 3x3 block around `cell` that
  // exists, with the shift that brings its points next to `cell` across a periodic side
  // (r_i - r_j = (x_i - x_j) - shift).
  template <class F> void for_each_block_cell(int cell, F&& f) const;
  // The same cells in the same order, as runs of consecutive cells of one row that
  // share a shift: f(first, last, shift_x, shift_y) with [first, last) positions in
  // sorted(). A row gives one run, or two where it wraps across a periodic side.
  template <class F> void for_each_block_run(int cell, F&& f) const;
  std::int32_t cell_of(const Vec& x) const;
  PerAxis<int> cells_per_axis() const { return ncell_; }

  // The cells in square tiles of tile_side cells a side, numbered row by row (the last
  // tile of a row or a column may be narrower): the unit of the fixed-order sums of a
  // pass (neighbour_loop.hpp) and of a decomposition into boxes of tiles.
  static constexpr int tile_side = 8;
  PerAxis<int> tiles_per_axis() const {
    return {(ncell_[0] + tile_side - 1) / tile_side, (ncell_[1] + tile_side - 1) / tile_side};
  }
  int tile_count() const { return tiles_per_axis()[0] * tiles_per_axis()[1]; }
  int tile_of(int cell) const {
    return (cell / ncell_[0]) / tile_side * tiles_per_axis()[0] + (cell % ncell_[0]) / tile_side;
  }
  // The points in tiles [0, t), for t = 0 .. tile_count(): the work of a pass's tiles.
  const std::vector<std::int64_t>& points_before_tile() const { return points_before_tile_; }
  // Calls f(c) for each cell c of the tile, row by row.
  template <class F> void for_each_tile_cell(int tile, F&& f) const;
  // Point indices sorted by cell: the permutation that orders points by cell.
  const std::vector<std::int32_t>& sorted() const { return sorted_; }

  // Calls f(j, d, r2) for every point j with 0 < |d|^2 < support^2, where
  // d = x - r_j across periodic sides as in for_each_block_cell. x must lie in the
  // grid's domain (wrapped). The order is fixed by the grid.
  template <class F>
  void for_each_neighbour(const Vec& x, const PerAxis<const double*>& r, F&& f) const;

  const Domain& domain() const { return domain_; }
  std::size_t memory_bytes() const {
    return (cell_start_.capacity() + sorted_.capacity() + cell_index_.capacity() +
            fill_.capacity()) *
               sizeof(std::int32_t) +
           points_before_tile_.capacity() * sizeof(std::int64_t);
  }
  double support() const { return support_; }
  // How many times build() has run: a pass's results over the points are stale once
  // this moves on.
  long builds() const { return builds_; }

private:
  Domain domain_;
  double support_;
  double support2_;
  PerAxis<double> origin_{};
  PerAxis<double> inv_cell_{};
  PerAxis<int> ncell_{};
  std::vector<std::int32_t> cell_start_;
  std::vector<std::int32_t> sorted_;
  std::vector<std::int32_t> cell_index_;
  std::vector<std::int32_t> fill_;
  std::vector<std::int64_t> points_before_tile_;
  long builds_ = 0;

  int axis_cell(int a, double x) const;
  // Calls f(first, last, shift_x, shift_y) for each span [first, last) of consecutive
  // cells of one row of the block around `cell`, in the order of for_each_block_cell.
  template <class F> void for_each_block_span(int cell, F&& f) const;
};

static_assert(dim == 2, "NeighbourGrid::for_each_neighbour is written for 2D");

template <class F> void NeighbourGrid::for_each_block_span(int cell, F&& f) const {
  const int nx = ncell_[0];
  const int cx = cell % nx;
  const int cy = cell / nx;
  for (int oy = -block_radius; oy <= block_radius; ++oy) {
    int ny = cy + oy;
    double sy = 0.0;
    if (ny < 0 || ny >= ncell_[1]) {
      if (!domain_.periodic[1])
        continue;
      sy = ny < 0 ? -domain_.length(1) : domain_.length(1);
      ny = (ny + ncell_[1]) % ncell_[1];
    }
    const int row = ny * nx;
    const int lo = cx - block_radius;
    const int hi = cx + block_radius; // inclusive; a periodic row has at least 6 cells
    if (!domain_.periodic[0]) {
      f(row + std::max(lo, 0), row + std::min(hi, nx - 1) + 1, 0.0, sy);
      continue;
    }
    if (lo < 0) // cells lo + nx .. nx - 1, seen across the low side
      f(row + lo + nx, row + nx, -domain_.length(0), sy);
    f(row + std::max(lo, 0), row + std::min(hi, nx - 1) + 1, 0.0, sy);
    if (hi >= nx) // cells 0 .. hi - nx, seen across the high side
      f(row, row + hi - nx + 1, domain_.length(0), sy);
  }
}

template <class F> void NeighbourGrid::for_each_tile_cell(int tile, F&& f) const {
  const int tx = tiles_per_axis()[0];
  const int x0 = tile % tx * tile_side, y0 = tile / tx * tile_side;
  const int x1 = std::min(x0 + tile_side, ncell_[0]), y1 = std::min(y0 + tile_side, ncell_[1]);
  for (int cy = y0; cy < y1; ++cy)
    for (int cx = x0; cx < x1; ++cx)
      f(cy * ncell_[0] + cx);
}

template <class F> void NeighbourGrid::for_each_block_cell(int cell, F&& f) const {
  for_each_block_span(cell, [&](int first, int last, double sx, double sy) {
    for (int c = first; c < last; ++c)
      f(c, sx, sy);
  });
}

template <class F> void NeighbourGrid::for_each_block_run(int cell, F&& f) const {
  for_each_block_span(cell, [&](int first, int last, double sx, double sy) {
    f(cell_start_[first], cell_start_[last], sx, sy);
  });
}

template <class F>
void NeighbourGrid::for_each_neighbour(const Vec& x, const PerAxis<const double*>& r, F&& f) const {
  for_each_block_cell(cell_of(x), [&](int c, double sx, double sy) {
    const std::int32_t end = cell_start_[c + 1];
    for (std::int32_t k = cell_start_[c]; k < end; ++k) {
      const std::int32_t j = sorted_[k];
      const Vec d((x[0] - r[0][j]) - sx, (x[1] - r[1][j]) - sy);
      const double r2 = d.squaredNorm();
      if (r2 < support2_ && r2 > 0.0)
        f(j, d, r2);
    }
  });
}

} // namespace dsph
