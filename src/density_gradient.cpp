// One pass over the neighbours for the renormalisation matrix and density gradient.
#include "density_gradient.hpp"

#include "neighbour_loop.hpp"

#include <Eigen/LU>
#include <cmath>

namespace dsph {

Vec renormalise(const Mat& moment, const Vec& raw) {
  const double det = moment.determinant();
  if (!(std::abs(det) > 1e-12 * moment.squaredNorm()))
    return raw;
  return moment.inverse() * raw;
}

void compute_density_gradient(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const double* rho, std::size_t, FluidFields& fields) {
  const WendlandC2 kernel = scheme.kernel;
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const double* V = fields.volume.data();
  double* grad_x = fields.density_gradient[0].data();
  double* grad_y = fields.density_gradient[1].data();
  for_each_particle<0>(grid, r,
                       [&](std::int32_t i, const NeighbourList& nb, std::array<double, 0>&) {
                         // moment = sum grad_i W (x) r_ji V_j, raw = sum (rho_j - rho_i) grad W V_j
                         double mxx = 0, mxy = 0, myx = 0, myy = 0, gx = 0, gy = 0;
                         const double rho_i = rho[i];
                         for (std::size_t k = 0; k < nb.size; ++k) {
                           const std::int32_t s = nb.slot[k];
                           const std::int32_t j = nb.j[s];
                           const double FV = kernel.gradient_factor(std::sqrt(nb.r2[s])) * V[j];
                           const double wx = FV * nb.dx[s], wy = FV * nb.dy[s];
                           mxx -= wx * nb.dx[s];
                           mxy -= wx * nb.dy[s];
                           myx -= wy * nb.dx[s];
                           myy -= wy * nb.dy[s];
                           const double drho = rho[j] - rho_i;
                           gx += drho * wx;
                           gy += drho * wy;
                         }
                         Mat moment;
                         moment << mxx, mxy, myx, myy;
                         const Vec g = renormalise(moment, Vec(gx, gy));
                         grad_x[i] = g[0];
                         grad_y[i] = g[1];
                       });
}

} // namespace dsph
