// Probes: the flow read at fixed points of the tank, by Shepard interpolation over the
// fluid particles within the kernel support,
//   f(x) = sum_j f_j W(x - r_j) V_j / sum_j W(x - r_j) V_j,
// which reproduces a uniform field to round-off and a smooth one to O(h^2).
#pragma once

#include "base/case.hpp"
#include "base/dimension.hpp"
#include "bodies/solid.hpp"
#include "fluid/kernel.hpp"
#include "neighbours/neighbour_grid.hpp"

#include <limits>
#include <vector>

namespace dsph {

struct ProbeValues {
  // NaN when no fluid particle lies within the support (inside a body passing over it).
  double u = std::numeric_limits<double>::quiet_NaN();     // [m/s]
  double v = std::numeric_limits<double>::quiet_NaN();     // [m/s]
  double p = std::numeric_limits<double>::quiet_NaN();     // [Pa], background included
  double omega = std::numeric_limits<double>::quiet_NaN(); // vorticity [1/s]
};

// The fields of the fluid particles of `grid` (built over the positions r), each an
// array over those particles.
struct ProbeFields {
  PerAxis<const double*> r{}, u{};
  const double* pressure = nullptr;
  const double* volume = nullptr;
  const double* vorticity = nullptr;
};

// The Shepard interpolation of u, v, p and omega at x (wrapped along periodic axes); a
// particle at x itself counts.
ProbeValues shepard_probe(const Vec& x, const WendlandC2& kernel, const NeighbourGrid& grid,
                          const ProbeFields& fields);

// Throws InputError naming the probe and the point when a point of a case's probe lies
// inside one of the bodies at t = 0 (solids: the case's, walls included and skipped).
void check_probes(const Case& c, const std::vector<Solid>& solids);

} // namespace dsph
