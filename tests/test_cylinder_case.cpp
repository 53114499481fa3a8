// The paper's moving cylinder (cases/cylinder.toml, D/dx = 20) end to end: no
// divergence, no particle lost into the body, the ledger's identities to round-off.
#include "fluid/initial_conditions.hpp"
#include "geometry/case_scene.hpp"
#include "io/case_file.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace dsph;

TEST_CASE("The moving cylinder of the paper runs to tU/D = 18 at D/dx = 20") {
  const io::LoadedCase loaded = io::load_case(DELTASPH_SOURCE_DIR "/cases/cylinder.toml");
  const Case& c = loaded.data;
  REQUIRE(c.reference.L / c.resolution.dx == Approx(20.0));
  const geometry::Scene scene = geometry::build_scene(c);
  Simulation sim(c, initial_particles(c, scene.fluid, scene.fluid_volume),
                 geometry::make_solids(c, scene));
  double deepest = 0.0, drag_sum = 0.0;
  long samples = 0;
  // The drag from the surface distributions (surface_stress.hpp) beside eq. (12)'s, at
  // the same states: pressure and viscous parts, summed over the samples.
  Vec surface_sum = Vec::Zero(), eq12_sum = Vec::Zero();
  double worst_instant = 0.0;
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
      sim.output_fields(); // the fields at the step's end, as a frame sees them
      const SolidForce& now = sim.last_stage_powers().force[0];
      const Simulation::BodySurface surface = sim.body_surface(0);
      const SurfaceForce from_surface = surface_force(surface.normal, node_lengths(surface.node),
                                                      surface.stress, c.fluid.p_background);
      const Vec eq12(-now.pressure[0], -now.viscous[0]); // fluid on body
      const Vec read(from_surface.pressure[0], from_surface.viscous[0]);
      surface_sum += read;
      eq12_sum += eq12;
      worst_instant = std::max(worst_instant, std::abs(read.sum() / eq12.sum() - 1.0));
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

  const double drag_from_surface = surface_sum.sum(), drag_eq12 = eq12_sum.sum();
  WARN("cylinder D/dx = 20, tU/D in [2, 18]: mean drag from the surface distributions "
       << drag_from_surface / drag_eq12 << " of eq. (12)'s (pressure "
       << surface_sum[0] / eq12_sum[0] << ", viscous " << surface_sum[1] / eq12_sum[1]
       << " of its parts); the largest difference at one sample " << 100 * worst_instant << " %");
  // The 2 %. Measured: 0.9956 (pressure 1.0093, viscous 0.9476: Cf keeps the
  // ghosts' traction along the wall, eq. (12) also has a part across it), the largest
  // difference at one sample 6.4 %. Without the turning terms of the surface pressure
  // (surface_stress.hpp) 1.065 (pressure 1.099), the largest 16.8 %. This holds for the
  // shipped case, not as a margin: with the defaults (shifting, p_b 3.34) the same
  // cylinder gives 0.86, at D/dx = 40 the paper's scheme 0.94 over tU/D in [2, 6] (README).
  CHECK(std::abs(drag_from_surface / drag_eq12 - 1.0) < 0.02);
}
