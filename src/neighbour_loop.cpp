// Gathering a block of cells and filtering it down to the neighbours of a point.
#include "neighbour_loop.hpp"

namespace dsph {

namespace {

void displacements(double xi, double yi, const double* __restrict bx, const double* __restrict by,
                   double sx, double sy, std::size_t begin, std::size_t end, double* __restrict tx,
                   double* __restrict ty, double* __restrict t2) {
  for (std::size_t k = begin; k < end; ++k) {
    const double ex = (xi - bx[k]) - sx;
    const double ey = (yi - by[k]) - sy;
    tx[k] = ex;
    ty[k] = ey;
    t2[k] = ex * ex + ey * ey;
  }
}

} // namespace

void CellBlock::gather(const NeighbourGrid& grid, int cell, const PerAxis<const double*>& r,
                       const OtherPoints* sides) {
  size = 0;
  runs.clear();
  sided = sides != nullptr;
  const std::int32_t* sorted = grid.sorted().data();
  grid.for_each_block_run(cell, [&](std::int32_t first, std::int32_t last, double sx, double sy) {
    if (first == last)
      return;
    const std::size_t need = size + static_cast<std::size_t>(last - first);
    if (index.size() < need) {
      const std::size_t cap = 2 * need;
      index.resize(cap);
      x.resize(cap);
      y.resize(cap);
    }
    if (sided && plane.size() < index.size()) {
      normal_x.resize(index.size());
      normal_y.resize(index.size());
      plane.resize(index.size());
    }
    std::int32_t* __restrict to_index = index.data() + size;
    double* __restrict to_x = x.data() + size;
    double* __restrict to_y = y.data() + size;
    const std::size_t m = static_cast<std::size_t>(last - first);
    for (std::size_t k = 0; k < m; ++k) {
      const std::int32_t j = sorted[first + static_cast<std::int32_t>(k)];
      to_index[k] = j;
      to_x[k] = r[0][j];
      to_y[k] = r[1][j];
    }
    if (sided)
      for (std::size_t k = 0; k < m; ++k) {
        const std::int32_t j = to_index[k];
        normal_x[size + k] = sides->normal[0][j];
        normal_y[size + k] = sides->normal[1][j];
        plane[size + k] = sides->plane[j];
      }
    size = need;
    if (!runs.empty() && runs.back().shift_x == sx && runs.back().shift_y == sy)
      runs.back().end = size;
    else
      runs.push_back(Run{size, sx, sy});
  });
}

void CellBlock::make_room(NeighbourList& out) const {
  if (dx.size() < size) {
    dx.resize(size);
    dy.resize(size);
    r2.resize(size);
  }
  if (out.slot.size() < size)
    out.slot.resize(size);
  out.j = index.data();
  out.dx = dx.data();
  out.dy = dy.data();
  out.r2 = r2.data();
}

void CellBlock::neighbours_of(double xi, double yi, double support2, NeighbourList& out) const {
  make_room(out);
  // Two loops: the distances vectorise; the compaction then appends without branches
  // (the slot is always written, the count moves on a hit).
  std::size_t begin = 0;
  for (const Run& run : runs) {
    displacements(xi, yi, x.data(), y.data(), run.shift_x, run.shift_y, begin, run.end, dx.data(),
                  dy.data(), r2.data());
    begin = run.end;
  }
  const std::size_t m = size;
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
}

void CellBlock::mark(const NeighbourList& list, std::size_t words, std::uint64_t* mask) {
  // The slots ascend: each word is built in a register and stored once.
  const std::int32_t* slot = list.slot.data();
  std::size_t k = 0;
  for (std::size_t w = 0; w < words; ++w) {
    std::uint64_t bits = 0;
    const auto end = static_cast<std::int32_t>(64 * (w + 1));
    for (; k < list.size && slot[k] < end; ++k)
      bits |= std::uint64_t{1} << (slot[k] % 64);
    mask[w] = bits;
  }
}

void CellBlock::listed_neighbours(double xi, double yi, const std::uint64_t* mask,
                                  NeighbourList& out) const {
  make_room(out);
  // The slots come out ascending, so the runs are walked once alongside.
  const Run* run = runs.data();
  std::size_t n = 0;
  const std::size_t words = mask_words();
  for (std::size_t w = 0; w < words; ++w) {
    for (std::uint64_t bits = mask[w]; bits != 0; bits &= bits - 1) {
      const std::size_t s = 64 * w + static_cast<std::size_t>(__builtin_ctzll(bits));
      while (s >= run->end)
        ++run;
      // As displacements() computes them, so that the pair terms are the same bits.
      const double ex = (xi - x[s]) - run->shift_x;
      const double ey = (yi - y[s]) - run->shift_y;
      dx[s] = ex;
      dy[s] = ey;
      r2[s] = ex * ex + ey * ey;
      out.slot[n++] = static_cast<std::int32_t>(s);
    }
  }
  out.size = n;
}

} // namespace dsph
