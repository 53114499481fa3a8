// The pass that advances the flow: for each fluid particle i, the sums over its fluid
// neighbours and, separately named, over its ghost neighbours, of the continuity,
// momentum and delta terms, and of its share of every ledger power.
#include "fluid_rhs.hpp"

#include "neighbours/instruction_set.hpp"
#include "neighbours/neighbour_lanes.hpp"
#include "pair_terms.hpp"

#include <cmath>

namespace dsph {

namespace {

// kHeld: a count, the particles whose transport the walls corrected (wall_transport.hpp).
enum FluidSlot { kEM, kEC, kPV, kPdelta, kPshift, kHeld, kFluidSlots };
// Per solid: the 8 boundary powers in the order of BoundaryPowers, then Fp, Fv and the
// moment of both about the solid's reference point.
enum SolidSlot {
  kPsV,
  kPsP,
  kPsC,
  kPbfP,
  kPbfV,
  kdPV,
  kdPP,
  kdPC,
  kFpx,
  kFpy,
  kFvx,
  kFvy,
  kMz,
  kSolidSlots
};

// The sums of one fluid particle over its neighbours, before multiplication by V_i.
struct ParticleSums {
  double divergence = 0.0;  // sum_j (u_j - u_i) . grad W V_j
  double diffusion = 0.0;   // D_i, eq. (2)
  double dissipation = 0.0; // sum_j V_j (viscous pair) . (u_j - u_i), fluid j only
  Vec pressure_force = Vec::Zero();
  Vec viscous_force = Vec::Zero();
};

// What the pair terms read of the fluid particles.
struct FluidPairInputs {
  WendlandC2 kernel;
  double K;
  const double *ux, *uy, *rho, *p, *V, *grad_x, *grad_y;
};

// The sums of particle i over its fluid neighbours (eq. 1-2), lane_width neighbours at a
// time (lanes.hpp): each lane sums every lane_width-th neighbour, the lanes are added in
// a fixed order at the end. The last block's unused lanes carry a neighbour of zero
// volume at r = h, which adds zeros. Without the renormalised gradient (Renormalised
// false) psi_ji is the plain density difference; Morris picks the viscous operator
// (viscous_operator.hpp).
template <bool Renormalised, bool Morris>
[[gnu::always_inline]] inline ParticleSums
fluid_pair_sums(const FluidPairInputs& in, std::int32_t i, const NeighbourList& nb) {
  const WendlandC2 kernel = in.kernel;
  const double K = in.K;
  const double uix = in.ux[i], uiy = in.uy[i], rho_i = in.rho[i], p_i = in.p[i];
  const double gix = Renormalised ? in.grad_x[i] : 0.0;
  const double giy = Renormalised ? in.grad_y[i] : 0.0;
  const double h2 = kernel.h() * kernel.h();
  Lanes divergence{}, diffusion{}, dissipation{}, pfx{}, pfy{}, vfx{}, vfy{};
  for (std::size_t k = 0; k < nb.size; k += lane_width) {
    const NeighbourLanes n(nb, k, h2);
    const Lanes &ex = n.ex, &ey = n.ey, &r2 = n.r2;
    const Lanes Vj = n.volume(in.V);
    const Lanes uxj = n.of(in.ux), uyj = n.of(in.uy), rhoj = n.of(in.rho), pj = n.of(in.p);
    const Lanes gxj = Renormalised ? n.of(in.grad_x) : Lanes{};
    const Lanes gyj = Renormalised ? n.of(in.grad_y) : Lanes{};
    const Lanes F = kernel.gradient_factor_within(lanes_sqrt(r2));
    const Lanes gWx = F * ex, gWy = F * ey;
    const Lanes u_jix = uxj - uix, u_jiy = uyj - uiy;
    const Lanes u_dot_grad = divergence_term(u_jix, u_jiy, gWx, gWy);
    divergence += u_dot_grad * Vj;
    diffusion += delta_psi(rho_i, rhoj, gix, giy, gxj, gyj, ex, ey) * delta_weight(F) * Vj;
    const Lanes pV = (p_i + pj) * Vj;
    pfx += pV * gWx;
    pfy += pV * gWy;
    if constexpr (Morris) {
      const Lanes wV = morris_weight(F) * Vj;
      vfx += wV * u_jix;
      vfy += wV * u_jiy;
      dissipation += wV * (u_jix * u_jix + u_jiy * u_jiy);
    } else {
      const Lanes pi_ij = viscous_pi(K, u_jix, u_jiy, ex, ey, r2);
      const Lanes piV = pi_ij * Vj;
      vfx += piV * gWx;
      vfy += piV * gWy;
      dissipation += pi_ij * u_dot_grad * Vj;
    }
  }
  return ParticleSums{lanes_sum(divergence), lanes_sum(diffusion), lanes_sum(dissipation),
                      Vec(lanes_sum(pfx), lanes_sum(pfy)), Vec(lanes_sum(vfx), lanes_sum(vfy))};
}

} // namespace

std::size_t fluid_rhs_slots(std::size_t solid_count) {
  return kFluidSlots + kSolidSlots * solid_count;
}

std::vector<double> fluid_rhs_partials(const SchemeParameters& scheme, const NeighbourGrid& grid,
                                       const StateView<const double>& y, const double* mass,
                                       const FluidFields& fields, const OtherPoints& ghost_points,
                                       const GhostParticles& ghosts, std::size_t solid_count,
                                       const StateView<double>& dydt, NeighbourLists* lists,
                                       const HomeTiles& home) {
  const WendlandC2 kernel = scheme.kernel;
  const PerAxis<const double*> r{fields.position[0].data(), fields.position[1].data()};
  const double* ux = y.u[0];
  const double* uy = y.u[1];
  const double* rho = y.rho;
  const double* p = fields.pressure.data();
  const double* V = fields.volume.data();
  const double* grad_x = fields.density_gradient[0].data();
  const double* grad_y = fields.density_gradient[1].data();
  const double K = SchemeParameters::viscous_K;
  const ViscousOperator viscous_operator = scheme.viscous_operator;
  const bool morris = viscous_operator == ViscousOperator::morris;
  const double mu = scheme.mu;
  const double delta_coefficient = scheme.delta * scheme.kernel.h() * scheme.eos.c0;
  const bool renormalised = scheme.delta_renormalised;
  const Vec g = scheme.gravity;
  const bool shifting = scheme.shifting != Shifting::none;
  const double* shift_x = shifting ? fields.shift_velocity[0].data() : nullptr;
  const double* shift_y = shifting ? fields.shift_velocity[1].data() : nullptr;
  const bool no_penetration = scheme.wall_transport == WallTransport::no_penetration;
  const bool transported = shifting || no_penetration; // carried by other than u
  const std::size_t slots = fluid_rhs_slots(solid_count);
  const FluidPairInputs pair_inputs{kernel, K, ux, uy, rho, p, V, grad_x, grad_y};

  return tile_partials(
      grid, r, ghost_points, lists, NeighbourLists::Use::replay, slots, home,
      [&](std::int32_t i, const NeighbourList& fluid, const NeighbourList& ghost, double* power) {
        const Vec ui(ux[i], uy[i]);
        const double rho_i = rho[i], p_i = p[i], V_i = V[i];
        const Vec grad_i = renormalised ? Vec(grad_x[i], grad_y[i]) : Vec::Zero();
        Vec shift = shifting ? Vec(shift_x[i], shift_y[i]) : Vec::Zero();
        ParticleSums sum = in_chosen_instruction_set([&]() __attribute__((always_inline)) {
          if (morris)
            return renormalised ? fluid_pair_sums<true, true>(pair_inputs, i, fluid)
                                : fluid_pair_sums<false, true>(pair_inputs, i, fluid);
          return renormalised ? fluid_pair_sums<true, false>(pair_inputs, i, fluid)
                              : fluid_pair_sums<false, false>(pair_inputs, i, fluid);
        });
        // Ghost neighbours: u_g^C in continuity, p_g in the pressure term, u_g^V in the
        // viscous term (section II-A). A ghost carries no density gradient of its own, so
        // psi_ji uses <grad rho>_i alone, which keeps D_i exact for linear density fields.
        NearestSurface surface; // for the transport at the walls (wall_transport.hpp)
        for (std::size_t k = 0; k < ghost.size; ++k) {
          const std::int32_t s = ghost.slot[k];
          const std::int32_t j = ghost.j[s];
          const Vec r_ij(ghost.dx[s], ghost.dy[s]);
          const double r2 = ghost.r2[s];
          const double F = kernel.gradient_factor(std::sqrt(r2));
          const double Vj = ghosts.volume[j];
          const double pj = ghosts.pressure[j];
          const Vec gradW = F * r_ij;
          const Vec uC_ji = Vec(ghosts.u_C[0][j], ghosts.u_C[1][j]) - ui;
          const Vec uV_ji = Vec(ghosts.u_V[0][j], ghosts.u_V[1][j]) - ui;
          const Vec u_B(ghosts.u_B[0][j], ghosts.u_B[1][j]);
          if (no_penetration && ghosts.open[j] == OpenGhost::none) // a surface, not a buffer
            surface.consider(r_ij, 0.5 * ghosts.mirror_distance[j],
                             Vec(ghosts.normal[0][j], ghosts.normal[1][j]), u_B);
          const double continuity = divergence_term(uC_ji, gradW) * Vj;
          sum.divergence += continuity;
          sum.diffusion +=
              delta_psi(rho_i, ghosts.density[j], grad_i, grad_i, r_ij) * delta_weight(F) * Vj;
          const Vec pressure = ((p_i + pj) * Vj) * gradW;
          sum.pressure_force += pressure;
          const Vec viscous = viscous_pair(viscous_operator, K, uV_ji, r_ij, r2, F, Vj);
          sum.viscous_force += viscous;
          double* solid = power + kFluidSlots + kSolidSlots * ghosts.solid[j];
          solid[kPsP] -= V_i * pressure.dot(ui);           // eq. (16)
          solid[kPsV] += V_i * mu * viscous.dot(ui);       // eq. (16)
          solid[kPsC] -= V_i * p_i * continuity;           // eq. (16)
          solid[kPbfP] -= V_i * pressure.dot(u_B);         // eq. (13)
          solid[kPbfV] += V_i * mu * viscous.dot(u_B);     // eq. (13)
          solid[kdPV] += V_i * mu * viscous.dot(ui - u_B); // eq. (18), with u_Bj
          solid[kdPP] -= V_i * pressure.dot(ui - u_B);     // eq. (18)
          solid[kdPC] -= V_i * p_i * continuity;           // eq. (18): p_i (u_i - u^C_j)
          solid[kFpx] -= V_i * pressure[0];                // eq. (12)
          solid[kFpy] -= V_i * pressure[1];
          solid[kFvx] += V_i * mu * viscous[0];
          solid[kFvy] += V_i * mu * viscous[1];
          const Vec f = mu * viscous - pressure; // eq. (12)'s pair force, over V_i
          solid[kMz] += V_i * (ghosts.offset[0][j] * f[1] - ghosts.offset[1][j] * f[0]);
        }
        const double drho = -rho_i * sum.divergence + delta_coefficient * sum.diffusion; // eq. (1)
        const Vec du = (-sum.pressure_force + mu * sum.viscous_force) / rho_i + g;       // eq. (1)
        const double m = mass[i];
        if (no_penetration) {
          const Vec held = no_penetration_correction(ui + shift, surface, scheme.wall_layer);
          if (held[0] != 0.0 || held[1] != 0.0) {
            shift += held;
            power[kHeld] += 1.0;
          }
        }
        if (transported) {
          // Carried by u + du_shift (with the walls' correction), its fields unchanged
          // (shifting.hpp, wall_transport.hpp): only E_P sees it.
          for (int a = 0; a < dim; ++a)
            dydt.r[a][i] = ui[a] + shift[a];
          power[kPshift] -= m * g.dot(shift);
          power[kEM] -= m * g.dot(shift);
        } else {
          for (int a = 0; a < dim; ++a)
            dydt.r[a][i] = ui[a];
        }
        for (int a = 0; a < dim; ++a)
          dydt.u[a][i] = du[a];
        dydt.rho[i] = drho;
        power[kEM] += m * ui.dot(du - g); // d(E_K + E_P)/dt, eq. (14)-(15)
        power[kEC] += m * p_i / (rho_i * rho_i) * drho;
        power[kPV] += -0.5 * mu * V_i * sum.dissipation;                         // eq. (16)
        power[kPdelta] += delta_coefficient * p_i / rho_i * sum.diffusion * V_i; // eq. (16)
      });
}

StagePowers stage_powers(const std::vector<double>& sums, std::size_t solid_count,
                         const StateView<double>& dydt) {
  StagePowers powers;
  powers.dEM_dt = sums[kEM];
  powers.dEC_dt = sums[kEC];
  powers.P_V = sums[kPV];
  powers.P_delta = sums[kPdelta];
  powers.P_shift = sums[kPshift];
  powers.transport_held = static_cast<std::int64_t>(sums[kHeld]);
  powers.solid.resize(solid_count);
  powers.force.resize(solid_count);
  for (std::size_t s = 0; s < solid_count; ++s) {
    const double* v = sums.data() + kFluidSlots + kSolidSlots * s;
    BoundaryPowers& b = powers.solid[s];
    b = BoundaryPowers{v[kPsV], v[kPsP], v[kPsC], v[kPbfP], v[kPbfV], v[kdPV], v[kdPP], v[kdPC]};
    powers.boundary += b;
    powers.force[s].pressure = Vec(v[kFpx], v[kFpy]);
    powers.force[s].viscous = Vec(v[kFvx], v[kFvy]);
    powers.force[s].moment = v[kMz];
  }
  dydt[Integral::Q_V] = -powers.P_V;            // eq. (20)
  dydt[Integral::Q_delta] = -powers.P_delta;    // eq. (20)
  dydt[Integral::W_bf] = powers.boundary.Pbf(); // eq. (20)
  dydt[Integral::W_s] = powers.boundary.Ps();   // eq. (20)
  dydt[Integral::dW] = powers.boundary.dP();    // eq. (21)
  dydt[Integral::W_shift] = powers.P_shift;
  return powers;
}

StagePowers compute_fluid_rhs(const SchemeParameters& scheme, const NeighbourGrid& grid,
                              const StateView<const double>& y, const double* mass,
                              const FluidFields& fields, const OtherPoints& ghost_points,
                              const GhostParticles& ghosts, std::size_t solid_count,
                              const StateView<double>& dydt, NeighbourLists* lists,
                              const std::int32_t* home_tile) {
  const std::vector<double> partials =
      fluid_rhs_partials(scheme, grid, y, mass, fields, ghost_points, ghosts, solid_count, dydt,
                         lists, HomeTiles{home_tile, nullptr});
  return stage_powers(sum_in_order(partials, fluid_rhs_slots(solid_count)), solid_count, dydt);
}

} // namespace dsph
