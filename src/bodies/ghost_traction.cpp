// Per-ghost viscous forces, then their spreading onto the stations.
#include "ghost_traction.hpp"

#include "fluid/kernel.hpp"
#include "fluid/pair_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dsph {

std::vector<Vec> ghost_viscous_forces(const SchemeParameters& scheme,
                                      const NeighbourGrid& fluid_grid,
                                      const StateView<const double>& y, const FluidFields& fields,
                                      const GhostParticles& ghosts,
                                      const std::vector<double>& sight_planes, std::int32_t solid,
                                      const std::vector<char>* computed) {
  const WendlandC2& kernel = scheme.kernel;
  const double K = SchemeParameters::viscous_K;
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const double* V = fields.volume.data();
  std::vector<Vec> force(ghosts.size(), Vec::Zero());
  for (std::size_t j = 0; j < ghosts.size(); ++j) {
    if (ghosts.solid[j] != solid || (computed && !(*computed)[j]))
      continue;
    const Vec x_j(ghosts.position[0][j], ghosts.position[1][j]);
    const Vec sight(ghosts.sight[0][j], ghosts.sight[1][j]);
    const Vec uV_j(ghosts.u_V[0][j], ghosts.u_V[1][j]);
    Vec f = Vec::Zero(); // of the fluid on ghost j
    fluid_grid.for_each_neighbour(x_j, r, [&](std::int32_t i, const Vec& d, double r2) {
      const Vec r_ij = -d; // r_i - r_j
      if (!(r_ij.dot(sight) > sight_planes[j]))
        return;
      const Vec u_ji = uV_j - Vec(y.u[0][i], y.u[1][i]);
      const double F = kernel.gradient_factor(std::sqrt(r2));
      f -= V[i] * scheme.mu *
           viscous_pair(scheme.viscous_operator, K, u_ji, r_ij, r2, F, ghosts.volume[j]);
    });
    force[j] = f;
  }
  return force;
}

std::vector<Vec> spread_onto_stations(const Domain& domain, const WendlandC2& kernel,
                                      const GhostParticles& ghosts, std::int32_t solid,
                                      const std::vector<Vec>& ghost_force,
                                      const std::vector<Vec>& stations,
                                      const std::vector<double>& lengths) {
  const std::size_t n = stations.size();
  std::vector<Vec> force(n, Vec::Zero());
  if (n == 0)
    return force;
  const WendlandC2 spread(std::max(kernel.h(), *std::max_element(lengths.begin(), lengths.end())));
  std::vector<double> weight(n);
  for (std::size_t j = 0; j < ghosts.size(); ++j) {
    if (ghosts.solid[j] != solid)
      continue;
    const Vec& f = ghost_force[j];
    // Shared among the stations near the ghost's surface point.
    const Vec surface(0.5 * (ghosts.position[0][j] + ghosts.mirror[0][j]),
                      0.5 * (ghosts.position[1][j] + ghosts.mirror[1][j]));
    double total = 0.0, nearest = std::numeric_limits<double>::infinity();
    std::size_t closest = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec offset(domain.displacement(0, surface[0], stations[k][0]),
                       domain.displacement(1, surface[1], stations[k][1]));
      const double distance = offset.norm();
      weight[k] = spread.value(distance);
      total += weight[k];
      if (distance < nearest) {
        nearest = distance;
        closest = k;
      }
    }
    if (total > 0.0) {
      for (std::size_t k = 0; k < n; ++k)
        force[k] += (weight[k] / total) * f;
    } else {
      force[closest] += f;
    }
  }
  for (std::size_t k = 0; k < n; ++k)
    force[k] /= lengths[k];
  return force;
}

} // namespace dsph
