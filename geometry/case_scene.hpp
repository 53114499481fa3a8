// From a case to the initial particles: the lattice and the ghosts laid out by
// geometry/, and the core's solids, each body with the motion its case gives.
#pragma once

#include "base/case.hpp"
#include "bodies/solid.hpp"
#include "scene.hpp"

#include <vector>

namespace dsph::geometry {

// The scene of a case: fluid lattice, body nodes and ghosts. Throws InputError.
Scene build_scene(const Case& c);
// The solids of the core: each body with its motion (outline in the body frame), then
// the walls.
std::vector<dsph::Solid> make_solids(const Case& c, const Scene& scene);

} // namespace dsph::geometry
