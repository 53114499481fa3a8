// Ghosts in the density gradient and the delta-term of eq. (1)-(2): <grad rho> exact and
// D_i = 0 for a linear density beside a wall, and both against brute-force sums.
#include "fluid/density_gradient.hpp"
#include "fluid/fluid_rhs.hpp"
#include "ghost_plates.hpp"

#include <Eigen/LU>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace dsph;
using namespace dsph::ghost_test;

namespace {

// The density gradient and drho/dt of fluid at rest over a floor of ghosts that carry
// the density field themselves, by the core's passes, with the data to check them.
struct WallPass {
  std::vector<Vec> x, ghost_x, ghost_n;
  std::vector<double> rho, V, ghost_rho, ghost_V, ghost_plane;
  std::vector<Vec> gradient;
  std::vector<double> drho_dt;
};

template <class Density>
WallPass wall_pass(const Case& c, const std::vector<Vec>& x, Density density) {
  const SchemeParameters scheme = make_scheme(c);
  const std::vector<Solid> floor = {plate(Vec(1.0, 0.0), 0.0, columns(2.0), Vec(1.0, 0.0))};
  GhostParticles ghosts;
  ghosts.layout(floor, c.fluid.rho0 * dx * dx);
  ghosts.place(floor, {RigidState{}}, c.domain);
  WallPass w;
  w.x = x;
  w.ghost_plane = ghosts.sight_planes(c.h());
  for (std::size_t g = 0; g < ghosts.size(); ++g) {
    ghosts.density[g] = density(at(ghosts.position, g));
    ghosts.volume[g] = ghosts.mass / ghosts.density[g];
    w.ghost_x.push_back(at(ghosts.position, g));
    w.ghost_n.push_back(at(ghosts.normal, g));
    w.ghost_rho.push_back(ghosts.density[g]);
    w.ghost_V.push_back(ghosts.volume[g]);
  }
  // The grids as Simulation builds them: one cell layout for fluid and ghosts.
  const double pad = 2.0 * c.h() + 2.0 * dx;
  NeighbourGrid grid(c.domain, scheme.kernel.support(), pad);
  NeighbourGrid ghost_grid(c.domain, scheme.kernel.support(), pad);
  OtherPoints ghost_points;
  ghost_points.r = {ghosts.position[0].data(), ghosts.position[1].data()};
  ghost_points.normal = {ghosts.normal[0].data(), ghosts.normal[1].data()};
  ghost_points.plane = w.ghost_plane.data();
  ghost_grid.build(ghost_points.r, ghosts.size());
  ghost_points.grid = &ghost_grid;

  const std::size_t n = x.size();
  const StateLayout layout(n);
  std::vector<double> y_flat(layout.size(), 0.0), dydt_flat(layout.size(), 0.0);
  const StateView<double> y(layout, y_flat.data());
  std::vector<double> mass(n);
  for (std::size_t i = 0; i < n; ++i) {
    y.r[0][i] = x[i][0];
    y.r[1][i] = x[i][1];
    y.rho[i] = density(x[i]);
    mass[i] = c.fluid.rho0 * dx * dx;
    w.rho.push_back(y.rho[i]);
    w.V.push_back(mass[i] / y.rho[i]);
  }
  const StateView<const double> state(layout, y_flat.data());
  FluidFields fields;
  fields.resize(n);
  fields.update_position(c.domain, state.r, n);
  grid.build({fields.position[0].data(), fields.position[1].data()}, n);
  fields.update_pressure_and_volume(scheme, state.rho, mass.data(), n);
  compute_density_gradient(scheme, grid, state.rho, fields, ghost_points, ghosts);
  compute_fluid_rhs(scheme, grid, state, mass.data(), fields, ghost_points, ghosts, 1,
                    StateView<double>(layout, dydt_flat.data()));
  const StateView<const double> dydt(layout, dydt_flat.data());
  for (std::size_t i = 0; i < n; ++i) {
    w.gradient.push_back(at(fields.density_gradient, i));
    w.drho_dt.push_back(dydt.rho[i]);
  }
  return w;
}

// By brute force over all pairs: L_i = [sum_j grad W (x) r_ji V_j]^-1 and <grad rho>_i =
// L_i sum_j (rho_j - rho_i) grad W V_j (eq. 2), ghosts on their side included or not.
std::vector<Vec> reference_gradient(const WendlandC2& kernel, const WallPass& w, bool ghosts) {
  std::vector<Vec> gradient;
  const double support2 = kernel.support() * kernel.support();
  for (std::size_t i = 0; i < w.x.size(); ++i) {
    Mat moment = Mat::Zero();
    Vec raw = Vec::Zero();
    const auto add = [&](const Vec& xj, double rho_j, double V_j) {
      const Vec r_ij = w.x[i] - xj;
      const double r2 = r_ij.squaredNorm();
      if (r2 == 0.0 || r2 >= support2)
        return;
      const Vec grad_W = kernel.gradient_factor(std::sqrt(r2)) * r_ij;
      moment += grad_W * (-r_ij).transpose() * V_j;
      raw += (rho_j - w.rho[i]) * grad_W * V_j;
    };
    for (std::size_t j = 0; j < w.x.size(); ++j)
      add(w.x[j], w.rho[j], w.V[j]);
    for (std::size_t g = 0; ghosts && g < w.ghost_x.size(); ++g)
      if ((w.x[i] - w.ghost_x[g]).dot(w.ghost_n[g]) > w.ghost_plane[g])
        add(w.ghost_x[g], w.ghost_rho[g], w.ghost_V[g]);
    gradient.push_back(moment.inverse() * raw);
  }
  return gradient;
}

// D_i of eq. (2) by brute force, with psi_ji = (rho_j - rho_i) - (<grad rho>_i +
// <grad rho>_j) . r_ji / 2 for fluid j and <grad rho>_i at both ends for a ghost j.
std::vector<double> reference_diffusion(const WendlandC2& kernel, const WallPass& w,
                                        const std::vector<Vec>& gradient) {
  std::vector<double> D;
  const double support2 = kernel.support() * kernel.support();
  for (std::size_t i = 0; i < w.x.size(); ++i) {
    double sum = 0.0;
    const auto add = [&](const Vec& xj, double rho_j, double V_j, const Vec& grad_j) {
      const Vec r_ji = xj - w.x[i];
      const double r2 = r_ji.squaredNorm();
      if (r2 == 0.0 || r2 >= support2)
        return;
      const double psi = (rho_j - w.rho[i]) - 0.5 * (gradient[i] + grad_j).dot(r_ji);
      // 2 r_ji . grad_i W_ij / |r_ji|^2 = -2 F
      sum += psi * (-2.0 * kernel.gradient_factor(std::sqrt(r2))) * V_j;
    };
    for (std::size_t j = 0; j < w.x.size(); ++j)
      add(w.x[j], w.rho[j], w.V[j], gradient[j]);
    for (std::size_t g = 0; g < w.ghost_x.size(); ++g)
      if ((w.x[i] - w.ghost_x[g]).dot(w.ghost_n[g]) > w.ghost_plane[g])
        add(w.ghost_x[g], w.ghost_rho[g], w.ghost_V[g], gradient[i]);
    D.push_back(sum);
  }
  return D;
}

} // namespace

TEST_CASE("Ghosts complete <grad rho> and the delta-term D_i beside a wall (eq. 1-2)",
          "[ghost_extension]") {
  Case c = box_case();
  c.scheme.delta = 0.1;
  const WendlandC2 kernel(c.h());
  const double delta_h_c0 = c.scheme.delta * c.h() * c.fluid.c0;

  SECTION("a linear density: <grad rho> exact and D_i = 0 for every particle") {
    const Vec G(0.03, 0.05);
    const auto density = [&](const Vec& x) { return c.fluid.rho0 + G.dot(x); };
    for (const double amplitude : {0.0, 0.25}) {
      INFO("fluid perturbed by " << amplitude << " dx");
      std::vector<Vec> x = whole_box(c.domain);
      if (amplitude > 0.0)
        x = perturbed(x, amplitude, 3);
      const WallPass w = wall_pass(c, x, density);
      double gradient_error = 0.0, drho_error = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        gradient_error = std::max(gradient_error, (w.gradient[i] - G).norm() / G.norm());
        // drho/dt = delta h c0 D_i at rest; its natural size is delta h c0 |G| / h.
        drho_error = std::max(drho_error, std::abs(w.drho_dt[i]) / (delta_h_c0 * G.norm() / c.h()));
      }
      CHECK(gradient_error < 1e-10);
      CHECK(drho_error < 1e-10);
    }
  }

  SECTION("a quadratic density off the lattice: both against brute-force sums") {
    const auto density = [&](const Vec& x) {
      return c.fluid.rho0 + 0.03 * x[0] + 0.05 * x[1] + 0.02 * x[0] * x[0] - 0.04 * x[0] * x[1] +
             0.06 * x[1] * x[1];
    };
    const WallPass w = wall_pass(c, perturbed(whole_box(c.domain), 0.25, 9), density);
    const std::vector<Vec> gradient = reference_gradient(kernel, w, true);
    const std::vector<Vec> fluid_only = reference_gradient(kernel, w, false);
    const std::vector<double> D = reference_diffusion(kernel, w, gradient);
    double gradient_error = 0.0, ghost_share = 0.0, drho_error = 0.0, D_max = 0.0;
    for (const double Di : D)
      D_max = std::max(D_max, std::abs(delta_h_c0 * Di));
    for (std::size_t i = 0; i < w.x.size(); ++i) {
      gradient_error = std::max(gradient_error, (w.gradient[i] - gradient[i]).norm());
      if (w.x[i][1] < c.h()) // beside the wall, where the ghosts complete the support
        ghost_share = std::max(ghost_share, (gradient[i] - fluid_only[i]).norm());
      drho_error = std::max(drho_error, std::abs(w.drho_dt[i] - delta_h_c0 * D[i]) / D_max);
    }
    CHECK(ghost_share > 1e-3); // the ghosts change the gradient there by that much
    CHECK(D_max > 1e-3);
    CHECK(gradient_error < 1e-12);
    CHECK(drho_error < 1e-10);
  }
}
