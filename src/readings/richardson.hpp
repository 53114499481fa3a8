// The observed order of convergence and the Richardson extrapolation of a figure computed
// at three resolutions N1 < N2 < N3 (D/dx; the spacing falls as 1/N), for refinement
// ratios that may differ (as in Celik et al. 2008, "Procedure for estimation and
// reporting of uncertainty due to discretization in CFD applications", J. Fluids Eng.
// 130, 078001). With f = f* + C N^-p exactly, e21 = f2 - f1 and e32 = f3 - f2, the ratios
// r21 = N2 / N1 and r32 = N3 / N2 give
//   e21 / e32 = (r21^p - 1) r32^p / (r32^p - 1),
// whose right side rises monotonically from ln r21 / ln r32 at p -> 0; p is its root,
// found by bisection, and f* = (r32^p f3 - f2) / (r32^p - 1).
#pragma once

#include <cmath>
#include <limits>

namespace dsph {

struct Extrapolation {
  // NaN where the three do not converge monotonically (the figure oscillates with the
  // resolution, or its changes do not shrink), where two of them are equal, or where
  // the resolutions do not increase.
  double order = std::numeric_limits<double>::quiet_NaN();
  double estimate = std::numeric_limits<double>::quiet_NaN();
};

inline Extrapolation richardson(double N1, double f1, double N2, double f2, double N3, double f3) {
  Extrapolation x;
  const double e21 = f2 - f1, e32 = f3 - f2;
  if (!(N1 < N2 && N2 < N3) || e21 == 0.0 || e32 == 0.0 || !std::isfinite(e21 / e32) ||
      e32 / e21 < 0.0)
    return x;
  const double r21 = N2 / N1, r32 = N3 / N2, target = std::log(e21 / e32);
  auto side = [&](double p) {
    return std::log(std::expm1(p * std::log(r21))) + p * std::log(r32) -
           std::log(std::expm1(p * std::log(r32)));
  };
  double lo = 1e-6, hi = 20.0;
  if (!(side(lo) < target && target < side(hi)))
    return x; // no order in (0, 20]: not converging, or beyond reading
  for (int k = 0; k < 200 && hi - lo > 1e-13 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (side(mid) < target ? lo : hi) = mid;
  }
  x.order = 0.5 * (lo + hi);
  const double rp = std::pow(r32, x.order);
  x.estimate = (rp * f3 - f2) / (rp - 1.0);
  return x;
}

} // namespace dsph
