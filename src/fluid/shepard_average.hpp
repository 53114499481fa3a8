// The Shepard average of the velocity over a particle's or a point's fluid neighbours:
// <u> = sum_j u_j W_ij V_j / sum_j W_ij V_j, which the trackers move with and against
// which a particle's velocity noise is measured (vorticity.hpp).
#pragma once

#include "base/dimension.hpp"
#include "kernel.hpp"
#include "neighbours/neighbour_loop.hpp"

#include <cmath>

namespace dsph {

struct ShepardVelocity {
  Vec u = Vec::Zero(); // 0 where no neighbour has weight
  double weight = 0.0; // sum_j W_ij V_j
};

inline ShepardVelocity shepard_velocity(const WendlandC2& kernel, const NeighbourList& list,
                                        const PerAxis<const double*>& u, const double* volume) {
  ShepardVelocity s;
  double sum_x = 0.0, sum_y = 0.0;
  for (std::size_t m = 0; m < list.size; ++m) {
    const std::int32_t slot = list.slot[m];
    const std::int32_t j = list.j[slot];
    const double w = kernel.value(std::sqrt(list.r2[slot])) * volume[j];
    s.weight += w;
    sum_x += w * u[0][j];
    sum_y += w * u[1][j];
  }
  if (s.weight > 0.0)
    s.u = Vec(sum_x / s.weight, sum_y / s.weight);
  return s;
}

} // namespace dsph
