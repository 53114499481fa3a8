// The paper's moving cylinder (cases/cylinder.toml, D/dx = 20) end to end: no
// divergence, no particle lost into the body, the ledger's identities to round-off.
#include "case_file.hpp"
#include "geometry/case_scene.hpp"
#include "initial_conditions.hpp"
#include "simulation.hpp"

#include <catch2/catch.hpp>

using namespace dsph;

TEST_CASE("The moving cylinder of the paper runs to tU/D = 18 at D/dx = 20") {
  const io::LoadedCase loaded = io::load_case(DELTASPH_SOURCE_DIR "/cases/cylinder.toml");
  const Case& c = loaded.data;
  REQUIRE(c.reference.L / c.resolution.dx == Approx(20.0));
  const geometry::Scene scene = geometry::build_scene(c);
  Simulation sim(c, initial_particles(c, scene.fluid), geometry::make_solids(c, scene));
  double deepest = 0.0, drag_sum = 0.0;
  long samples = 0;
  while (sim.step_index() < sim.time_step().steps) {
    const bool sample = sim.step_index() % 20 == 0;
    REQUIRE_NOTHROW(sim.step(sample));
    if (!sample)
      continue;
    deepest = std::max(deepest,
                       sim.particles_inside_bodies(0.5 * sim.case_data().resolution.dx).max_depth);
    if (sim.sampled_row().t > 2.0) { // after the start
      // The body's force on the fluid along the motion is the drag on the body.
      const SolidForce& f = sim.sampled_row().powers.force[0];
      drag_sum += f.pressure[0] + f.viscous[0];
      ++samples;
    }
  }
  const double Cd = drag_sum / samples / (0.5 * c.fluid.rho0 * c.reference.L);
  WARN("cylinder D/dx = 20: mean Cd over tU/D in [2, 18] = "
       << Cd << ", deepest particle below the surface " << deepest / c.resolution.dx
       << " dx, Shepard fallbacks " << sim.extension_counts().shepard
       << ", mirror nodes without fluid " << sim.extension_counts().empty);
  // A particle may graze the surface (measured: 0.095 dx deep at most), none enters.
  CHECK(deepest < 0.5 * c.resolution.dx);
  CHECK(sim.extension_counts().empty == 0);
  CHECK(sim.max_relative_identity_residual() < 1e-10);
  CHECK(sim.max_relative_eq17_residual() < 1e-10);
  // Drag of a cylinder at Re = 200 with 20 % blockage, stored from this build: 2 % is
  // far above the round-off of another compiler and far below a 10 % change of the
  // boundary treatment (no ghost pressure term, a wrong u_B). 1.12182 measured with the
  // lattice cut at the surface (1.11877 with the former dx/2 gap round the body).
  CHECK(Cd == Approx(1.12182).epsilon(0.02));
}
