// The pressure a kernel length in, brought to the wall; the sums round an outline.
#include "surface_stress.hpp"

#include <algorithm>
#include <cmath>

namespace dsph {

double surface_pressure(const SurfaceStation& st, const WendlandC2& kernel,
                        const NeighbourGrid& grid, const MlsFields& f) {
  const double h = kernel.h();
  Vec inner;
  for (int a = 0; a < dim; ++a)
    inner[a] = grid.domain().wrap(a, st.x[a] + h * st.normal[a]);
  const MlsValue p = first_order_mls(inner, kernel, grid, f);
  if (p.fit == MlsValue::Fit::empty)
    return std::numeric_limits<double>::quiet_NaN();
  const Vec t(-st.normal[1], st.normal[0]);
  const double w = (p.u - st.u_body).dot(t);
  const double turning = st.rho0 * w * (w * turning_integral(st.curvature * h) + st.omega * h);
  return p.p - st.dp_dn * h - turning;
}

double turning_integral(double a) {
  a = std::max(a, -0.5);
  // The series sum_k (-1)^(k+1) a^k / (k + 2) where the closed form loses digits.
  if (std::abs(a) < 1e-2)
    return a * (1.0 / 3.0 - a * (1.0 / 4.0 - a * (1.0 / 5.0 - a * (1.0 / 6.0 - a / 7.0))));
  return 0.5 - 1.0 / a + std::log1p(a) / (a * a);
}

std::vector<double> outline_curvature(const std::vector<Vec>& nodes,
                                      const std::vector<Vec>& normals) {
  const std::size_t n = nodes.size();
  std::vector<double> kappa(n, 0.0);
  for (std::size_t k = 0; k < n && n > 2; ++k) {
    const std::size_t before = (k + n - 1) % n, after = (k + 1) % n;
    const Vec &a = normals[before], &b = normals[after];
    const double turn = std::atan2(a[0] * b[1] - a[1] * b[0], a.dot(b));
    const double length = (nodes[after] - nodes[k]).norm() + (nodes[k] - nodes[before]).norm();
    // Counter-clockwise, the travel from before to after runs along n turned +90°.
    const Vec travel = nodes[after] - nodes[before];
    const double sense = normals[k][0] * travel[1] - normals[k][1] * travel[0] >= 0.0 ? 1.0 : -1.0;
    kappa[k] = sense * turn / length;
  }
  return kappa;
}

std::vector<double> node_lengths(const std::vector<Vec>& nodes) {
  const std::size_t n = nodes.size();
  std::vector<double> lengths(n, 0.0);
  for (std::size_t k = 0; k < n && n > 1; ++k) {
    const double half = 0.5 * (nodes[(k + 1) % n] - nodes[k]).norm();
    lengths[k] += half;
    lengths[(k + 1) % n] += half;
  }
  return lengths;
}

SurfaceForce surface_force(const std::vector<Vec>& normals, const std::vector<double>& lengths,
                           const std::vector<SurfaceStress>& stress, double p_ref) {
  SurfaceForce f;
  for (std::size_t k = 0; k < stress.size(); ++k) {
    const Vec& n = normals[k];
    if (std::isfinite(stress[k].pressure))
      f.pressure -= (stress[k].pressure - p_ref) * lengths[k] * n;
    if (std::isfinite(stress[k].shear))
      f.viscous += stress[k].shear * lengths[k] * Vec(-n[1], n[0]);
  }
  return f;
}

} // namespace dsph
