// One pass over the neighbours for the renormalisation matrix and density gradient.
#include "density_gradient.hpp"

#include "parallel.hpp"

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
                              const double* rho, std::size_t n, FluidFields& fields) {
  const WendlandC2 kernel = scheme.kernel;
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const double* V = fields.volume.data();
  PerAxis<double*> grad{fields.density_gradient[0].data(), fields.density_gradient[1].data()};
  parallel_for(static_cast<std::ptrdiff_t>(n), [&](std::ptrdiff_t i) {
    const Vec xi(r[0][i], r[1][i]);
    Mat moment = Mat::Zero();
    Vec raw = Vec::Zero();
    grid.for_each_neighbour(xi, r, [&](std::int32_t j, const Vec& r_ij, double r2) {
      const Vec gradW = kernel.gradient_factor(std::sqrt(r2)) * r_ij;
      moment.noalias() -= gradW * r_ij.transpose() * V[j]; // grad W (x) r_ji
      raw += (rho[j] - rho[i]) * V[j] * gradW;
    });
    const Vec g = renormalise(moment, raw);
    for (int a = 0; a < dim; ++a)
      grad[a][i] = g[a];
  });
}

} // namespace dsph
