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

// Adds the neighbours' share of moment = sum grad W (x) r_ji V_j and
// raw = sum (rho_j - rho_i) grad W V_j.
void add_neighbours(const WendlandC2& kernel, const NeighbourList& nb, const double* rho,
                    const double* V, double rho_i, Mat& moment, Vec& raw) {
  for (std::size_t k = 0; k < nb.size; ++k) {
    const std::int32_t s = nb.slot[k];
    const std::int32_t j = nb.j[s];
    const Vec r_ij(nb.dx[s], nb.dy[s]);
    const Vec w = (kernel.gradient_factor(std::sqrt(nb.r2[s])) * V[j]) * r_ij;
    moment.noalias() -= w * r_ij.transpose();
    raw += (rho[j] - rho_i) * w;
  }
}

// Adds the neighbours' share of sum_j [1 + R (W_ij / W(dx))^4] grad_i W_ij V_j.
void add_shift(const WendlandC2& kernel, const ShiftingLaw& law, const NeighbourList& nb,
               const double* V, Vec& sum) {
  for (std::size_t k = 0; k < nb.size; ++k) {
    const std::int32_t s = nb.slot[k];
    const double r = std::sqrt(nb.r2[s]);
    const double w = law.weight(kernel.value(r)) * kernel.gradient_factor(r) * V[nb.j[s]];
    sum += w * Vec(nb.dx[s], nb.dy[s]);
  }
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
        Mat moment = Mat::Zero();
        Vec raw = Vec::Zero();
        add_neighbours(kernel, fluid, rho, V, rho[i], moment, raw);
        add_neighbours(kernel, ghost, ghosts.density.data(), ghosts.volume.data(), rho[i], moment,
                       raw);
        const Vec g = renormalise(moment, raw);
        grad_x[i] = g[0];
        grad_y[i] = g[1];
        if (shifting) {
          Vec sum = Vec::Zero();
          add_shift(kernel, scheme.shift, fluid, V, sum);
          add_shift(kernel, scheme.shift, ghost, ghosts.volume.data(), sum);
          shift_x[i] = -scheme.shift.speed * sum[0];
          shift_y[i] = -scheme.shift.speed * sum[1];
        }
      });
}

} // namespace dsph
