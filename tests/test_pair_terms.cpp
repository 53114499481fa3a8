// Pair terms: exact (anti)symmetry, conservation by the full right-hand side, a
// uniform state at rest, and exactness of the renormalised gradient for linear fields.
#include "fluid/density_gradient.hpp"
#include "fluid/initial_conditions.hpp"
#include "fluid/kernel.hpp"
#include "fluid/pair_terms.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace dsph;

namespace {

Case periodic_box(double dx) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  c.resolution.dx = dx;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  return c;
}

// A perturbed periodic lattice with random velocities and densities.
FluidParticles random_state(const Case& c, unsigned seed) {
  FluidParticles p = fill_tank(c);
  perturb_positions(p, 0.2, c.resolution.dx, seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> w(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.u[0][i] = w(rng);
    p.u[1][i] = w(rng);
    p.rho[i] = c.fluid.rho0 * (1.0 + 0.01 * w(rng));
  }
  return p;
}

} // namespace

TEST_CASE("Each pair term is exactly (anti)symmetric under exchange of i and j") {
  const WendlandC2 W(0.05);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> w(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const Vec ri(w(rng) * 0.05, w(rng) * 0.05), rj(w(rng) * 0.05, w(rng) * 0.05);
    const Vec ui(w(rng), w(rng)), uj(w(rng), w(rng));
    const Vec gi(w(rng), w(rng)), gj(w(rng), w(rng));
    const double rho_i = 1 + 0.1 * w(rng), rho_j = 1 + 0.1 * w(rng);
    const Vec r_ij = ri - rj, r_ji = rj - ri;
    const double r2 = r_ij.squaredNorm();
    const Vec grad_ij = W.gradient_factor(std::sqrt(r2)) * r_ij;
    const Vec grad_ji = W.gradient_factor(std::sqrt(r_ji.squaredNorm())) * r_ji;
    CHECK(grad_ij == -grad_ji);
    CHECK(viscous_pi(8.0, uj - ui, r_ij, r2) == viscous_pi(8.0, ui - uj, r_ji, r2));
    // pi_ij as printed in eq. (2), with r_ji.
    CHECK(viscous_pi(8.0, uj - ui, r_ij, r2) == Approx(8.0 * (uj - ui).dot(r_ji) / r2));
    CHECK(delta_psi(rho_i, rho_j, gi, gj, r_ij) == -delta_psi(rho_j, rho_i, gj, gi, r_ji));
    CHECK(delta_psi(rho_i, rho_j, gi, gj, r_ij) ==
          Approx((rho_j - rho_i) - 0.5 * (gi + gj).dot(r_ji)));
    const double F = W.gradient_factor(std::sqrt(r2));
    CHECK(delta_weight(F) == Approx(2.0 * r_ji.dot(grad_ij) / r2));
    CHECK(delta_weight(F) >= 0.0);
    CHECK(divergence_term(uj - ui, grad_ij) == divergence_term(ui - uj, grad_ji));
    // Each operator's pair vector is antisymmetric (momentum kept) and dissipates: its
    // power on the pair, -(u_j - u_i) . f_ij, is >= 0 lost (ledger.hpp). Morris's is
    // 2 (u_i - u_j) r_ij . grad W / r^2 as Morris, Fox & Zhu (1997) print it.
    for (const ViscousOperatorName& op : viscous_operators()) {
      INFO("viscous operator " << op.name);
      const Vec f_ij = viscous_pair(op.value, 8.0, uj - ui, r_ij, r2, F, 1.0);
      const Vec f_ji = viscous_pair(op.value, 8.0, ui - uj, r_ji, r2, F, 1.0);
      CHECK((f_ij + f_ji).norm() <= 1e-15 * f_ij.norm());
      CHECK((uj - ui).dot(f_ij) >= 0.0);
    }
    const Vec morris = viscous_pair(ViscousOperator::morris, 8.0, uj - ui, r_ij, r2, F, 1.0);
    CHECK((morris - 2.0 * r_ij.dot(grad_ij) / r2 * (ui - uj)).norm() <= 1e-12 * morris.norm());
    const Vec monaghan = viscous_pair(ViscousOperator::monaghan, 8.0, uj - ui, r_ij, r2, F, 1.0);
    CHECK((monaghan - viscous_pi(8.0, uj - ui, r_ij, r2) * grad_ij).norm() <=
          1e-12 * monaghan.norm());
  }
}

TEST_CASE("The right-hand side conserves momentum to round-off on a periodic box") {
  const Case c = periodic_box(1.0 / 40);
  Simulation sim(c, random_state(c, 5));
  std::vector<double> dydt;
  sim.derivative(dydt);
  const StateView<const double> d(sim.layout(), dydt.data());
  const std::size_t n = sim.fluid_count();
  Vec momentum_rate = Vec::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec f = sim.mass()[i] * Vec(d.u[0][i], d.u[1][i]);
    momentum_rate += f;
    scale += f.norm();
  }
  CHECK(scale > 0.0);
  CHECK(momentum_rate.norm() < 1e-13 * scale);
}

// With shifting (the default) the particles also move with du_shift, whose kernel-sum
// gradient vanishes on the uniform lattice to round-off (its scale beta U = 4 m/s);
// the paper's scheme moves them with u exactly.
TEST_CASE("A uniform state in uniform motion has a zero right-hand side") {
  const Shifting shifting = GENERATE(Shifting::none, Shifting::delta_plus);
  Case c = periodic_box(1.0 / 32);
  c.scheme.shifting = shifting;
  FluidParticles p = fill_tank(c);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.u[0][i] = 0.3;
    p.u[1][i] = -0.2;
  }
  Simulation sim(c, p);
  std::vector<double> dydt;
  const StagePowers powers = sim.derivative(dydt);
  const StateView<const double> d(sim.layout(), dydt.data());
  double max_acc = 0.0, max_drho = 0.0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    max_acc = std::max({max_acc, std::abs(d.u[0][i]), std::abs(d.u[1][i])});
    max_drho = std::max(max_drho, std::abs(d.rho[i]));
    if (shifting == Shifting::none) {
      CHECK(d.r[0][i] == 0.3);
    } else {
      CHECK(std::abs(d.r[0][i] - 0.3) < 1e-14);
      CHECK(std::abs(d.r[1][i] + 0.2) < 1e-14);
    }
  }
  // Scales: c0^2 rho0 / h = 1600 for accelerations, rho0 U / h = 8 for drho/dt.
  CHECK(max_acc < 1e-12);
  CHECK(max_drho < 1e-12);
  CHECK(std::abs(powers.P_V) < 1e-14);
}

TEST_CASE("The renormalised gradient of a linear field is exact, boundary particles included") {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {0.5, 0.4}, {false, false}};
  c.resolution.dx = 0.02;
  FluidParticles p = fill_tank(c);
  perturb_positions(p, 0.25, c.resolution.dx, 9);
  const Vec slope(0.7, -1.9);
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    p.rho[i] = 1.0 + slope.dot(Vec(p.r[0][i], p.r[1][i]));
  const SchemeParameters scheme = make_scheme(c);
  NeighbourGrid grid(c.domain, scheme.kernel.support(), scheme.kernel.support());
  FluidFields fields;
  fields.resize(n);
  fields.update_position(c.domain, {p.r[0].data(), p.r[1].data()}, n);
  grid.build({fields.position[0].data(), fields.position[1].data()}, n);
  fields.update_pressure_and_volume(scheme, p.rho.data(), p.mass.data(), n);
  compute_density_gradient(scheme, grid, p.rho.data(), fields, OtherPoints{}, GhostParticles{});
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec g(fields.density_gradient[0][i], fields.density_gradient[1][i]);
    worst = std::max(worst, (g - slope).norm());
  }
  CHECK(worst < 1e-11);
}

// The passes sum two neighbours at a time in lanes (lanes.hpp), in their own order; here
// every pair of a disordered periodic box is summed one at a time, over all particles,
// with the pair terms above: the density gradient (with the shifting sum) and eq. (1).
TEST_CASE("The pair loops in lanes give the sums over every pair, one pair at a time") {
  const Shifting shifting = GENERATE(Shifting::none, Shifting::delta_plus);
  const ViscousOperator op = GENERATE(ViscousOperator::morris, ViscousOperator::monaghan);
  Case c = periodic_box(1.0 / 24);
  c.scheme.shifting = shifting;
  c.scheme.viscous_operator = op;
  Simulation sim(c, random_state(c, 9));
  std::vector<double> dydt;
  sim.derivative(dydt);
  const StateView<const double> d(sim.layout(), dydt.data());
  const StateView<const double> y = sim.state();
  const FluidFields& f = sim.fluid_fields();
  const SchemeParameters& s = sim.scheme();
  const WendlandC2& W = s.kernel;
  const std::size_t n = sim.fluid_count();
  const double support2 = W.support() * W.support();
  const double delta_coefficient = s.delta * W.h() * s.eos.c0;
  double worst_gradient = 0, worst_shift = 0, worst_du = 0, worst_drho = 0;
  double scale_gradient = 0, scale_shift = 0, scale_du = 0, scale_drho = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec ri(y.r[0][i], y.r[1][i]), ui(y.u[0][i], y.u[1][i]);
    const Vec grad_i(f.density_gradient[0][i], f.density_gradient[1][i]);
    Mat moment = Mat::Zero();
    Vec raw = Vec::Zero(), shift = Vec::Zero(), pressure = Vec::Zero(), viscous = Vec::Zero();
    double divergence = 0, diffusion = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const Vec r_ij(c.domain.displacement(0, ri[0], y.r[0][j]),
                     c.domain.displacement(1, ri[1], y.r[1][j]));
      const double r2 = r_ij.squaredNorm();
      if (!(r2 < support2 && r2 > 0.0))
        continue;
      const double r = std::sqrt(r2), Vj = f.volume[j];
      const Vec gradW = W.gradient_factor(r) * r_ij;
      moment -= (gradW * Vj) * r_ij.transpose();
      raw += (y.rho[j] - y.rho[i]) * gradW * Vj;
      shift += s.shift.weight(W.value(r)) * gradW * Vj;
      const Vec u_ji = Vec(y.u[0][j], y.u[1][j]) - ui;
      const Vec grad_j(f.density_gradient[0][j], f.density_gradient[1][j]);
      divergence += divergence_term(u_ji, gradW) * Vj;
      diffusion += delta_psi(y.rho[i], y.rho[j], grad_i, grad_j, r_ij) *
                   delta_weight(W.gradient_factor(r)) * Vj;
      pressure += (f.pressure[i] + f.pressure[j]) * Vj * gradW;
      viscous +=
          viscous_pair(op, SchemeParameters::viscous_K, u_ji, r_ij, r2, W.gradient_factor(r), Vj);
    }
    const Vec gradient = renormalise(moment, raw);
    const Vec du = (-pressure + s.mu * viscous) / y.rho[i];
    const double drho = -y.rho[i] * divergence + delta_coefficient * diffusion;
    worst_gradient = std::max(worst_gradient, (gradient - grad_i).norm());
    scale_gradient = std::max(scale_gradient, gradient.norm());
    worst_du = std::max(worst_du, (du - Vec(d.u[0][i], d.u[1][i])).norm());
    scale_du = std::max(scale_du, du.norm());
    worst_drho = std::max(worst_drho, std::abs(drho - d.rho[i]));
    scale_drho = std::max(scale_drho, std::abs(drho));
    if (shifting != Shifting::none) {
      const Vec du_shift = -s.shift.speed * shift;
      const Vec moved(d.r[0][i] - ui[0], d.r[1][i] - ui[1]);
      worst_shift = std::max(worst_shift, (du_shift - moved).norm());
      scale_shift = std::max(scale_shift, du_shift.norm());
    } else {
      CHECK(d.r[0][i] == ui[0]);
    }
  }
  INFO("largest differences (relative to the largest value): gradient "
       << worst_gradient / scale_gradient << ", du/dt " << worst_du / scale_du << ", drho/dt "
       << worst_drho / scale_drho << ", du_shift " << worst_shift / std::max(scale_shift, 1e-300));
  CHECK(scale_du > 1.0);
  CHECK(worst_gradient < 1e-12 * scale_gradient);
  CHECK(worst_du < 1e-12 * scale_du);
  CHECK(worst_drho < 1e-12 * scale_drho);
  if (shifting != Shifting::none) {
    CHECK(scale_shift > 0.0);
    CHECK(worst_shift < 1e-12 * scale_shift);
  }
}
