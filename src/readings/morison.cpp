// The least-squares fit of Morison's two coefficients.
#include "morison.hpp"

#include <cmath>
#include <stdexcept>

namespace dsph {

MorisonFit morison_fit(const std::vector<double>& Cd, const std::vector<double>& u,
                       const std::vector<double>& dudt, double U, double L, double A) {
  const std::size_t n = Cd.size();
  if (u.size() != n || dudt.size() != n)
    throw std::invalid_argument("morison_fit: Cd, u and du/dt must have one sample each");
  if (n < 4)
    throw std::invalid_argument("morison_fit: needs at least 4 samples");
  // The regressors x = |u| u / U^2 and y = 2 A du/dt / (U^2 L); the normal equations
  // [xx xy; xy yy] (Cd_M, Ci) = (xc, yc).
  double xx = 0, xy = 0, yy = 0, xc = 0, yc = 0, mean = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = std::abs(u[k]) * u[k] / (U * U);
    const double y = 2.0 * A * dudt[k] / (U * U * L);
    xx += x * x;
    xy += x * y;
    yy += y * y;
    xc += x * Cd[k];
    yc += y * Cd[k];
    mean += Cd[k];
  }
  const double det = xx * yy - xy * xy;
  if (!(det > 1e-12 * xx * yy) || !(xx > 0) || !(yy > 0))
    throw std::invalid_argument("morison_fit: the motion's |u| u and du/dt are not "
                                "independent over the window (a body at rest, or not "
                                "oscillating)");
  MorisonFit f;
  f.samples = static_cast<long>(n);
  f.Cd = (yy * xc - xy * yc) / det;
  f.Ci = (xx * yc - xy * xc) / det;
  mean /= static_cast<double>(n);
  double residual = 0, spread = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = std::abs(u[k]) * u[k] / (U * U);
    const double y = 2.0 * A * dudt[k] / (U * U * L);
    const double r = Cd[k] - f.Cd * x - f.Ci * y;
    residual += r * r;
    spread += (Cd[k] - mean) * (Cd[k] - mean);
  }
  f.misfit = spread > 0 ? std::sqrt(residual / spread) : 0.0;
  return f;
}

} // namespace dsph
