// From a case to the initial particles: geometry/ lays out the lattice and the ghosts,
// and each body gets the motion its case gives.
#include "case_scene.hpp"

namespace dsph::geometry {

Scene build_scene(const Case& c) {
  SceneSpec spec;
  spec.domain = c.domain;
  spec.dx = c.resolution.dx;
  spec.h = c.h();
  for (const Case::Body& b : c.bodies)
    spec.bodies.push_back(b.shape);
  return build_scene(spec);
}

std::vector<dsph::Solid> make_solids(const Case& c, const Scene& scene) {
  std::vector<dsph::Solid> solids;
  for (std::size_t k = 0; k < scene.solids.size(); ++k) {
    const Solid& g = scene.solids[k];
    dsph::Solid s;
    s.name = g.name;
    s.reference_point = g.reference_point;
    if (k < c.bodies.size()) {
      s.motion = c.bodies[k].motion;
      for (const Vec& v : g.outline)
        s.outline.push_back(v - g.reference_point);
    }
    s.node_position = g.node_position;
    s.node_normal = g.node_normal;
    s.ghost_position = g.ghost_position;
    s.surface_point = g.surface_point;
    s.normal = g.normal;
    s.mirror_node = g.mirror_node;
    s.sight_normal = g.sight_normal;
    s.sight_plane = g.sight_plane;
    s.two_faces = g.two_faces;
    solids.push_back(std::move(s));
  }
  return solids;
}

} // namespace dsph::geometry
