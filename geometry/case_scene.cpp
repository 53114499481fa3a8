// From a case to the initial particles: geometry/ lays out the lattice and the ghosts,
// and each body gets the motion its case gives.
#include "case_scene.hpp"

#include "bodies/body_clearance.hpp"
#include "readings/probes.hpp"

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

std::size_t RunStart::ghost_count() const {
  std::size_t ghosts = 0;
  for (const Solid& s : scene.solids)
    ghosts += s.ghost_count();
  return ghosts;
}

RunStart prepare_run(const Case& c) {
  RunStart start;
  start.scene = build_scene(c); // the geometry checked before anything runs
  start.solids = make_solids(c, start.scene);
  start.steps = choose_time_step(c);
  check_motion_clearance(start.solids, c.domain, kernel_clearance(c), start.steps.dt,
                         start.steps.steps); // and the bodies' paths
  check_probes(c, start.solids);
  start.fluid = initial_particles(c, start.scene.fluid);
  std::vector<Vec>().swap(start.scene.fluid);
  return start;
}

} // namespace dsph::geometry
