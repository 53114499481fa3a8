// Gathering a block of cells and filtering it down to the neighbours of a point.
#include "neighbour_loop.hpp"

#include "instruction_set.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dsph {

namespace {

[[gnu::always_inline]] inline void displacements(double xi, double yi, const double* __restrict bx,
                                                 const double* __restrict by, double sx, double sy,
                                                 std::size_t begin, std::size_t end,
                                                 double* __restrict tx, double* __restrict ty,
                                                 double* __restrict t2) {
  for (std::size_t k = begin; k < end; ++k) {
    const double ex = (xi - bx[k]) - sx;
    const double ey = (yi - by[k]) - sy;
    tx[k] = ex;
    ty[k] = ey;
    t2[k] = ex * ex + ey * ey;
  }
}

// The bits of the slots k of [0, m) that are neighbours: 0 < t2[k] < support2 and, with
// Sided, ex[k] nx[k] + ey[k] ny[k] > c[k]; one word per 64 slots. With SSE2 two slots
// are tested at once, so the arrays are read up to the next even slot (padded).
template <bool Sided>
[[gnu::always_inline]] inline void
hit_mask(std::size_t m, double support2, const double* t2, const double* ex, const double* ey,
         const double* nx, const double* ny, const double* c, std::uint64_t* mask) {
  for (std::size_t base = 0, w = 0; base < m; base += 64, ++w) {
    const std::size_t count = std::min<std::size_t>(64, m - base);
    std::uint64_t bits = 0;
#if defined(__SSE2__)
    const __m128d s2 = _mm_set1_pd(support2);
    const __m128d zero = _mm_setzero_pd();
    for (std::size_t b = 0; b < count; b += 2) {
      const std::size_t k = base + b;
      const __m128d r2 = _mm_loadu_pd(t2 + k);
      __m128d in = _mm_and_pd(_mm_cmplt_pd(r2, s2), _mm_cmpgt_pd(r2, zero));
      if constexpr (Sided) {
        const __m128d side = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(ex + k), _mm_loadu_pd(nx + k)),
                                        _mm_mul_pd(_mm_loadu_pd(ey + k), _mm_loadu_pd(ny + k)));
        in = _mm_and_pd(in, _mm_cmpgt_pd(side, _mm_loadu_pd(c + k)));
      }
      bits |= static_cast<std::uint64_t>(_mm_movemask_pd(in)) << b;
    }
    if (count < 64)
      bits &= (std::uint64_t{1} << count) - 1;
#else
    for (std::size_t b = 0; b < count; ++b) {
      const std::size_t k = base + b;
      bool in = t2[k] < support2 && t2[k] > 0.0;
      if constexpr (Sided)
        in = in && ex[k] * nx[k] + ey[k] * ny[k] > c[k];
      bits |= static_cast<std::uint64_t>(in) << b;
    }
#endif
    mask[w] = bits;
  }
}

// The slots of the set bits of `mask`, ascending, into `slot`; returns their number.
[[gnu::always_inline]] inline std::size_t slots_of(const std::uint64_t* mask, std::size_t words,
                                                   std::int32_t* slot) {
  std::size_t n = 0;
  for (std::size_t w = 0; w < words; ++w)
    for (std::uint64_t bits = mask[w]; bits != 0; bits &= bits - 1)
      slot[n++] =
          static_cast<std::int32_t>(64 * w + static_cast<std::size_t>(__builtin_ctzll(bits)));
  return n;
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
    if (index.size() < need + 1) { // one slot spare: hit_mask reads slots in pairs
      const std::size_t cap = 2 * need + 2;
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
  if (dx.size() < size + 1) { // one slot spare: hit_mask reads slots in pairs
    dx.resize(size + 1);
    dy.resize(size + 1);
    r2.resize(size + 1);
  }
  if (out.slot.size() < size)
    out.slot.resize(size);
  if (out.mask.size() < mask_words())
    out.mask.resize(mask_words());
  out.j = index.data();
  out.dx = dx.data();
  out.dy = dy.data();
  out.r2 = r2.data();
}

void CellBlock::neighbours_of(double xi, double yi, double support2, NeighbourList& out) const {
  make_room(out);
  in_chosen_instruction_set([&]() __attribute__((always_inline)) {
    // Two loops: the distances vectorise; the compaction then appends without branches
    // (the slot is always written, the count moves on a hit).
    std::size_t begin = 0;
    for (const Run& run : runs) {
      displacements(xi, yi, x.data(), y.data(), run.shift_x, run.shift_y, begin, run.end, dx.data(),
                    dy.data(), r2.data());
      begin = run.end;
    }
    // Then one bit per slot, and the slots of the bits: the list in ascending slots.
    if (sided)
      hit_mask<true>(size, support2, r2.data(), dx.data(), dy.data(), normal_x.data(),
                     normal_y.data(), plane.data(), out.mask.data());
    else
      hit_mask<false>(size, support2, r2.data(), nullptr, nullptr, nullptr, nullptr, nullptr,
                      out.mask.data());
    out.size = slots_of(out.mask.data(), mask_words(), out.slot.data());
  });
}

void CellBlock::mark(const NeighbourList& list, std::size_t words, std::uint64_t* mask) {
  std::copy_n(list.mask.data(), words, mask);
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
