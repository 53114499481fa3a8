// Cell layout and counting-sort construction of the neighbour grid.
#include "neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dsph {

NeighbourGrid::NeighbourGrid(const Domain& domain, double support, double pad)
    : domain_(domain), support_(support), support2_(support * support) {
  for (int a = 0; a < dim; ++a) {
    if (domain.periodic[a]) {
      if (domain.length(a) < 3.0 * support)
        throw std::invalid_argument("periodic axis " + std::to_string(a) +
                                    " is shorter than three kernel supports");
      const int n = static_cast<int>(std::floor(domain.length(a) * block_radius / support));
      ncell_[a] = n;
      origin_[a] = domain.lo[a];
      inv_cell_[a] = n / domain.length(a);
    } else {
      const double lo = domain.lo[a] - pad;
      const double span = domain.length(a) + 2.0 * pad;
      const double cell = support / block_radius;
      ncell_[a] = std::max(1, static_cast<int>(std::ceil(span / cell)));
      origin_[a] = lo;
      inv_cell_[a] = 1.0 / cell;
    }
  }
  std::size_t cells = 1;
  for (int a = 0; a < dim; ++a)
    cells *= static_cast<std::size_t>(ncell_[a]);
  cell_start_.assign(cells + 1, 0);
}

int NeighbourGrid::axis_cell(int a, double x) const {
  int c = static_cast<int>(std::floor((x - origin_[a]) * inv_cell_[a]));
  if (domain_.periodic[a]) {
    c %= ncell_[a];
    if (c < 0)
      c += ncell_[a];
    return c;
  }
  return std::clamp(c, 0, ncell_[a] - 1);
}

std::int32_t NeighbourGrid::cell_of(const Vec& x) const {
  return axis_cell(1, x[1]) * ncell_[0] + axis_cell(0, x[0]);
}

void NeighbourGrid::build(const PerAxis<const double*>& r, std::size_t n) {
  // Points of open axes outside the padded range are clamped into the edge cells;
  // they are still found, just less efficiently.
  ++builds_;
  cell_index_.resize(n);
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t c = cell_of(Vec(r[0][i], r[1][i]));
    cell_index_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c)
    cell_start_[c] += cell_start_[c - 1];
  sorted_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    sorted_[fill_[cell_index_[i]]++] = static_cast<std::int32_t>(i);
  points_before_tile_.assign(static_cast<std::size_t>(tile_count()) + 1, 0);
  const int tiles_x = tiles_per_axis()[0];
  for (int cy = 0; cy < ncell_[1]; ++cy)
    for (int cx = 0; cx < ncell_[0]; ++cx) {
      const int c = cy * ncell_[0] + cx;
      points_before_tile_[(cy / tile_side) * tiles_x + cx / tile_side + 1] +=
          cell_start_[c + 1] - cell_start_[c];
    }
  for (std::size_t t = 1; t < points_before_tile_.size(); ++t)
    points_before_tile_[t] += points_before_tile_[t - 1];
}

} // namespace dsph
