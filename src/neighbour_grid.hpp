// A cell-linked grid over one set of points, with cells no smaller than the
// kernel support, for finding every point within the support of a query point.
#pragma once

#include "dimension.hpp"
#include "domain.hpp"

#include <cstdint>
#include <vector>

namespace dsph {

class NeighbourGrid {
public:
  // Cell layout for the given domain and support radius. Along periodic axes the
  // cells tile the period exactly (at least 3 of them); along open axes they cover
  // [lo - pad, hi + pad] so that ghost points outside the tank are found too.
  NeighbourGrid(const Domain& domain, double support, double pad = 0.0);

  // Sorts the points into cells (counting sort, deterministic).
  void build(const PerAxis<const double*>& r, std::size_t n);

  std::size_t cell_count() const { return cell_start_.size() - 1; }
  std::int32_t cell_of(const Vec& x) const;
  // Point indices sorted by cell: the permutation that orders points by cell.
  const std::vector<std::int32_t>& sorted() const { return sorted_; }

  // Calls f(j, d, r2) for every point j with 0 < |d|^2 < support^2, where
  // d = x - r_j is the minimum-image displacement. The order is fixed by the grid.
  template <class F>
  void for_each_neighbour(const Vec& x, const PerAxis<const double*>& r, F&& f) const;

  const Domain& domain() const { return domain_; }
  std::size_t memory_bytes() const {
    return (cell_start_.capacity() + sorted_.capacity() + cell_index_.capacity() +
            fill_.capacity()) *
           sizeof(std::int32_t);
  }
  double support() const { return support_; }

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

  int axis_cell(int a, double x) const;
};

static_assert(dim == 2, "NeighbourGrid::for_each_neighbour is written for 2D");

template <class F>
void NeighbourGrid::for_each_neighbour(const Vec& x, const PerAxis<const double*>& r, F&& f) const {
  const int cx = axis_cell(0, x[0]);
  const int cy = axis_cell(1, x[1]);
  for (int oy = -1; oy <= 1; ++oy) {
    int ny = cy + oy;
    if (domain_.periodic[1])
      ny = (ny + ncell_[1]) % ncell_[1];
    else if (ny < 0 || ny >= ncell_[1])
      continue;
    for (int ox = -1; ox <= 1; ++ox) {
      int nx = cx + ox;
      if (domain_.periodic[0])
        nx = (nx + ncell_[0]) % ncell_[0];
      else if (nx < 0 || nx >= ncell_[0])
        continue;
      const int c = ny * ncell_[0] + nx;
      const std::int32_t end = cell_start_[c + 1];
      for (std::int32_t k = cell_start_[c]; k < end; ++k) {
        const std::int32_t j = sorted_[k];
        Vec d;
        d[0] = domain_.displacement(0, x[0], r[0][j]);
        d[1] = domain_.displacement(1, x[1], r[1][j]);
        const double r2 = d.squaredNorm();
        if (r2 < support2_ && r2 > 0.0)
          f(j, d, r2);
      }
    }
  }
}

} // namespace dsph
