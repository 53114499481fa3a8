// The paper's two cases at low resolution: the moving cylinder over its start against
// stored reference values, and the ellipse through its stop to tU/D = 25.
#include "boundary_scene.hpp"
#include "fluid/initial_conditions.hpp"
#include "io/case_file.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>

using namespace dsph;
using namespace dsph::boundary_test;

TEST_CASE("Regression: the cylinder at D/dx = 10 to tU/D = 3 gives the stored ledger") {
  const io::LoadedCase loaded =
      io::load_case(DELTASPH_SOURCE_DIR "/cases/cylinder.toml",
                    {"resolution.D_over_dx=10", "time.end=3.0", "trackers.spacing=0.2"});
  Simulation sim = make_simulation(loaded.data);
  while (sim.step_index() < sim.time_step().steps)
    sim.step();
  const LedgerRow row = sim.current_row();
  const BoundaryPowers& b = row.powers.boundary;
  // Stored from a build (GCC 12, -O3 -march=x86-64-v2 -ffp-contract=off) that summed
  // pairs one neighbour at a time; in 2 lanes (lanes.hpp) they stay within 1e-9. Bitwise
  // the same for any thread count. A change to the scheme changes them: check the
  // change's physics, then store the new values here with the reason in the commit.
  const double tolerance = 1e-9; // relative; round-off drift only
  INFO(std::setprecision(17) << "E_K " << row.energies.E_K << " E_C " << row.energies.E_C << " Q_V "
                             << row.Q_V << " W_bf " << row.W_bf << " W_s " << row.W_s << " dW "
                             << row.dW << " Ps_P " << b.Ps_P << " Pbf_V " << b.Pbf_V << " Fx_p "
                             << row.powers.force[0].pressure[0]);
  CHECK(row.energies.E_K == Approx(0.64084436957765856).epsilon(tolerance));
  CHECK(row.energies.E_C == Approx(-0.09310688679288405).epsilon(tolerance));
  CHECK(row.Q_V == Approx(0.26511279642750951).epsilon(tolerance));
  CHECK(row.W_bf == Approx(1.3780839808375984).epsilon(tolerance));
  CHECK(row.W_s == Approx(1.0451038752583006).epsilon(tolerance));
  CHECK(row.dW == Approx(-0.3329801055792993).epsilon(tolerance));
  CHECK(b.Ps_P == Approx(-0.00090579438789094215).epsilon(tolerance));
  CHECK(b.Pbf_V == Approx(0.1140814281365721).epsilon(tolerance));
  CHECK(row.powers.force[0].pressure[0] == Approx(0.19906323029996945).epsilon(tolerance));
  CHECK(sim.max_relative_identity_residual() < 1e-10);
  CHECK(sim.max_relative_eq17_residual() < 1e-10);
}

TEST_CASE("The ellipse at D/dx = 16 to tU/D = 25: no work after the stop, Ps_V decays") {
  const io::LoadedCase loaded = io::load_case(DELTASPH_SOURCE_DIR "/cases/ellipse.toml",
                                              {"resolution.D_over_dx=16", "trackers.spacing=0.2"});
  const Case& c = loaded.data;
  REQUIRE(c.time.end == 25.0);
  Simulation sim = make_simulation(c);
  double largest_Pbf_V_after_stop = 0.0, largest_power = 0.0;
  double Ps_V_cruise = 0.0, Pbf_V_cruise = 0.0, Ps_V_early = 0.0, Ps_V_late = 0.0;
  double Cd_cruise = 0.0, Cl_cruise = 0.0;
  long n_cruise = 0, n_early = 0, n_late = 0;
  while (sim.step_index() < sim.time_step().steps) {
    const bool sample = sim.step_index() % 10 == 0;
    REQUIRE_NOTHROW(sim.step(sample));
    if (!sample)
      continue;
    const LedgerRow& row = sim.sampled_row();
    const BoundaryPowers& b = row.powers.boundary;
    largest_power = std::max(largest_power, row.powers.scale());
    if (row.t > 15.0 && row.t < 18.0) {
      Ps_V_cruise += std::abs(b.Ps_V);
      Pbf_V_cruise += b.Pbf_V;
      // The force of the body on the fluid along the motion (+x) is the drag on it.
      const SolidForce& f = row.powers.force[0];
      Cd_cruise += f.pressure[0] + f.viscous[0];
      Cl_cruise -= f.pressure[1] + f.viscous[1];
      ++n_cruise;
    }
    if (row.t > 19.0) {
      largest_Pbf_V_after_stop = std::max(largest_Pbf_V_after_stop, std::abs(b.Pbf_V));
      if (row.t < 20.0) {
        Ps_V_early += std::abs(b.Ps_V);
        ++n_early;
      }
      if (row.t > 24.0) {
        Ps_V_late += std::abs(b.Ps_V);
        ++n_late;
      }
    }
  }
  Ps_V_cruise /= n_cruise;
  Pbf_V_cruise /= n_cruise;
  const double q = 0.5 * c.fluid.rho0 * c.reference.U * c.reference.U * c.reference.L;
  Cd_cruise /= n_cruise * q;
  Cl_cruise /= n_cruise * q;
  Ps_V_early /= n_early;
  Ps_V_late /= n_late;
  WARN("ellipse D/dx = 16: mean |Ps_V| cruise "
       << Ps_V_cruise << ", tU/D in [19, 20] " << Ps_V_early << ", [24, 25] " << Ps_V_late
       << "; largest |Pbf_V| after the stop " << largest_Pbf_V_after_stop << "; Cd " << Cd_cruise
       << ", Cl " << Cl_cruise << " over tU/D in [15, 18]");
  // While the body moves it does viscous work (measured 0.135 W/m cruising); once at
  // rest u_B = 0 exactly, and so is Pbf_V (true by construction of the motion law; kept
  // as a check of the ledger's columns, not of the physics).
  CHECK(Pbf_V_cruise > 0.05);
  CHECK(largest_Pbf_V_after_stop == 0.0);
  // The cruising drag and lift of the inclined ellipse. With the lattice cut at the
  // surface and the ghosts split at the tips (whose radius is 1.3 dx here) they moved
  // from 0.669 and 0.413 (dx/2 gap, no split): the tips are under-resolved and fluid
  // still gets into them, one particle at a time, so these forces are not converged,
  // and the flow carries round-off into them: the same scheme summed in three orders
  // (neighbour by neighbour, as before 2026-12-18; in 2 lanes, this build; in 4 lanes,
  // -DDELTASPH_LANES=4) gave Cd 0.587, 0.604, 0.581 and Cl 0.469, 0.493, 0.513. The
  // checks take the three's mean and 1.5 times the largest departure from it (2.2 % and
  // 4.6 %): they catch a change of the boundary of 10 % in Cl, not a change of compiler.
  CHECK(Cd_cruise == Approx(0.5909).epsilon(0.034));
  CHECK(Cl_cruise == Approx(0.4917).epsilon(0.07));
  // Measured over [19, 20] and [24, 25]: 0.0379 and 0.0050 (7.5 times less) summed one
  // neighbour at a time, 0.0408 and 0.0082 (5.0) in 2 lanes, 0.0386 and 0.0047 (8.3) in 4;
  // 0.025 cruising.
  CHECK(Ps_V_late < Ps_V_early / 3.0);
  CHECK(sim.max_relative_identity_residual() < 1e-10);
  CHECK(sim.max_relative_eq17_residual() < 1e-10);
}
