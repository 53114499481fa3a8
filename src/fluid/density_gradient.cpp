// One pass over the neighbours for the renormalisation matrix and density gradient, and
// for the shifting velocity when the scheme shifts.
#include "density_gradient.hpp"

#include "neighbours/instruction_set.hpp"
#include "neighbours/neighbour_lanes.hpp"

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
// would keep them in memory from one neighbour to the next), lane_width neighbours at a
// time (lanes.hpp): the moment sum grad W (x) r_ji V_j, the raw sum
// (rho_j - rho_i) grad W V_j and, when shifting, sum_j [1 + R (W_ij / W(dx))^4]
// grad_i W_ij V_j.
struct GradientSums {
  Lanes m00{}, m10{}, m01{}, m11{};
  Lanes raw_x{}, raw_y{};
  Lanes shift_x{}, shift_y{};
};

// Adds the neighbours in `nb` to `sums`, each pair's distance and kernel factor taken
// once for the gradient and the shift. The last block's unused lanes carry a neighbour
// of zero volume at r = h, which adds zeros.
template <bool Shift>
[[gnu::always_inline]] inline void
add_neighbours(const WendlandC2& kernel, const ShiftingLaw& law, const NeighbourList& nb,
               const double* rho, const double* V, double rho_i, GradientSums& sums) {
  GradientSums a = sums;
  const double h2 = kernel.h() * kernel.h();
  for (std::size_t k = 0; k < nb.size; k += lane_width) {
    const NeighbourLanes n(nb, k, h2);
    const Lanes &ex = n.ex, &ey = n.ey, &r2 = n.r2;
    const Lanes Vj = n.volume(V);
    const Lanes rhoj = n.of(rho);
    const Lanes r = lanes_sqrt(r2);
    const Lanes F = kernel.gradient_factor_within(r);
    const Lanes FV = F * Vj;
    const Lanes wx = FV * ex, wy = FV * ey;
    a.m00 -= wx * ex;
    a.m10 -= wy * ex;
    a.m01 -= wx * ey;
    a.m11 -= wy * ey;
    const Lanes drho = rhoj - rho_i;
    a.raw_x += drho * wx;
    a.raw_y += drho * wy;
    if constexpr (Shift) {
      const Lanes w = law.weight(kernel.value_within(r)) * F * Vj;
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
        in_chosen_instruction_set([&]() __attribute__((always_inline)) {
          if (shifting) {
            add_neighbours<true>(kernel, scheme.shift, fluid, rho, V, rho[i], sums);
            add_neighbours<true>(kernel, scheme.shift, ghost, ghosts.density.data(),
                                 ghosts.volume.data(), rho[i], sums);
          } else {
            add_neighbours<false>(kernel, scheme.shift, fluid, rho, V, rho[i], sums);
            add_neighbours<false>(kernel, scheme.shift, ghost, ghosts.density.data(),
                                  ghosts.volume.data(), rho[i], sums);
          }
        });
        if (shifting) {
          shift_x[i] = -scheme.shift.speed * lanes_sum(sums.shift_x);
          shift_y[i] = -scheme.shift.speed * lanes_sum(sums.shift_y);
        }
        Mat moment;
        moment << lanes_sum(sums.m00), lanes_sum(sums.m01), lanes_sum(sums.m10),
            lanes_sum(sums.m11);
        const Vec g = renormalise(moment, Vec(lanes_sum(sums.raw_x), lanes_sum(sums.raw_y)));
        grad_x[i] = g[0];
        grad_y[i] = g[1];
      });
}

} // namespace dsph
