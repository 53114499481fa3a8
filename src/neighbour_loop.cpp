// Gathering a block of cells and filtering it down to the neighbours of a point.
#include "neighbour_loop.hpp"

namespace dsph {

namespace {

void displacements(double xi, double yi, const double* __restrict bx, const double* __restrict by,
                   const double* __restrict sx, const double* __restrict sy, std::size_t m,
                   double* __restrict tx, double* __restrict ty, double* __restrict t2) {
  for (std::size_t k = 0; k < m; ++k) {
    const double ex = (xi - bx[k]) - sx[k];
    const double ey = (yi - by[k]) - sy[k];
    tx[k] = ex;
    ty[k] = ey;
    t2[k] = ex * ex + ey * ey;
  }
}

} // namespace

void CellBlock::gather(const NeighbourGrid& grid, int cell, const PerAxis<const double*>& r,
                       const OtherPoints* sides) {
  size = 0;
  sided = sides != nullptr;
  grid.for_each_block_cell(cell, [&](int c, double sx, double sy) {
    const auto [first, last] = grid.cell_range(c);
    const std::size_t need = size + static_cast<std::size_t>(last - first);
    if (index.size() < need) {
      const std::size_t cap = 2 * need;
      index.resize(cap);
      x.resize(cap);
      y.resize(cap);
      shift_x.resize(cap);
      shift_y.resize(cap);
    }
    if (sided && plane.size() < index.size()) {
      normal_x.resize(index.size());
      normal_y.resize(index.size());
      plane.resize(index.size());
    }
    for (std::int32_t k = first; k < last; ++k) {
      const std::int32_t j = grid.sorted()[k];
      index[size] = j;
      x[size] = r[0][j];
      y[size] = r[1][j];
      shift_x[size] = sx;
      shift_y[size] = sy;
      if (sided) {
        normal_x[size] = sides->normal[0][j];
        normal_y[size] = sides->normal[1][j];
        plane[size] = sides->plane[j];
      }
      ++size;
    }
  });
}

void CellBlock::neighbours_of(double xi, double yi, double support2, NeighbourList& out) const {
  if (dx.size() < size) {
    dx.resize(size);
    dy.resize(size);
    r2.resize(size);
  }
  if (out.slot.size() < size)
    out.slot.resize(size);
  // Two loops: the distances vectorise; the compaction then appends without branches
  // (the slot is always written, the count moves on a hit).
  const std::size_t m = size;
  displacements(xi, yi, x.data(), y.data(), shift_x.data(), shift_y.data(), m, dx.data(), dy.data(),
                r2.data());
  const double* __restrict t2 = r2.data();
  std::int32_t* __restrict slot = out.slot.data();
  std::size_t n = 0;
  if (sided) {
    const double* __restrict ex = dx.data();
    const double* __restrict ey = dy.data();
    const double* __restrict nx = normal_x.data();
    const double* __restrict ny = normal_y.data();
    const double* __restrict c = plane.data();
    for (std::size_t k = 0; k < m; ++k) {
      slot[n] = static_cast<std::int32_t>(k);
      n += (t2[k] < support2) & (t2[k] > 0.0) & (ex[k] * nx[k] + ey[k] * ny[k] > c[k]);
    }
  } else {
    for (std::size_t k = 0; k < m; ++k) {
      slot[n] = static_cast<std::int32_t>(k);
      n += (t2[k] < support2) & (t2[k] > 0.0);
    }
  }
  out.size = n;
  out.j = index.data();
  out.dx = dx.data();
  out.dy = dy.data();
  out.r2 = r2.data();
}

} // namespace dsph
