// From a case to the initial particles: geometry/ lays out the lattice and the ghosts,
// and each body gets the motion its case gives.
#include "case_scene.hpp"

#include "bodies/body_clearance.hpp"
#include "readings/probes.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace dsph::geometry {

namespace {

// The lightest free body, as a fraction of the fluid's mass it displaces.
constexpr double kLightestFreeBody = 0.2;

bool law_turns(const MotionLaw& m) {
  if (m.law == MotionLawKind::table)
    return std::any_of(m.table.begin(), m.table.end(),
                       [](const MotionTableRow& r) { return r.omega != 0.0; });
  return m.omega != 0.0;
}

// A free body's mass and moment of inertia from its outline (body frame) where the case
// gives its density or no inertia; where it turns, its centroid must be its reference point
// (free_motion.hpp).
FreeMotion free_motion_of(const Case::Body& b, const std::vector<Vec>& outline,
                          const std::string& name, const Case::Fluid& fluid) {
  FreeMotion f = b.free;
  if (!f.any())
    return f;
  const double rho0 = fluid.rho0;
  if (!b.gravity_given)
    f.gravity = fluid.gravity;
  const std::string body = "body '" + name + "': ";
  const double area = outline_area(outline);
  const double rho_s = b.density > 0 ? b.density : f.mass / area;
  const OutlineInertia in = outline_inertia(outline, rho_s);
  if (b.density > 0)
    f.mass = in.mass;
  if (!b.inertia_given)
    f.inertia = in.inertia;
  if ((f.free[static_cast<int>(FreeDof::rotation)] || law_turns(b.motion)) &&
      in.centroid.norm() > 1e-9 * std::sqrt(std::abs(area)))
    throw InputError(body + "body.motion.free: a free body that turns needs its centroid at " +
                     "body.center, but the outline's centroid lies at (" +
                     std::to_string(in.centroid.x()) + ", " + std::to_string(in.centroid.y()) +
                     ") m from it; move the outline's origin to its centroid");
  try {
    check_free_motion(f);
  } catch (const std::invalid_argument& e) {
    throw InputError(body + "body.motion." + e.what());
  }
  // The coupling is explicit (the ghosts read the acceleration of the step before): a body
  // much lighter than the fluid it displaces, whose added mass outweighs it, makes it
  // unstable. Measured (docs/free_bodies.md): a disc on a spring held at m / (rho0 A) = 0.2
  // and diverged at 0.1 and 0.05.
  const double ratio = f.mass / (rho0 * std::abs(area));
  if ((f.free[0] || f.free[1]) && ratio < kLightestFreeBody)
    throw InputError(body + "body.motion." + (b.density > 0 ? "density" : "mass") +
                     ": the body's mass is " + std::to_string(ratio) +
                     " of the fluid's it displaces (rho0 A); a free body must be at least " +
                     std::to_string(kLightestFreeBody) +
                     " of it, below which the explicit coupling with the fluid is unstable");
  return f;
}

} // namespace

Scene build_scene(const Case& c) {
  SceneSpec spec;
  spec.domain = c.domain;
  spec.dx = c.resolution.dx;
  spec.h = c.h();
  spec.surface_cells = c.scheme.surface_cells;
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
      s.free = free_motion_of(c.bodies[k], s.outline, s.name, c.fluid);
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
    s.ghost_share = g.ghost_share;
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
  start.fluid = initial_particles(c, start.scene.fluid, start.scene.fluid_volume);
  std::vector<Vec>().swap(start.scene.fluid);
  std::vector<double>().swap(start.scene.fluid_volume);
  return start;
}

} // namespace dsph::geometry
