// One pass over the neighbours for the renormalisation matrix and density gradient, and
// for the shifting velocity when the scheme shifts.
#include "density_gradient.hpp"

#include <Eigen/LU>
#include <cmath>

namespace dsph {

Vec renormalise(const Mat& moment, const Vec& raw) {
  const double det = moment.determinant();
  if (!(std::abs(det) > 1e-12 * moment.squaredNorm()))
    return raw;
  return moment.inverse() * raw;
}

namespace {

// One particle's sums over its neighbours, in locals (not through references, which
// would keep them in memory from one neighbour to the next): the moment
// sum grad W (x) r_ji V_j, the raw sum (rho_j - rho_i) grad W V_j and, when shifting,
// sum_j [1 + R (W_ij / W(dx))^4] grad_i W_ij V_j.
struct GradientSums {
  double m00 = 0.0, m10 = 0.0, m01 = 0.0, m11 = 0.0;
  double raw_x = 0.0, raw_y = 0.0;
  double shift_x = 0.0, shift_y = 0.0;
};

// Adds the neighbours in `nb` to `sums`, each pair's distance and kernel factor taken
// once for the gradient and the shift.
template <bool Shift>
void add_neighbours(const WendlandC2& kernel, const ShiftingLaw& law, const NeighbourList& nb,
                    const double* rho, const double* V, double rho_i, GradientSums& sums) {
  GradientSums a = sums;
  const std::int32_t* slot = nb.slot.data();
  for (std::size_t k = 0; k < nb.size; ++k) {
    const std::int32_t s = slot[k];
    const std::int32_t j = nb.j[s];
    const double ex = nb.dx[s], ey = nb.dy[s];
    const double r = std::sqrt(nb.r2[s]);
    const double F = kernel.gradient_factor(r);
    const double FV = F * V[j];
    const double wx = FV * ex, wy = FV * ey;
    a.m00 -= wx * ex;
    a.m10 -= wy * ex;
    a.m01 -= wx * ey;
    a.m11 -= wy * ey;
    const double drho = rho[j] - rho_i;
    a.raw_x += drho * wx;
    a.raw_y += drho * wy;
    if constexpr (Shift) {
      const double w = law.weight(kernel.value(r)) * F * V[j];
      a.shift_x += w * ex;
      a.shift_y += w * ey;
    }
  }
  sums = a;
}

} // namespace

void compute_density_gradient(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const double* rho, FluidFields& fields,
                              const OtherPoints& ghost_points, const GhostParticles& ghosts,
                              NeighbourLists* lists) {
  const WendlandC2 kernel = scheme.kernel;
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const double* V = fields.volume.data();
  double* grad_x = fields.density_gradient[0].data();
  double* grad_y = fields.density_gradient[1].data();
  const bool shifting = scheme.shifting != Shifting::none;
  if (shifting)
    for (auto& v : fields.shift_velocity)
      v.resize(fields.pressure.size());
  double* shift_x = shifting ? fields.shift_velocity[0].data() : nullptr;
  double* shift_y = shifting ? fields.shift_velocity[1].data() : nullptr;
  for_each_particle(
      grid, r, ghost_points, lists, NeighbourLists::Use::record, 0,
      [&](std::int32_t i, const NeighbourList& fluid, const NeighbourList& ghost, double*) {
        GradientSums sums;
        if (shifting) {
          add_neighbours<true>(kernel, scheme.shift, fluid, rho, V, rho[i], sums);
          add_neighbours<true>(kernel, scheme.shift, ghost, ghosts.density.data(),
                               ghosts.volume.data(), rho[i], sums);
          shift_x[i] = -scheme.shift.speed * sums.shift_x;
          shift_y[i] = -scheme.shift.speed * sums.shift_y;
        } else {
          add_neighbours<false>(kernel, scheme.shift, fluid, rho, V, rho[i], sums);
          add_neighbours<false>(kernel, scheme.shift, ghost, ghosts.density.data(),
                                ghosts.volume.data(), rho[i], sums);
        }
        Mat moment;
        moment << sums.m00, sums.m01, sums.m10, sums.m11;
        const Vec g = renormalise(moment, Vec(sums.raw_x, sums.raw_y));
        grad_x[i] = g[0];
        grad_y[i] = g[1];
      });
}

} // namespace dsph
