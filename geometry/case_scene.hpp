// From a case to the initial particles: the lattice and the ghosts laid out by
// geometry/, and the core's solids, each body with the motion its case gives.
#pragma once

#include "base/case.hpp"
#include "bodies/solid.hpp"
#include "fluid/initial_conditions.hpp"
#include "scene.hpp"
#include "stepper/time_step.hpp"

#include <vector>

namespace dsph::geometry {

// The scene of a case: fluid lattice, body nodes and ghosts. Throws InputError.
Scene build_scene(const Case& c);
// The solids of the core: each body with its motion (outline in the body frame), then
// the walls.
std::vector<dsph::Solid> make_solids(const Case& c, const Scene& scene);

// What a run starts from, checked: the one way `deltasph run`, `check`, `convergence` and
// the benchmark assemble it. The scene (outlines and CGAL's checks), the solids, the time
// step, the bodies' paths clear of the walls and of each other until time.end
// (body_clearance.hpp), the probes outside the bodies, and the fluid particles (the
// scene's fluid points released: 16 bytes a particle not held through a run). Throws
// InputError naming what is wrong, before anything runs.
struct RunStart {
  Scene scene;
  std::vector<dsph::Solid> solids;
  TimeStep steps;
  FluidParticles fluid;
  std::size_t ghost_count() const;
};
RunStart prepare_run(const Case& c);

} // namespace dsph::geometry
