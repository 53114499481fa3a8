// The rectangular tank [lo, hi] with optional periodicity per axis and open sides, and
// the minimum-image displacement between two points in it.
#pragma once

#include "dimension.hpp"

#include <array>
#include <cmath>

namespace dsph {

struct Domain {
  PerAxis<double> lo{};
  PerAxis<double> hi{};
  PerAxis<bool> periodic{};
  // The sides without a wall (an inflow or an outflow, open_boundary.hpp): open[a][end],
  // end 0 at lo[a], 1 at hi[a]. A periodic axis has none.
  PerAxis<std::array<bool, 2>> open{};

  // Whether the side at `end` of axis a is a wall.
  bool walled(int a, int end) const { return !periodic[a] && !open[a][end]; }

  double length(int a) const { return hi[a] - lo[a]; }

  // r_i - r_j along axis a, wrapped to the nearest periodic image. The wrap is
  // symmetric, so displacement(i, j) == -displacement(j, i) bit for bit.
  double displacement(int a, double xi, double xj) const {
    double d = xi - xj;
    if (periodic[a]) {
      const double L = length(a);
      if (d > 0.5 * L)
        d -= L;
      else if (d < -0.5 * L)
        d += L;
    }
    return d;
  }

  // Brings a coordinate back into [lo, hi) along a periodic axis.
  double wrap(int a, double x) const {
    if (!periodic[a])
      return x;
    const double L = length(a);
    double w = lo[a] + std::fmod(x - lo[a], L);
    if (w < lo[a])
      w += L;
    return w < hi[a] ? w : lo[a];
  }

  // What to add to x, along each periodic axis, to bring it into the box (0 along the
  // others): the shift that draws a body whose reference point is x where its fluid is.
  Vec image_shift(const Vec& x) const {
    Vec shift = Vec::Zero();
    for (int a = 0; a < dim; ++a)
      shift[a] = wrap(a, x[a]) - x[a];
    return shift;
  }
};

} // namespace dsph
