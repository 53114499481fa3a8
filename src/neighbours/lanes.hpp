// Lanes: a fixed number of doubles handled as one vector, for the pair loops that take
// several neighbours at a time. Each lane sums its own neighbours (n = l, l + width,
// ...) and the lanes are added in a fixed order at the end, so a pass gives the same
// bits with any instruction set (SSE2, AVX2, AVX-512 or none) and any thread count: the
// width is the code's, not the machine's. Written with the GCC/Clang vector extension,
// which lowers an operation on lanes to the widest registers the build's flags allow.
#pragma once

#include <cmath>
#include <cstddef>
#include <utility>

namespace dsph {

// Four lanes, in every build, so that every build gives the same bits: one AVX2 or
// AVX-512 register (the pair loops compiled for those, instruction_set.hpp), two SSE2
// registers (x86-64's baseline). A build with -DDELTASPH_LANES=2 or 8 sums in that
// many lanes instead (its results differ at round-off).
#if defined(DELTASPH_LANES)
inline constexpr int lane_width = DELTASPH_LANES;
#else
inline constexpr int lane_width = 4;
#endif
typedef double Lanes __attribute__((vector_size(8 * lane_width)));

// Lanes {f(0), f(1), ...}, built in registers (element by element stores to a Lanes in
// memory, then read as one vector, stall the load).
template <class F, std::size_t... L>
[[gnu::always_inline]] inline Lanes lanes_of_each(F&& f, std::index_sequence<L...>) {
  return Lanes{f(static_cast<int>(L))...};
}
template <class F> [[gnu::always_inline]] inline Lanes lanes_of(F&& f) {
  return lanes_of_each(f, std::make_index_sequence<lane_width>{});
}

// Lane by lane square root (correctly rounded, as std::sqrt); one sqrtpd where the
// core is built with -fno-math-errno (src/CMakeLists.txt).
[[gnu::always_inline]] inline Lanes lanes_sqrt(Lanes x) {
  Lanes r;
  for (int l = 0; l < lane_width; ++l)
    r[l] = __builtin_sqrt(x[l]);
  return r;
}

// The lanes added pairwise in a fixed order: (l0 + l1) + (l2 + l3) for four.
[[gnu::always_inline]] inline double lanes_sum(Lanes x) {
  static_assert((lane_width & (lane_width - 1)) == 0, "lanes_sum halves the lanes");
  double part[lane_width];
  for (int l = 0; l < lane_width; ++l)
    part[l] = x[l];
  for (int half = lane_width / 2; half >= 1; half /= 2)
    for (int l = 0; l < half; ++l)
      part[l] = part[2 * l] + part[2 * l + 1];
  return part[0];
}

} // namespace dsph
