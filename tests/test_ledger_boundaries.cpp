// The energy ledger with solids (eq. 13-21): identities to round-off at every stage
// for each viscous extension, signs the paper proves, per-solid columns adding up,
// and the integrated balance converging like dt^4.
#include "boundary_scene.hpp"
#include "fluid/initial_conditions.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace dsph;
using namespace dsph::boundary_test;

TEST_CASE("Ledger identities hold to 1e-10 at every stage for each viscous extension") {
  for (const ViscousExtensionName& e : viscous_extensions()) {
    INFO("viscous extension " << e.name);
    Case c = moving_body_case(e.value);
    c.scheme.shifting = Shifting::none;
    Simulation sim = make_simulation(c);
    long stages = 0, positive_delta = 0, dPV_positive = 0;
    double worst_split = 0.0, largest_delta = 0.0;
    double Q_V = 0.0;
    sim.set_stage_observer([&](double, const StagePowers& p) {
      ++stages;
      CHECK(p.P_V <= 0.0);
      if (p.P_delta > 0.0) {
        ++positive_delta;
        largest_delta = std::max(largest_delta, p.P_delta / std::abs(p.P_V));
      }
      if (p.boundary.dP_V > 0.0)
        ++dPV_positive;
      // Per-solid columns add up to the totals.
      BoundaryPowers sum;
      for (const BoundaryPowers& b : p.solid)
        sum += b;
      worst_split = std::max({worst_split, std::abs(sum.Ps() - p.boundary.Ps()),
                              std::abs(sum.dP_V - p.boundary.dP_V)});
    });
    for (int s = 0; s < 12; ++s) {
      sim.step(true);
      CHECK(sim.sampled_row().Q_V >= Q_V); // Q_V never decreases
      Q_V = sim.sampled_row().Q_V;
    }
    CHECK(stages == 48);
    CHECK(sim.max_relative_identity_residual() < 1e-10);
    CHECK(sim.max_relative_eq17_residual() < 1e-10);
    CHECK(worst_split < 1e-12);
    if (e.value == ViscousExtension::u0m)
      CHECK(dPV_positive == 0); // section III-C: dP_V <= 0 with u0m
    WARN(e.name << ": P_delta > 0 at " << positive_delta << " of " << stages << " stages, at most "
                << largest_delta << " |P_V|; dP_V > 0 at " << dPV_positive << " stages");
  }
}

namespace {

// The moving, turning ellipse under gravity, with fluid-ghost pairs on every side of the
// body, stepped 12 times with the stage checks on: the identity's and eq. (17)'s worst
// relative residuals, and the largest |P_shift| against the largest term of a stage.
struct TransportPowers {
  double identity = 0.0, eq17 = 0.0, largest_shift = 0.0, largest_scale = 0.0, W_shift = 0.0;
  double balance = 0.0; // |eq. (21)'s residual| at the end, W_shift in it
};

TransportPowers transport_powers(Shifting shifting, WallTransport walls) {
  Case c = moving_body_case(ViscousExtension::u0m);
  c.scheme.shifting = shifting;
  c.scheme.wall_transport = walls;
  Simulation sim = make_simulation(c);
  TransportPowers t;
  sim.set_stage_observer([&](double, const StagePowers& p) {
    t.largest_shift = std::max(t.largest_shift, std::abs(p.P_shift));
    t.largest_scale = std::max(t.largest_scale, p.scale());
  });
  for (int s = 0; s < 12; ++s)
    sim.step(true);
  t.identity = sim.max_relative_identity_residual();
  t.eq17 = sim.max_relative_eq17_residual();
  t.W_shift = sim.sampled_row().W_shift;
  t.balance = std::abs(sim.sampled_row().balance_residual);
  // Without P_shift in the identity its residual would be this large.
  WARN("largest |P_shift| " << t.largest_shift << " against a largest term " << t.largest_scale);
  return t;
}

} // namespace

TEST_CASE("With delta_plus shifting the identity holds to 1e-10 at every stage, P_shift in it") {
  // P_shift = -sum m g . du_shift.
  const TransportPowers t = transport_powers(Shifting::delta_plus, WallTransport::fluid);
  CHECK(t.identity < 1e-10);
  CHECK(t.eq17 < 1e-10);
  CHECK(t.largest_shift > 1e-6 * t.largest_scale);
  CHECK(t.W_shift != 0.0);
  // The integrated balance eq. (21) closes with W_shift in it, to the time stepping's
  // error (measured: 4.0e-6 against W_shift = -3.4e-4 after 12 steps); with W_shift's sign
  // flipped the residual would be 2 |W_shift|.
  WARN("balance residual " << t.balance << " against W_shift " << t.W_shift);
  CHECK(t.balance < 0.1 * std::abs(t.W_shift));
}

TEST_CASE("With the walls' no-penetration transport the identity holds to 1e-10 at every "
          "stage, its power in P_shift") {
  // Without shifting P_shift is the work of gravity along the walls' correction alone,
  // -sum m g . c_i (wall_transport.hpp).
  const TransportPowers t = transport_powers(Shifting::none, WallTransport::no_penetration);
  CHECK(t.identity < 1e-10);
  CHECK(t.eq17 < 1e-10);
  CHECK(t.largest_shift > 1e-6 * t.largest_scale);
}

namespace {

// The moving cylinder over its start, with or without shifting, at a given cfl.
Case balance_case(Shifting shifting, double cfl) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {5.0, 2.5}, {false, false}};
  c.resolution.dx = 0.1;
  c.fluid.nu = 0.005;
  c.fluid.c0 = 10.0;
  c.fluid.p_background = 2.0;
  c.scheme.cfl = cfl;
  c.scheme.shifting = shifting;
  c.time.end = 0.5;
  Case::Body b;
  b.shape.name = "cylinder";
  b.shape.shape = "circle";
  b.shape.center = Vec(1.5, 1.25);
  b.shape.radius = 0.5;
  b.motion.law = MotionLawKind::ramp;
  b.motion.velocity = Vec(1.0, 0.0);
  b.motion.t_ramp = 0.5;
  c.bodies = {b};
  return c;
}

double relative_balance_residual(const Case& c) {
  Simulation sim = make_simulation(c);
  while (sim.step_index() < sim.time_step().steps)
    sim.step();
  const LedgerRow row = sim.current_row();
  const double largest =
      std::max({std::abs(row.energies.E_M()), std::abs(row.energies.E_C), std::abs(row.Q_V),
                std::abs(row.W_bf), std::abs(row.W_s), std::abs(row.W_shift)});
  return std::abs(row.balance_residual) / largest;
}

// The relative balance residual at cfl 1 over that at cfl 0.5 (16 for dt^4).
double balance_ratio(Shifting shifting, SurfaceCells cells = SurfaceCells::split) {
  Case coarse_case = balance_case(shifting, 1.0), fine_case = balance_case(shifting, 0.5);
  coarse_case.scheme.surface_cells = fine_case.scheme.surface_cells = cells;
  const double coarse = relative_balance_residual(coarse_case);
  const double fine = relative_balance_residual(fine_case);
  WARN("relative balance residual " << coarse << " at cfl 1, " << fine << " at cfl 0.5: ratio "
                                    << coarse / fine);
  return coarse / fine;
}

} // namespace

TEST_CASE("Balance residual with delta_plus shifting falls like dt^4") {
  // The moving cylinder, its particles carried by u + du_shift: 1.4e-6 at cfl 1, 1.5e-8
  // at 0.5 (measured; 1.6e-6 and 7e-9 without shifting). Not dt^4, measured: a square
  // (ratio 3.8 to 4.7 with or without shifting), and this cylinder under gravity from a
  // hydrostatic start with shifting (2.1e-8, 6.1e-9: ratio 3.4; 42 without shifting). In
  // both, particles cross the plane behind which a ghost is hidden from them (a split
  // ghost's dividing line, a tank corner's sight plane), and the right-hand side jumps
  // there: RK4 is then second order. P_shift itself is checked by the identity above.
  // With the cells split at the outline (the default) this cylinder is one of those too:
  // 4.0e-7 and 1.2e-7, ratio 3.4 (2.7 without the walls' transport, so not its layer); its
  // split first layer starts off the kernel sum's balance (test_initial_scene.cpp) and the
  // shift moves it at once. Whole cells, as here: 1.4e-6 and 4.4e-9, ratio 322. The
  // ellipse's thin ends below and the towed body on springs hold dt^4 split.
  WARN("split cells: ratio " << balance_ratio(Shifting::delta_plus, SurfaceCells::split));
  CHECK(balance_ratio(Shifting::delta_plus, SurfaceCells::whole) >= 8.0);
}

TEST_CASE("Balance residual of the moving cylinder falls like dt^4 when the cfl halves") {
  CHECK(balance_ratio(Shifting::none) >= 8.0);
}

namespace {

// The paper's inclined ellipse (major axis 1, minor 0.4, 20 degrees) at D/dx = 16 over its
// start: its ends, of radius 1.3 dx, hold ghosts split between the two faces.
Case thin_end_case(CornerContinuity corner, double cfl) {
  Case c = balance_case(Shifting::delta_plus, cfl);
  c.resolution.dx = 1.0 / 16.0;
  c.time.end = 1.0;
  c.scheme.corner_continuity = corner;
  Case::Body& b = c.bodies[0];
  b.shape.name = "ellipse";
  b.shape.shape = "ellipse";
  b.shape.semi_axes = Vec(0.5, 0.2);
  b.shape.angle_deg = 20.0;
  b.motion.t_ramp = 1.0;
  return c;
}

double thin_end_ratio(CornerContinuity corner) {
  const double coarse = relative_balance_residual(thin_end_case(corner, 1.0));
  const double fine = relative_balance_residual(thin_end_case(corner, 0.5));
  WARN(corner_continuity_name(corner) << ": relative balance residual " << coarse << " at cfl 1, "
                                      << fine << " at cfl 0.5: ratio " << coarse / fine);
  return coarse / fine;
}

} // namespace

TEST_CASE("Round the ellipse's thin ends the balance falls faster with the body's velocity in "
          "continuity at their split ghosts") {
  const double body = thin_end_ratio(CornerContinuity::body);
  const double mirror = thin_end_ratio(CornerContinuity::mirror);
  CHECK(body >= 8.0);
  CHECK(mirror < 8.0);
}

TEST_CASE("Inviscid periodic box with delta = 0: E_M + E_C constant up to O(dt^4)") {
  double drift[2];
  for (int k = 0; k < 2; ++k) {
    Case c;
    c.domain = Domain{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
    c.resolution.dx = 1.0 / 32;
    c.fluid.nu = 0.0;
    c.fluid.c0 = 10.0;
    c.scheme.delta = 0.0;
    c.scheme.cfl = k == 0 ? 1.0 : 0.5;
    c.time.end = 0.2;
    c.initial.flow = InitialFlow::taylor_green;
    Simulation sim = make_simulation(c);
    const double E0 = sim.initial_energies().E_M() + sim.initial_energies().E_C;
    while (sim.step_index() < sim.time_step().steps)
      sim.step();
    const LedgerRow row = sim.current_row();
    CHECK(row.Q_V == 0.0);
    CHECK(row.Q_delta == 0.0);
    drift[k] = std::abs(row.energies.E_M() + row.energies.E_C - E0) / E0;
  }
  WARN("inviscid energy drift " << drift[0] << " at cfl 1, " << drift[1] << " at cfl 0.5");
  CHECK(drift[0] < 1e-5);
  CHECK(drift[0] / drift[1] >= 8.0);
}
