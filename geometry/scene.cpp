// build_scene: every body read and checked (inside the tank, apart from the others) before
// any particle exists, then the lattice sorted into fluid and ghosts, body frames applied.
#include "scene.hpp"

#include "lattice.hpp"
#include "outline.hpp"
#include "shape.hpp"
#include "surface_cells.hpp"

#include <cmath>
#include <memory>
#include <set>
#include <sstream>

namespace dsph::geometry {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string range_text(double lo, double hi) {
  return "[" + fmt(lo) + ", " + fmt(hi) + "]";
}

void require_inside_tank(const Shape& shape, const Domain& domain, const std::string& who) {
  const Box b = shape.bounds();
  bool inside = true;
  for (int a = 0; a < dim; ++a)
    inside = inside && b.lo[a] > domain.lo[a] && b.hi[a] < domain.hi[a];
  if (!inside)
    throw InputError(who + " is not inside the tank: it spans x in " +
                     range_text(b.lo.x(), b.hi.x()) + ", y in " + range_text(b.lo.y(), b.hi.y()) +
                     " but the tank is x in " + range_text(domain.lo[0], domain.hi[0]) + ", y in " +
                     range_text(domain.lo[1], domain.hi[1]));
}

// An open side's buffer reaches a kernel support into the tank's fluid: a body keeps
// that far from it.
void require_clear_of_open_sides(const Shape& shape, const Domain& domain, double h,
                                 const std::string& who) {
  const Box b = shape.bounds();
  static const char* const side_names[2][2] = {{"left", "right"}, {"bottom", "top"}};
  for (int a = 0; a < dim; ++a)
    for (int end = 0; end < 2; ++end) {
      if (!domain.open[a][end])
        continue;
      const double gap = end == 0 ? b.lo[a] - domain.lo[a] : domain.hi[a] - b.hi[a];
      if (gap < 2.0 * h)
        throw InputError(who + " lies " + fmt(gap) + " m from the tank's open " +
                         side_names[a][end] + " side ([inflow] or [outflow] side = \"" +
                         side_names[a][end] + "\"); a body keeps at least a kernel support 2h = " +
                         fmt(2.0 * h) + " m from an open side");
    }
}

// The ghost block of a solid, moved from world coordinates to the body frame.
void store_ghosts(Solid& solid, GhostLayer&& g) {
  const Vec& c = solid.reference_point;
  for (Vec& v : g.position)
    v -= c;
  for (Vec& v : g.surface_point)
    v -= c;
  for (Vec& v : g.mirror_node)
    v -= c;
  solid.ghost_position = std::move(g.position);
  solid.surface_point = std::move(g.surface_point);
  solid.normal = std::move(g.normal);
  solid.mirror_node = std::move(g.mirror_node);
  solid.sight_normal = std::move(g.sight_normal);
  solid.sight_plane = std::move(g.sight_plane);
  solid.two_faces = std::move(g.two_faces);
}

void store_nodes(Solid& solid, BodyNodes&& nodes) {
  for (Vec& v : nodes.position)
    v -= solid.reference_point;
  solid.node_position = std::move(nodes.position);
  solid.node_normal = std::move(nodes.normal);
}

} // namespace

std::vector<Vec> load_outline(const OutlineSpec& spec) {
  return make_shape(spec)->outline();
}

Scene build_scene(const SceneSpec& spec) {
  const Lattice lattice = make_lattice(spec.domain, spec.dx);
  if (!std::isfinite(spec.h) || spec.h <= 0)
    throw InputError("resolution: h must be a positive finite number (got " + fmt(spec.h) + ")");
  // Section II-A: the ghost layer covers the kernel support 2h below the surface.
  const double depth = 2.0 * spec.h;

  // Every body is read and checked before any particle is made.
  std::vector<OutlineSpec> bodies = spec.bodies;
  std::vector<std::unique_ptr<Shape>> shapes;
  std::set<std::string> names{"walls", "inflow", "outflow"};
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    OutlineSpec& body = bodies[k];
    if (body.name.empty())
      body.name = "body" + std::to_string(k + 1);
    if (!names.insert(body.name).second)
      throw InputError("body '" + body.name +
                       "': the name is used twice (or is 'walls', 'inflow' or 'outflow'); " +
                       "every solid needs its own name");
    shapes.push_back(make_shape(body));
    require_inside_tank(*shapes.back(), spec.domain, describe(body));
    require_clear_of_open_sides(*shapes.back(), spec.domain, spec.h, describe(body));
  }
  for (std::size_t a = 0; a < shapes.size(); ++a)
    for (std::size_t b = a + 1; b < shapes.size(); ++b)
      if (shapes[a]->bounds().overlaps(shapes[b]->bounds()) &&
          outlines_overlap(shapes[a]->outline(), shapes[b]->outline()))
        throw InputError("bodies '" + bodies[a].name + "' and '" + bodies[b].name +
                         "' overlap; bodies must lie apart from each other");

  Scene scene;
  std::vector<char> not_fluid(lattice.size(), 0);
  std::vector<double> point_area(lattice.size(), spec.dx * spec.dx);
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    Solid solid;
    solid.name = bodies[k].name;
    solid.reference_point = bodies[k].center;
    solid.outline = shapes[k]->outline();
    GhostLayer ghosts = body_ghosts(*shapes[k], lattice, depth, not_fluid);
    if (ghosts.size() == 0)
      throw InputError(describe(bodies[k]) + " is too small for dx = " + fmt(spec.dx) +
                       ": no lattice point falls inside it, so it has no ghost particles");
    if (spec.surface_cells == SurfaceCells::split)
      solid.ghost_share = split_surface_cells(lattice, not_fluid, *shapes[k], ghosts, point_area);
    store_ghosts(solid, std::move(ghosts));
    store_nodes(solid, shapes[k]->nodes(spec.dx));
    scene.solids.push_back(std::move(solid));
  }

  bool any_wall = false;
  for (int a = 0; a < dim; ++a)
    any_wall = any_wall || spec.domain.walled(a, 0) || spec.domain.walled(a, 1);
  if (any_wall) {
    Solid walls;
    walls.name = "walls";
    store_ghosts(walls, wall_ghosts(lattice, spec.domain, depth));
    store_nodes(walls, wall_nodes(lattice, spec.domain));
    scene.solids.push_back(std::move(walls));
  }

  scene.fluid.reserve(lattice.size());
  scene.fluid_volume.reserve(lattice.size());
  for (long j = 0; j < lattice.count[1]; ++j)
    for (long i = 0; i < lattice.count[0]; ++i)
      if (!not_fluid[lattice.flat(i, j)]) {
        scene.fluid.push_back(lattice.point(i, j));
        scene.fluid_volume.push_back(point_area[lattice.flat(i, j)]);
      }
  return scene;
}

} // namespace dsph::geometry
