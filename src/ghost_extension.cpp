// MLS interpolation at the mirror nodes and the mirrored ghost fields.
#include "ghost_extension.hpp"

#include "parallel.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace dsph {

namespace {

// Below this reciprocal condition the MLS moment matrix is refused (corners, nodes
// with fluid on one side only) and Shepard interpolation is used instead.
constexpr double mls_min_rcond = 1e-3;
// A mirror node whose kernel sum of fluid volumes is below this has too few fluid
// neighbours for even Shepard to mean much; it still gets the Shepard value.
constexpr double min_kernel_sum = 1e-6;
// Below this ratio of its smallest to its largest LDLT pivot the matrix is singular to
// round-off.
constexpr double min_pivot_ratio = 1e-12;

} // namespace

ExtensionCounts extend_to_ghosts(const SchemeParameters& scheme, ViscousExtension viscous,
                                 const NeighbourGrid& fluid_grid, const StateView<const double>& y,
                                 const FluidFields& fields, GhostParticles& ghosts) {
  const WendlandC2 kernel = scheme.kernel;
  const double h = kernel.h();
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const double* p = fields.pressure.data();
  const double* V = fields.volume.data();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(ghosts.size());
  const auto counts =
      deterministic_sum(n, 2, [&](std::ptrdiff_t begin, std::ptrdiff_t end, double* count) {
        for (std::ptrdiff_t g = begin; g < end; ++g) {
          const Vec mirror(ghosts.mirror[0][g], ghosts.mirror[1][g]);
          // Moments with offsets scaled by h, so that the matrix is O(1).
          Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
          Eigen::Matrix3d b = Eigen::Matrix3d::Zero(); // columns: p, ux, uy
          fluid_grid.for_each_neighbour(mirror, r, [&](std::int32_t j, const Vec& d, double r2) {
            const double w = kernel.value(std::sqrt(r2)) * V[j];
            const Eigen::Vector3d basis(1.0, -d[0] / h, -d[1] / h); // (r_j - r*) / h
            A.noalias() += w * basis * basis.transpose();
            b.noalias() += w * basis * Eigen::RowVector3d(p[j], y.u[0][j], y.u[1][j]);
          });
          const Vec u_B(ghosts.u_B[0][g], ghosts.u_B[1][g]);
          double p_star = scheme.eos.p_background;
          Vec u_star = u_B;
          const double kernel_sum = A(0, 0);
          if (kernel_sum > min_kernel_sum) {
            const Eigen::LDLT<Eigen::Matrix3d> mls(A);
            // LDLT solves an exactly singular matrix with a pseudo-inverse of D, and
            // estimates rcond through that solve, so a zero pivot (collinear fluid
            // points) can pass the rcond test: refuse it by its pivots as well.
            const Eigen::Vector3d pivots = mls.vectorD().cwiseAbs();
            if (mls.info() == Eigen::Success && mls.rcond() > mls_min_rcond &&
                pivots.minCoeff() > min_pivot_ratio * pivots.maxCoeff()) {
              const Eigen::Matrix3d c = mls.solve(b);
              p_star = c(0, 0);
              u_star = Vec(c(0, 1), c(0, 2));
            } else {
              p_star = b(0, 0) / kernel_sum;
              u_star = Vec(b(0, 1), b(0, 2)) / kernel_sum;
              count[0] += 1.0;
            }
          } else {
            count[1] += 1.0;
          }
          const Vec normal(ghosts.normal[0][g], ghosts.normal[1][g]);
          // eq. (3) without the viscous term, with rho0: dp/dn = rho [g.n - a_B.n]; eq. (4)
          // read as p_g = p* - dp/dn (r* - r_g).n, the mirror lying 2d above the ghost.
          const double dp_dn =
              scheme.eos.rho0 * (scheme.gravity.dot(normal) - ghosts.surface_acceleration[g]);
          const double p_g = p_star - dp_dn * ghosts.mirror_distance[g];
          const double rho_g = scheme.eos.density(p_g);
          ghosts.pressure[g] = p_g;
          ghosts.density[g] = rho_g;
          ghosts.volume[g] = ghosts.mass / rho_g;
          const Vec uC = continuity_ghost_velocity(u_star, u_B, normal);
          const Vec uV = viscous_ghost_velocity(viscous, u_star, u_B, normal);
          for (int a = 0; a < dim; ++a) {
            ghosts.u_C[a][g] = uC[a];
            ghosts.u_V[a][g] = uV[a];
          }
        }
      });
  return ExtensionCounts{static_cast<std::int64_t>(counts[0]),
                         static_cast<std::int64_t>(counts[1])};
}

} // namespace dsph
