// The tank walls: ghosts beyond each non-periodic wall (exact reflections, corner mirrors),
// wall nodes, periodic axes without walls, and the fluid lattice of an empty tank.
#include "helpers.hpp"

#include "fluid/initial_conditions.hpp"

#include <catch2/catch.hpp>

using namespace geotest;
using dsph::geometry::build_scene;
using dsph::geometry::Scene;
using dsph::geometry::Solid;

TEST_CASE("an empty closed tank gives exactly the core's fill_tank lattice", "[lattice]") {
  dsph::Case c;
  c.domain.lo = {-1.0, 0.5};
  c.domain.hi = {1.3, 1.7};
  c.resolution.dx = 0.1;
  const dsph::FluidParticles filled = dsph::fill_tank(c);
  SceneSpec spec;
  spec.domain = c.domain;
  spec.dx = c.resolution.dx;
  spec.h = 2 * spec.dx;
  const Scene scene = build_scene(spec);
  REQUIRE(scene.fluid.size() == filled.size());
  for (std::size_t k = 0; k < filled.size(); ++k) {
    CHECK(scene.fluid[k].x() == filled.r[0][k]);
    CHECK(scene.fluid[k].y() == filled.r[1][k]);
  }
}

TEST_CASE("wall ghosts mirror exactly onto fluid points and corner ghosts through the corner",
          "[ghosts][walls]") {
  const double lo = -1, hi = 1, dx = 0.1, h = 2 * dx;
  const Scene scene = build_scene(tank(lo, hi, dx));
  REQUIRE(scene.solids.size() == 1);
  const Solid& w = scene.solids.front();
  CHECK(w.name == "walls");
  CHECK(w.reference_point == Vec::Zero());
  CHECK(w.outline.empty());
  CHECK(scene.fluid.size() == 400);

  const std::set<Key> expected = enumerate(lo, hi, dx, 2 * h + dx, [&](const Vec& p) {
    const Vec clamped = p.cwiseMax(Vec::Constant(lo)).cwiseMin(Vec::Constant(hi));
    const double d = (p - clamped).norm();
    return d > 0 && d <= 2 * h + 1e-12;
  });
  CHECK(keys(w.ghost_position, Vec::Zero(), lo, dx) == expected);
  const std::set<Key> fluid = keys(scene.fluid, Vec::Zero(), lo, dx);

  std::size_t flat = 0, corner = 0;
  for (std::size_t g = 0; g < w.ghost_count(); ++g) {
    const Vec& p = w.ghost_position[g];
    const Vec& rs = w.surface_point[g];
    const Vec& m = w.mirror_node[g];
    const Vec& n = w.normal[g];
    const bool out_x = p.x() < lo || p.x() > hi, out_y = p.y() < lo || p.y() > hi;
    CHECK((rs - p).norm() <= 2 * h + 1e-12);
    CHECK(n.norm() == Approx(1.0).epsilon(1e-15));
    CHECK(fluid.count(lattice_key(m, lo, dx)) == 1); // every mirror is a fluid lattice point
    if (out_x && out_y) {
      ++corner;
      const Vec c(p.x() < lo ? lo : hi, p.y() < lo ? lo : hi);
      CHECK(rs == c);
      CHECK(m == 2.0 * c - p);
      CHECK((n - (c - p).normalized()).norm() < 1e-15);
    } else {
      ++flat;
      const double wall = out_x ? (p.x() < lo ? lo : hi) : (p.y() < lo ? lo : hi);
      const Vec reflected = out_x ? Vec(2.0 * wall - p.x(), p.y()) : Vec(p.x(), 2.0 * wall - p.y());
      CHECK(m == reflected); // bit for bit
      const Vec axis =
          out_x ? Vec(wall == lo ? 1.0 : -1.0, 0.0) : Vec(0.0, wall == lo ? 1.0 : -1.0);
      CHECK(n == axis);
    }
  }
  CHECK(flat == 4 * 4 * 20); // four layers of twenty on each of four walls
  CHECK(corner == 4 * 13);   // lattice points within 2h of a corner, per corner

  REQUIRE(w.node_position.size() == 4 * 20);
  for (std::size_t k = 0; k < w.node_position.size(); ++k) {
    const Vec& p = w.node_position[k];
    const Vec& n = w.node_normal[k];
    CHECK(n.norm() == 1.0);
    CHECK(((p + 0.5 * n).cwiseAbs().maxCoeff() < 1.0)); // the normal points into the tank
  }
}

TEST_CASE("periodic axes have no walls and the wall layers span the periodic lattice",
          "[ghosts][walls]") {
  SceneSpec spec = tank(0, 1, 0.1);
  spec.domain.hi = {2.0, 1.0};
  spec.domain.periodic = {true, false};
  const Scene channel = build_scene(spec);
  REQUIRE(channel.solids.size() == 1);
  const Solid& w = channel.solids.front();
  CHECK(w.ghost_count() == 2 * 4 * 20);
  for (const Vec& p : w.ghost_position) {
    CHECK(p.x() > 0.0);
    CHECK(p.x() < 2.0);
    CHECK((p.y() < 0.0 || p.y() > 1.0));
  }
  CHECK(w.node_position.size() == 2 * 20);

  spec.domain.periodic = {true, true};
  const Scene box = build_scene(spec);
  CHECK(box.solids.empty());
  CHECK(box.fluid.size() == 200);
}
