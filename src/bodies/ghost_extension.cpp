// MLS interpolation at the mirror nodes and the mirrored ghost fields.
#include "ghost_extension.hpp"

#include "mls_interpolation.hpp"
#include "neighbours/parallel.hpp"
#include "open_sides/outflow_fields.hpp"

namespace dsph {

ExtensionCounts extend_to_ghosts(const SchemeParameters& scheme, ViscousExtension viscous,
                                 const NeighbourGrid& fluid_grid, const StateView<const double>& y,
                                 const FluidFields& fields, GhostParticles& ghosts,
                                 const std::vector<char>* extend) {
  const WendlandC2 kernel = scheme.kernel;
  const MlsFields fields_at_mirror{{fields.position[0].data(), fields.position[1].data()},
                                   {y.u[0], y.u[1]},
                                   fields.pressure.data(),
                                   fields.volume.data()};
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(ghosts.size());
  const auto counts =
      deterministic_sum(n, 2, [&](std::ptrdiff_t begin, std::ptrdiff_t end, double* count) {
        for (std::ptrdiff_t g = begin; g < end; ++g) {
          if (extend && !(*extend)[static_cast<std::size_t>(g)])
            continue;
          const Vec mirror(ghosts.mirror[0][g], ghosts.mirror[1][g]);
          const Vec u_B(ghosts.u_B[0][g], ghosts.u_B[1][g]);
          const MlsValue star = first_order_mls(mirror, kernel, fluid_grid, fields_at_mirror);
          double p_star = scheme.eos.p_background;
          Vec u_star = u_B;
          if (star.fit == MlsValue::Fit::empty) {
            count[1] += 1.0;
          } else {
            p_star = star.p;
            u_star = star.u;
            if (star.fit == MlsValue::Fit::shepard)
              count[0] += 1.0;
          }
          const Vec normal(ghosts.normal[0][g], ghosts.normal[1][g]);
          // eq. (3) without the viscous term, with rho0: dp/dn = rho [g.n - a_B.n]; eq. (4)
          // read as p_g = p* - dp/dn (r* - r_g).n, the mirror lying 2d above the ghost.
          const double dp_dn =
              scheme.eos.rho0 * (scheme.gravity.dot(normal) - ghosts.surface_acceleration[g]);
          double p_g = p_star - dp_dn * ghosts.mirror_distance[g];
          Vec uC, uV;
          if (ghosts.open[g] == OpenGhost::none) {
            // u_g^C (section II-A): the free-slip mirror, and u_g^V by the extension; at a
            // ghost split between two faces both the body's own velocity
            // (CornerContinuity::body, viscous_extension.hpp).
            const bool rigid =
                scheme.corner_continuity == CornerContinuity::body && ghosts.two_faces[g];
            uC = rigid ? u_B : continuity_ghost_velocity(u_star, u_B, normal);
            uV = rigid ? u_B : viscous_ghost_velocity(viscous, u_star, u_B, normal);
          } else if (ghosts.open[g] == OpenGhost::inflow) {
            uC = uV = u_B; // the imposed velocity; p_g from the Neumann condition above
          } else {
            const OpenFields f = outflow_fields(ghosts.outflow_treatment, p_star, u_star, u_B,
                                                normal, ghosts.outflow_pressure, scheme.eos);
            p_g = f.pressure;
            uC = uV = f.velocity;
          }
          const double rho_g = scheme.eos.density(p_g);
          ghosts.pressure[g] = p_g;
          ghosts.density[g] = rho_g;
          ghosts.volume[g] = ghosts.mass * ghosts.share[g] / rho_g;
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
