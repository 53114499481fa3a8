// One pass over the neighbours at output times only.
#include "vorticity.hpp"

#include "shepard_average.hpp"

#include <cmath>

namespace dsph {

void compute_output_fields(const WendlandC2& kernel, const NeighbourGrid& grid,
                           const StateView<const double>& y, const FluidFields& fields,
                           const OtherPoints& ghost_points, const GhostParticles& ghosts,
                           OutputFields& out) {
  const std::size_t n = fields.pressure.size();
  out.vorticity.assign(n, 0.0);
  out.neighbours.assign(n, 0);
  out.kernel_sum.assign(n, 0.0);
  out.velocity_noise.assign(n, 0.0);
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const double* V = fields.volume.data();
  auto curl = [&](const NeighbourList& nb, const double* ux, const double* uy, const double* Vj,
                  double uxi, double uyi) {
    double w = 0.0;
    for (std::size_t k = 0; k < nb.size; ++k) {
      const std::int32_t s = nb.slot[k];
      const std::int32_t j = nb.j[s];
      const double F = kernel.gradient_factor(std::sqrt(nb.r2[s])) * Vj[j];
      w += (uy[j] - uyi) * F * nb.dx[s] - (ux[j] - uxi) * F * nb.dy[s];
    }
    return w;
  };
  for_each_particle(
      grid, r, ghost_points, 0,
      [&](std::int32_t i, const NeighbourList& fluid, const NeighbourList& ghost, double*) {
        const double uxi = y.u[0][i], uyi = y.u[1][i];
        out.vorticity[i] =
            curl(fluid, y.u[0], y.u[1], V, uxi, uyi) +
            curl(ghost, ghosts.u_V[0].data(), ghosts.u_V[1].data(), ghosts.volume.data(), uxi, uyi);
        out.neighbours[i] = static_cast<int>(fluid.size + ghost.size);
        // The Shepard average's weight is the fluid's part of the kernel sum.
        const ShepardVelocity average = shepard_velocity(kernel, fluid, {y.u[0], y.u[1]}, V);
        double ghost_sum = 0.0;
        for (std::size_t k = 0; k < ghost.size; ++k) {
          const std::int32_t s = ghost.slot[k];
          ghost_sum += kernel.value(std::sqrt(ghost.r2[s])) * ghosts.volume[ghost.j[s]];
        }
        out.kernel_sum[i] = kernel.value(0.0) * V[i] + average.weight + ghost_sum;
        if (average.weight > 0.0)
          out.velocity_noise[i] = std::hypot(uxi - average.u[0], uyi - average.u[1]);
      });
}

} // namespace dsph
