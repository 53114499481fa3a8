// A neighbour list read lane_width neighbours at a time (lanes.hpp), for the pair loops.
#pragma once

#include "lanes.hpp"
#include "neighbour_loop.hpp"

#include <cstdint>

namespace dsph {

// Neighbours [k, k + lane_width) of a list: r_ij = (ex, ey), |r_ij|^2 = r2, index j.
// A lane past the list's end repeats neighbour k's index at r_ij = 0 and r2 =
// unused_r2 (> 0, within the support), so that every term stays finite, and has zero
// volume (volume()), so that a pair loop adds zeros.
struct NeighbourLanes {
  std::int32_t j[lane_width];
  std::int32_t slot[lane_width];
  bool in_list[lane_width];
  Lanes ex, ey, r2;

  [[gnu::always_inline]] NeighbourLanes(const NeighbourList& nb, std::size_t k, double unused_r2) {
    for (int l = 0; l < lane_width; ++l) {
      in_list[l] = k + l < nb.size;
      slot[l] = nb.slot[in_list[l] ? k + l : k];
      j[l] = nb.j[slot[l]];
    }
    ex = lanes_of([&](int l) { return in_list[l] ? nb.dx[slot[l]] : 0.0; });
    ey = lanes_of([&](int l) { return in_list[l] ? nb.dy[slot[l]] : 0.0; });
    r2 = lanes_of([&](int l) { return in_list[l] ? nb.r2[slot[l]] : unused_r2; });
  }
  // A neighbour's volume, zero in a lane past the list's end.
  [[gnu::always_inline]] Lanes volume(const double* V) const {
    return lanes_of([&](int l) { return in_list[l] ? V[j[l]] : 0.0; });
  }
  // values[j] of each lane's neighbour.
  [[gnu::always_inline]] Lanes of(const double* values) const {
    return lanes_of([&](int l) { return values[j[l]]; });
  }
};

} // namespace dsph
