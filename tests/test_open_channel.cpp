// Open sides against what physics fixes (open_boundary.hpp): a uniform stream through an
// empty box keeps its speed and its mass, Poiseuille flow enters and leaves a channel
// with its parabola, a sound pulse leaves through the outflow where a wall sends it
// back, and the ledger's identity holds at every stage with the open sides' columns,
// its balance falling like dt^4.
#include "boundary_scene.hpp"
#include "io/case_file.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace dsph;
using boundary_test::make_simulation;

namespace {

Inflow inflow(double U, InflowProfile profile, double t_ramp) {
  Inflow in;
  in.side = TankSide{0, 0};
  in.profile = profile;
  in.speed = U;
  in.start = InflowStart::ramp;
  in.start_law.law = MotionLawKind::ramp;
  in.start_law.velocity = Vec(1.0, 0.0);
  in.start_law.t_ramp = t_ramp;
  return in;
}

Outflow outflow(OutflowTreatment treatment, double relaxation) {
  Outflow out;
  out.side = TankSide{0, 1};
  out.treatment = treatment;
  out.relaxation_time = relaxation;
  return out;
}

// A channel [0, L] x [0, H] with an inflow on the left and an outflow on the right.
Case channel(double L, double H, double dx, bool periodic_y, const Inflow& in) {
  Case c;
  c.fluid.rho0 = 1.0;
  c.fluid.c0 = 10.0;
  c.fluid.p_background = 1.0;
  c.domain.lo = {0.0, 0.0};
  c.domain.hi = {L, H};
  c.domain.periodic = {false, periodic_y};
  c.domain.open[0] = {true, true};
  c.resolution.dx = dx;
  c.open.inflow = in;
  c.open.outflow = outflow(OutflowTreatment::characteristic, 2.0 * L / c.fluid.c0);
  return c;
}

} // namespace

// Started from the stream itself. Started from rest instead (a ramp over 0.5 s), the
// box is compressed by the start's sound (+7.5 % of mass at t = 0.45 s, -4.5 % at 1.4 s),
// and holds its mass to the particle from t = 5 s on (measured).
TEST_CASE("A uniform stream through an empty box periodic across keeps the inflow's speed within "
          "0.5 % and its mass within 0.5 % over 10 flow-throughs") {
  // 100 columns: one column of particles more or less, as they cross a side between steps,
  // would be 1 % of the mass.
  Inflow in = inflow(1.0, InflowProfile::uniform, 0.5);
  in.start = InflowStart::impulsive; // into the stream already there
  Case c = channel(2.0, 0.24, 0.02, true, in);
  c.initial.velocity = Vec(1.0, 0.0);
  c.fluid.nu = 0.01;
  c.time.end = 20.0; // 10 times L / U
  Simulation sim = make_simulation(c);
  const double m = sim.mass()[0];
  const double M0 = m * static_cast<double>(sim.fluid_count());
  double worst_mass = 0.0;
  while (sim.step_index() < sim.time_step().steps) {
    sim.step();
    worst_mass = std::max(worst_mass, std::abs(m * sim.fluid_count() / M0 - 1.0));
  }
  const StateView<const double> y = sim.state();
  double u = 0.0, v = 0.0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    u += y.u[0][i];
    v += y.u[1][i];
  }
  u /= static_cast<double>(sim.fluid_count());
  v /= static_cast<double>(sim.fluid_count());
  INFO("mean u " << u << ", v " << v << ", worst mass " << worst_mass);
  CHECK(std::abs(u - 1.0) < 0.005);
  CHECK(std::abs(v) < 0.005);
  CHECK(worst_mass < 0.005);
  CHECK(sim.open_tally()[0].entered > 9 * 1200); // the box's 1200 particles about ten times over
  WARN("uniform stream, 10 flow-throughs: mean u/U = " << u << ", worst |M/M0 - 1| " << worst_mass);
}

namespace {

// The mean density of the fluid within [x0, x1].
double mean_density(const Simulation& sim, double x0, double x1) {
  const StateView<const double> y = sim.state();
  double sum = 0.0, n = 0.0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i)
    if (y.r[0][i] >= x0 && y.r[0][i] <= x1) {
      sum += y.rho[i];
      n += 1.0;
    }
  return sum / n;
}

// The largest gap, over the lattice rows of the particles within [x0, x1], between the
// fluid's mass flux rho u / rho_in and the parabola 4 U y (H - y) / H^2 the inflow brings
// at density rho_in, over U. The weakly compressible fluid is lighter downstream, where
// its pressure has fallen by 8 mu U L / H^2 (2.4 % of rho0 c0^2 along this channel): a
// steady flow carries the inflow's mass flux, rho u = rho_in u_in(y), faster there.
double profile_error(const Simulation& sim, double x0, double x1, double H, double U,
                     double rho_in) {
  const StateView<const double> y = sim.state();
  const double dx = sim.case_data().resolution.dx;
  const std::size_t rows = static_cast<std::size_t>(std::lround(H / dx));
  std::vector<double> sum(rows, 0.0), exact(rows, 0.0), count(rows, 0.0);
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    if (y.r[0][i] < x0 || y.r[0][i] > x1)
      continue;
    const std::size_t row =
        std::min(rows - 1, static_cast<std::size_t>(std::max(0.0, y.r[1][i] / dx)));
    sum[row] += y.rho[i] * y.u[0][i] / rho_in;
    exact[row] += 4.0 * U * y.r[1][i] * (H - y.r[1][i]) / (H * H);
    count[row] += 1.0;
  }
  double worst = 0.0;
  for (std::size_t r = 0; r < rows; ++r)
    if (count[r] > 0)
      worst = std::max(worst, std::abs(sum[r] - exact[r]) / count[r] / U);
  return worst;
}

// Poiseuille flow at Re = U H / nu = 10 from rest through a channel 3 H long at H / dx, to
// t = 12 s (it settles over H^2 / nu = 10 s): the profile error near its outflow, and at
// mid-length.
struct ChannelErrors {
  double outflow = 0.0, middle = 0.0;
};
ChannelErrors channel_profile_error(double H_over_dx, double h_over_dx, ViscousExtension e) {
  const double H = 1.0, L = 3.0, U = 1.0;
  Case c = channel(L, H, H / H_over_dx, false, inflow(U, InflowProfile::parabolic, 0.5));
  c.fluid.nu = 0.1;
  c.time.end = 12.0;
  c.resolution.h_over_dx = h_over_dx;
  c.scheme.viscous_extension = e;
  Simulation sim = make_simulation(c);
  while (sim.step_index() < sim.time_step().steps)
    sim.step();
  const double rho_in = mean_density(sim, 0.0, 0.1);
  return {profile_error(sim, L - 0.5, L - 0.2, H, U, rho_in),
          profile_error(sim, 0.5 * L - 0.2, 0.5 * L + 0.2, H, U, rho_in)};
}

} // namespace

// Measured (largest row error of rho u / rho_in near the outflow, and at mid-length, of
// U): 1.07 % (0.89 %) at H/dx = 20 and 0.33 % (0.30 %) at H/dx = 40 with h/dx = 3 and
// noslip_mirror; with the defaults (h/dx = 2, u0m) 9.9 % (9.7 %) at H/dx = 20, the wall's
// own error (the periodic test_boundaries' Poiseuille: u0m 10.2 % at h/dx = 2), which the
// open sides do not add to. Without the density in the flux the outflow's rows read
// 1.8 % at H/dx = 40: the compressible fluid's speed-up, not an error of the sides.
TEST_CASE("Poiseuille flow into and out of a channel: the parabola within 1 % near the outflow, "
          "as at mid-length") {
  const ChannelErrors e40 = channel_profile_error(40, 3.0, ViscousExtension::noslip_mirror);
  WARN("channel at H/dx = 40, h/dx = 3, noslip_mirror: " << e40.outflow << " U near the outflow, "
                                                         << e40.middle << " at mid-length");
  CHECK(e40.outflow < 0.01);
  CHECK(e40.outflow < e40.middle + 0.002);
}

namespace {

// A pulse of sound p' = A exp(-((x - x0) / w)^2), u' = p' / (rho0 c0), running towards +x
// along a box periodic in y, from x0 = 2 in [0, 4], a wall on the left. Returns the
// largest |p - p_b| at x = 3 while the pulse passes (t < 0.2 s) and after it came back
// from the right side (0.22 < t < 0.42 s, before what the left wall sends could arrive).
struct Echo {
  double incident = 0.0, reflected = 0.0;
};
Echo sound_pulse(bool open_right, OutflowTreatment treatment) {
  Case c;
  c.fluid.rho0 = 1.0;
  c.fluid.c0 = 10.0;
  c.fluid.nu = 1e-4;
  c.fluid.p_background = 1.0;
  c.domain.lo = {0.0, 0.0};
  c.domain.hi = {4.0, 0.24};
  c.domain.periodic = {false, true};
  c.resolution.dx = 0.02;
  c.time.end = 0.42;
  if (open_right) {
    c.domain.open[0][1] = true;
    c.open.outflow = outflow(treatment, 2.0 * 4.0 / c.fluid.c0);
  }
  const geometry::Scene scene = geometry::build_scene(c);
  FluidParticles fluid = initial_particles(c, scene.fluid, scene.fluid_volume);
  const double A = 0.01 * c.fluid.rho0 * c.fluid.c0 * c.fluid.c0, w = 0.1;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const double p = A * std::exp(-std::pow((fluid.r[0][i] - 2.0) / w, 2));
    fluid.rho[i] = c.fluid.rho0 + p / (c.fluid.c0 * c.fluid.c0);
    fluid.u[0][i] = p / (c.fluid.rho0 * c.fluid.c0);
    fluid.mass[i] = fluid.rho[i] * c.resolution.dx * c.resolution.dx;
  }
  Simulation sim(c, std::move(fluid), geometry::make_solids(c, scene));
  Echo echo;
  while (sim.step_index() < sim.time_step().steps) {
    sim.step();
    const double p = sim.probe({Vec(3.0, 0.12)})[0].p - c.fluid.p_background;
    if (sim.time() < 0.2)
      echo.incident = std::max(echo.incident, std::abs(p));
    else if (sim.time() > 0.22)
      echo.reflected = std::max(echo.reflected, std::abs(p));
  }
  return echo;
}

} // namespace

TEST_CASE("A sound pulse leaves through the characteristic outflow, where a wall sends it back") {
  const Echo open = sound_pulse(true, OutflowTreatment::characteristic);
  const Echo wall = sound_pulse(false, OutflowTreatment::characteristic);
  const Echo held = sound_pulse(true, OutflowTreatment::pressure);
  const Echo copied = sound_pulse(true, OutflowTreatment::zero_gradient);
  WARN("sound pulse, reflected over incident amplitude at x = 3: characteristic "
       << open.reflected / open.incident << ", wall " << wall.reflected / wall.incident
       << ", pressure " << held.reflected / held.incident << ", zero_gradient "
       << copied.reflected / copied.incident);
  CHECK(open.reflected < 0.05 * open.incident);
  CHECK(wall.reflected > 0.5 * wall.incident);
}

namespace {

// The shipped Schäfer-Turek 2D-1 case at D/dx = 10 while its inflow starts (particles
// come in and go out at every step), under gravity across the channel from a hydrostatic
// start so that the potential energy the particles carry counts too.
Case started_channel(double cfl) {
  io::LoadedCase loaded = io::load_case(DELTASPH_SOURCE_DIR "/cases/schaefer_turek_2d1.toml",
                                        {"resolution.D_over_dx=10", "time.end=0.6"});
  Case c = loaded.data;
  c.fluid.gravity = Vec(0.0, -1.0);
  c.initial.flow = InitialFlow::hydrostatic;
  c.fluid.p_background = 0.5;
  c.open.outflow->pressure = std::nan("");
  c.scheme.cfl = cfl;
  return c;
}

} // namespace

// Measured: the identity to 3.8e-15 of the stage's largest term; the balance at t = 0.6 s
// -8.8e-8 J/m at cfl 1 and 1.9e-9 at cfl 0.5 (ratio 46), with 2.8e-3 J/m carried in and
// 1.3e-3 out.
TEST_CASE("With an inflow, an outflow and a body the ledger's identity holds at every stage, and "
          "its balance with the energy carried falls like dt^4") {
  Simulation sim = make_simulation(started_channel(1.0));
  long stages = 0;
  double largest_open = 0.0;
  sim.set_stage_observer([&](double, const StagePowers& p) {
    ++stages;
    for (std::size_t s = p.solid.size() - 2; s < p.solid.size(); ++s) // inflow, outflow
      largest_open = std::max(largest_open, std::abs(p.solid[s].Ps()));
  });
  while (sim.step_index() < sim.time_step().steps)
    sim.step(true);
  const LedgerRow coarse = sim.current_row();
  CHECK(stages >= 4 * sim.time_step().steps);
  CHECK(sim.max_relative_identity_residual() < 1e-10);
  CHECK(sim.max_relative_eq17_residual() < 1e-10);
  CHECK(largest_open > 1e-3 * std::abs(coarse.powers.scale())); // the open sides work
  CHECK(sim.open_tally()[0].entered > 0);
  CHECK(sim.open_tally()[1].left > 0);
  REQUIRE(coarse.carried.size() == 2);

  Simulation fine = make_simulation(started_channel(0.5));
  while (fine.step_index() < fine.time_step().steps)
    fine.step();
  const LedgerRow half = fine.current_row();
  const double ratio = std::abs(coarse.balance_residual / half.balance_residual);
  WARN("open channel under gravity: identity "
       << sim.max_relative_identity_residual() << ", balance " << coarse.balance_residual
       << " at cfl 1, " << half.balance_residual << " at cfl 0.5 (ratio " << ratio
       << "), carried in " << coarse.carried[0] << ", out " << coarse.carried[1]);
  CHECK(ratio > 10.0);
}
