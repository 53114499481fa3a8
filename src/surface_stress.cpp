// The pressure a kernel length in, brought to the wall; the sums round an outline.
#include "surface_stress.hpp"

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
  return p.p - st.dp_dn * h;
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
