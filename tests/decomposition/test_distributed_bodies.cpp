// A run with a body and the tank's walls cut among the ranks against one process's:
// the paper's cylinder at D/dx = 10 from rest, started where rank 0's box ends, the tiles
// cut again as it moves, its ghosts extended by the rank that holds their mirror nodes, every
// ledger row (the solids' powers and forces with it), every particle's state and every tracker's
// position bitwise the same.
#include "decomposition/distributed_fluid.hpp"
#include "decomposition/gathered_snapshot.hpp"
#include "decomposition/mpi_session.hpp"
#include "geometry/case_scene.hpp"
#include "io/case_file.hpp"
#include "side_by_side.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

using namespace dsph;
using namespace dsph::decomposition;

TEST_CASE("A moving body in a walled tank cut among the ranks is bitwise one process's") {
  io::LoadedCase loaded = io::load_case(DELTASPH_SOURCE_DIR "/cases/cylinder.toml");
  Case& c = loaded.data;
  c.resolution.dx = c.reference.L / 10.0;
  // The body where rank 0's box ends, so that it carries fluid across the cut.
  {
    const geometry::Scene first = geometry::build_scene(c);
    const DistributedFluid probe(c, initial_particles(c, first.fluid, first.fluid_volume));
    const double tile = NeighbourGrid::tile_side * c.h(); // cells of h at h/dx = 2
    c.bodies[0].shape.center[0] = probe.partition().box(0).hi[0] * tile - grid_pad(c) - 0.4;
  }
  // Trackers dense around the body's start alone: the first cut (by the fluid) leaves
  // their cost to the rank that holds them, the next ones even it out.
  c.trackers.lo = Vec(0.5, 1.5);
  c.trackers.hi = Vec(4.0, 3.5);
  c.trackers.spacing = 0.025;
  const geometry::Scene scene = geometry::build_scene(c);
  const FluidParticles all = initial_particles(c, scene.fluid, scene.fluid_volume);

  Simulation one(c, all, geometry::make_solids(c, scene));
  // The tiles cut again every 10 steps wherever that evens the ranks' costs out.
  auto cut = std::make_shared<DistributedFluid>(c, all, Rebalancing{10, 1.0});
  Simulation mine(c, cut->own_particles(), geometry::make_solids(c, scene), cut);
  const test::SideBySide compared = test::step_side_by_side(one, mine, 60, 10); // to tU/D = 1.1
  CHECK(cut->repartitions() > 0);
  WARN("repartitioned " << cut->repartitions() << " times in 60 steps, cost imbalance "
                        << cut->cost_imbalance());
  CHECK(compared.rows == 6);
  CHECK(compared.differing_rows == 0);
  CHECK(one.sampled_row().powers.force[0].pressure[0] > 0.0); // the body pushes the fluid
  CHECK(mine.extension_counts().shepard == one.extension_counts().shepard);
  CHECK(mine.extension_counts().empty == one.extension_counts().empty);
  const long migrated = sum_over_ranks(cut->migrated());
  WARN(world_size() << " ranks, cylinder D/dx = 10 to step 60: " << migrated
                    << " particles migrated; " << all.size() << " particles, "
                    << one.ghosts().size() << " ghosts");
  CHECK(migrated > 10);
  // The trackers (every rank carries them all), their velocities read by their cells'
  // owners: the same positions on every rank and in one process.
  REQUIRE(one.tracker_count() > 1000);
  REQUIRE(mine.tracker_count() == one.tracker_count());
  long trackers_differ = 0;
  for (int a = 0; a < dim; ++a)
    for (std::size_t k = 0; k < one.tracker_count(); ++k)
      trackers_differ += one.state().tracker[a][k] != mine.state().tracker[a][k];
  CHECK(sum_over_ranks(trackers_differ) == 0);
  // Probes on a line across the tank and around the body: each read by the owner of its
  // cell, from its own and its halo's particles (their vorticity from their owners),
  // outside a step once the particles have gone to the owners of their cells now.
  std::vector<Vec> points;
  for (int k = 0; k <= 200; ++k)
    points.push_back(Vec(0.1 + 21.8 * k / 200.0, 1.7 + 1.6 * (k % 7) / 6.0));
  const std::vector<ProbeValues> read = mine.probe(points), expected = one.probe(points);
  long probes_differ = 0, finite = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const ProbeValues &a = read[k], &b = expected[k];
    finite += std::isfinite(b.omega);
    for (const auto& [x, y] : {std::pair{a.u, b.u}, {a.v, b.v}, {a.p, b.p}, {a.omega, b.omega}})
      probes_differ += !(x == y || (std::isnan(x) && std::isnan(y)));
  }
  CHECK(finite > 150);
  CHECK(probes_differ == 0);
  // A row outside a step (the run's last): its energies per tile of the cells now, its
  // powers from the ranks' partials.
  CHECK(ledger_values(mine.current_row()) == ledger_values(one.current_row()));
  // The body's surface: each node's pressure read by the owner of the cell it is read in,
  // each ghost's viscous force by the owner of the ghost's cell, spread on every rank.
  const Simulation::BodySurface surface = mine.body_surface(0),
                                expected_surface = one.body_surface(0);
  REQUIRE(surface.stress.size() == expected_surface.stress.size());
  long stresses_differ = 0, sheared = 0;
  for (std::size_t k = 0; k < surface.stress.size(); ++k) {
    const SurfaceStress &a = surface.stress[k], &b = expected_surface.stress[k];
    sheared += std::isfinite(b.shear) && b.shear != 0.0;
    for (const auto& [x, y] : {std::pair{a.pressure, b.pressure}, {a.shear, b.shear}})
      stresses_differ += !(x == y || (std::isnan(x) && std::isnan(y)));
  }
  CHECK(sheared > 20);
  CHECK(stresses_differ == 0);
  const auto cut_states = test::particle_states(mine, true);
  if (world_rank() == 0)
    CHECK(cut_states == test::particle_states(one, false));
  // The ranks' snapshots gathered in key order are one process's, bit for bit, and a
  // rank's part of it restores a cut run that goes on as one process does.
  const SimulationSnapshot whole =
      gather_snapshot(mine.snapshot(), mine.tracker_count(), cut->own_keys());
  if (world_rank() == 0) {
    const SimulationSnapshot expected = one.snapshot();
    CHECK(whole.state == expected.state);
    CHECK(whole.mass == expected.mass);
    CHECK(whole.stages_evaluated == expected.stages_evaluated);
  }
  std::vector<double> state = whole.state, mass = whole.mass; // rank 0's, to every rank
  broadcast_from_first(state);
  broadcast_from_first(mass);
  SimulationSnapshot shared = whole;
  shared.state = state;
  shared.mass = mass;
  auto again = std::make_shared<DistributedFluid>(c, snapshot_particles(shared));
  Simulation resumed(c, again->own_particles(), geometry::make_solids(c, scene), again);
  resumed.restore(own_part(shared, resumed.tracker_count(), again->own_ids()));
  const test::SideBySide after = test::step_side_by_side(one, resumed, 10, 5);
  CHECK(after.rows == 2);
  CHECK(after.differing_rows == 0);
}

TEST_CASE("A divergence on one rank of a cut run stops every rank at one process's step") {
  io::LoadedCase loaded = io::load_case(DELTASPH_SOURCE_DIR "/cases/cylinder.toml");
  Case& c = loaded.data;
  c.resolution.dx = c.reference.L / 8.0;
  c.bodies[0].motion.velocity = Vec(20.0, 0.0); // Mach 2 for c0 = 10 U: the run blows up
  c.trackers = Case::Trackers{};
  const geometry::Scene scene = geometry::build_scene(c);
  const FluidParticles all = initial_particles(c, scene.fluid, scene.fluid_volume);
  Simulation one(c, all, geometry::make_solids(c, scene));
  auto cut = std::make_shared<DistributedFluid>(c, all);
  Simulation mine(c, cut->own_particles(), geometry::make_solids(c, scene), cut);
  auto steps_to_divergence = [](Simulation& sim, std::string& message) {
    for (long s = 0; s < 400; ++s) {
      try {
        sim.step();
      } catch (const Divergence& d) {
        message = d.what();
        return s;
      }
    }
    return -1L;
  };
  std::string one_message, cut_message;
  const long one_step = steps_to_divergence(one, one_message);
  const long cut_step = steps_to_divergence(mine, cut_message);
  INFO(one_message << " | " << cut_message);
  REQUIRE(one_step > 0);
  CHECK(cut_step == one_step); // on every rank, the same step
  // The same time and step in the message (the particle's index is its rank's).
  CHECK(cut_message.substr(0, cut_message.find(':')) ==
        one_message.substr(0, one_message.find(':')));
  CHECK(first_message(cut_message) == cut_message); // every rank has the same message
}
