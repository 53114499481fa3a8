// The fluid lattice and the fixed ghosts (section II-A), checked point by point against
// brute-force enumerations of the lattice and exact geometry of circles, squares, ellipses.
#include "helpers.hpp"

#include <catch2/catch.hpp>

using namespace geotest;
using dsph::geometry::build_scene;
using dsph::geometry::Scene;
using dsph::geometry::Solid;

namespace {

// An L-shaped (concave) outline: its inner corner is a reflex vertex, nearest to a wedge
// of ghosts inside and to none of the fluid.
OutlineSpec l_shape() {
  const std::string file = write_file("l_shape.poly", "0 0\n1.2 0\n1.2 0.5\n0.5 0.5\n"
                                                      "0.5 1.1\n0 1.1\n");
  OutlineSpec s = from_file("ell_shape", "polygon", file, Vec(-0.37, -0.41));
  s.angle_deg = 7;
  return s;
}

OutlineSpec turned_square(double angle, Vec center, double scale) {
  OutlineSpec s = from_file("sq", "polygon", data("square.poly"), center);
  s.angle_deg = angle;
  s.scale = scale;
  return s;
}

} // namespace

TEST_CASE("fluid lattice is every lattice point outside the body and volumes add up", "[lattice]") {
  const double lo = -2, hi = 2, dx = 0.05;
  struct Body {
    std::string label;
    OutlineSpec spec;
    double area;
  };
  OutlineSpec ellipse;
  ellipse.name = "ell";
  ellipse.shape = "ellipse";
  ellipse.center = Vec(0.11, -0.07);
  ellipse.semi_axes = Vec(0.9, 0.35);
  ellipse.angle_deg = 30;
  OutlineSpec wing = from_file("wing", "polygon", shapes("naca0012.poly"), Vec(0.02, 0.03));
  wing.scale = 2.0;
  wing.angle_deg = -12;
  const std::vector<Body> bodies = {{"circle", circle("cyl", Vec(0.013, -0.021), 0.5), M_PI * 0.25},
                                    {"aligned square", turned_square(0, Vec::Zero(), 1.0), 1.0},
                                    {"turned square", turned_square(30, Vec(0.1, 0.2), 0.8), 0.64},
                                    {"ellipse", ellipse, M_PI * 0.9 * 0.35},
                                    {"naca0012", wing, 0},
                                    {"L shape", l_shape(), 1.2 * 0.5 + 0.5 * 0.6}};
  for (const Body& body : bodies) {
    CAPTURE(body.label);
    SceneSpec spec = tank(lo, hi, dx);
    spec.bodies = {body.spec};
    const Scene scene = build_scene(spec);
    const Solid& s = scene.solids.front();
    const std::vector<Vec>& loop = s.outline;
    // The outline is exact for polygons and within 1.2e-6 R of the curve otherwise.
    const bool exact = body.spec.shape == "polygon";
    const double tol = exact ? 1e-12 : 1e-5 * dx;
    // The lattice is cut at the surface itself: every point outside is fluid.
    auto clear = [&](const Vec& p) {
      return !polygon_contains(loop, p) && polygon_distance(loop, p) > tol;
    };
    for (const Vec& p : scene.fluid) {
      CHECK(p.x() > lo);
      CHECK(p.x() < hi);
      CHECK(p.y() > lo);
      CHECK(p.y() < hi);
      CHECK(clear(p));
    }
    const std::set<Key> fluid = keys(scene.fluid, Vec::Zero(), lo, dx);
    CHECK(fluid.size() == scene.fluid.size());
    if (exact || body.spec.shape == "circle") {
      auto expected = enumerate(lo, hi, dx, 0, [&](const Vec& p) {
        if (body.spec.shape == "circle")
          return (p - body.spec.center).norm() > body.spec.radius + 1e-12;
        return clear(p);
      });
      CHECK(fluid == expected);
    }
    // fluid volume + body area = tank area, within one particle volume per dx of outline
    double area = body.area;
    if (body.label == "naca0012") // the wing: its polygon's own area
      for (std::size_t k = 0; k < loop.size(); ++k)
        area += 0.5 * (loop[k].x() * loop[(k + 1) % loop.size()].y() -
                       loop[k].y() * loop[(k + 1) % loop.size()].x());
    const double tank_area = (hi - lo) * (hi - lo);
    const double fluid_volume = scene.fluid.size() * dx * dx;
    const double allowed = dx * dx * perimeter(loop) / dx;
    CAPTURE(fluid_volume + area - tank_area, allowed);
    CHECK(std::abs(fluid_volume + area - tank_area) <= allowed);
  }
}

// SurfaceCells::split (src/bodies/surface_cells.hpp): the cells the surface cuts are shared
// at the outline, so the fluid points stand for the tank's area less the body's (exactly, up
// to the outline's own area for curves), where whole cells miss it by up to a cell per dx of
// outline; each point and ghost still stands for a part of its cell's size. Measured ranges
// of V / dx^2 and of the ghosts' shares at dx = 0.05: see the WARN.
TEST_CASE("split surface cells: the fluid points stand for the tank's area less the body's",
          "[lattice]") {
  const double lo = -2, hi = 2, dx = 0.05;
  OutlineSpec wing = from_file("wing", "polygon", shapes("naca0012.poly"), Vec(0.02, 0.03));
  wing.scale = 2.0;
  wing.angle_deg = -12;
  for (const OutlineSpec& body : {circle("cyl", Vec(0.013, -0.021), 0.5),
                                  turned_square(30, Vec(0.1, 0.2), 0.8), wing, l_shape()}) {
    CAPTURE(body.name);
    SceneSpec spec = tank(lo, hi, dx);
    spec.bodies = {body};
    spec.surface_cells = dsph::SurfaceCells::split;
    const Scene scene = build_scene(spec);
    const std::vector<Vec>& loop = scene.solids.front().outline;
    double area = 0;
    for (std::size_t k = 0; k < loop.size(); ++k)
      area += 0.5 * (loop[k].x() * loop[(k + 1) % loop.size()].y() -
                     loop[k].y() * loop[(k + 1) % loop.size()].x());
    if (body.shape == "circle")
      CHECK(area == Approx(M_PI * 0.25).epsilon(1e-5));
    double fluid = 0, v_min = 2, v_max = 0;
    for (double v : scene.fluid_volume) {
      fluid += v;
      v_min = std::min(v_min, v / (dx * dx));
      v_max = std::max(v_max, v / (dx * dx));
    }
    double g_min = 2, g_max = 0;
    for (double share : scene.solids.front().ghost_share) {
      g_min = std::min(g_min, share);
      g_max = std::max(g_max, share);
    }
    WARN(body.name << ": fluid V / dx^2 in [" << v_min << ", " << v_max << "], ghost shares in ["
                   << g_min << ", " << g_max << "]");
    CHECK(fluid + area == Approx((hi - lo) * (hi - lo)).epsilon(1e-12));
    CHECK(v_min > 0.0);
    CHECK(g_min > 0.0);
    CHECK(v_max < 2.0);
    CHECK(g_max < 2.0);
  }
}

TEST_CASE("circle ghosts are every interior lattice point down to 2h with exact r_s n and r*",
          "[ghosts]") {
  const double lo = -2, hi = 2, dx = 0.05, h = 2 * dx, R = 0.5;
  const Vec c(0.013, -0.021);
  SceneSpec spec = tank(lo, hi, dx);
  spec.bodies = {circle("cyl", c, R)};
  const Scene scene = build_scene(spec);
  const Solid& s = scene.solids.front();
  CHECK(s.reference_point == c);
  CHECK(s.ghost_count() == s.surface_point.size());
  CHECK(s.ghost_count() == s.normal.size());
  CHECK(s.ghost_count() == s.mirror_node.size());

  const std::set<Key> ghosts = keys(s.ghost_position, c, lo, dx);
  CHECK(ghosts.size() == s.ghost_count());
  const std::set<Key> expected = enumerate(lo, hi, dx, 0, [&](const Vec& p) {
    const double r = (p - c).norm();
    return r <= R && R - r <= 2 * h + 1e-12;
  });
  CHECK(ghosts == expected);

  double deepest = 0;
  for (std::size_t g = 0; g < s.ghost_count(); ++g) {
    const Vec rg = s.ghost_position[g] + c, rs = s.surface_point[g] + c;
    const Vec m = s.mirror_node[g] + c, n = s.normal[g];
    const double depth = (rs - rg).norm();
    deepest = std::max(deepest, depth);
    CHECK(depth <= 2 * h + 1e-12);
    CHECK(depth == Approx(R - (rg - c).norm()).margin(1e-12));
    CHECK((rs - c).norm() == Approx(R).epsilon(1e-14));
    CHECK(n.norm() == Approx(1.0).epsilon(1e-14));
    CHECK((n - (rs - c) / R).norm() < 1e-12); // outward, into the fluid
    CHECK((m - (2 * rs - rg)).norm() < 1e-14);
    CHECK((m - c).norm() - R == Approx(depth).margin(1e-12)); // in the fluid, at the depth
  }
  CHECK(deepest > 2 * h - dx); // the layer reaches the kernel support
}

TEST_CASE("polygon ghosts of a square and NACA 0012 and an L shape match the brute-force lattice",
          "[ghosts]") {
  const double lo = -2, hi = 2, dx = 0.05, h = 2 * dx;
  OutlineSpec wing = from_file("wing", "polygon", shapes("naca0012.poly"), Vec(0.02, 0.03));
  wing.scale = 2.0;
  wing.angle_deg = -12;
  for (const OutlineSpec& body : {turned_square(30, Vec(0.1, 0.2), 0.8), wing, l_shape()}) {
    CAPTURE(body.name);
    SceneSpec spec = tank(lo, hi, dx);
    spec.bodies = {body};
    const Scene scene = build_scene(spec);
    const Solid& s = scene.solids.front();
    const Vec c = s.reference_point;
    const std::vector<Vec>& loop = s.outline;
    const std::set<Key> expected = enumerate(lo, hi, dx, 0, [&](const Vec& p) {
      return polygon_contains(loop, p) && polygon_distance(loop, p) <= 2 * h + 1e-12;
    });
    CHECK(keys(s.ghost_position, c, lo, dx) == expected);
    std::size_t split = 0;
    REQUIRE(s.two_faces.size() == s.ghost_count());
    for (std::size_t g = 0; g < s.ghost_count(); ++g) {
      // Flagged at two faces exactly when the point is one of a pair.
      const bool paired =
          (g > 0 && s.ghost_position[g] == s.ghost_position[g - 1]) ||
          (g + 1 < s.ghost_count() && s.ghost_position[g] == s.ghost_position[g + 1]);
      CHECK(bool(s.two_faces[g]) == paired);
      const Vec rg = s.ghost_position[g] + c, rs = s.surface_point[g] + c;
      const Vec m = s.mirror_node[g] + c, n = s.normal[g];
      const double depth = (rs - rg).norm();
      CHECK(depth <= 2 * h + 1e-12);
      // A point near a corner or in a thin tip is two ghosts, one after the other: the
      // second mirrored through its other face, each seen from its own side.
      if (g > 0 && s.ghost_position[g] == s.ghost_position[g - 1]) {
        ++split;
        CHECK(depth >= polygon_distance(loop, rg) - 1e-12);
        CHECK((s.sight_normal[g] + s.sight_normal[g - 1]).norm() < 1e-15);
        CHECK(s.sight_plane[g] == Approx(-s.sight_plane[g - 1]).margin(1e-9));
        CHECK(polygon_distance(loop, rs) < 1e-12);
        CHECK((m - (2 * rs - rg)).norm() < 1e-14);
        continue;
      }
      CHECK(depth == Approx(polygon_distance(loop, rg)).margin(1e-12)); // r_s is the nearest
      CHECK(polygon_distance(loop, rs) < 1e-12);
      CHECK(n.norm() == Approx(1.0).epsilon(1e-14));
      CHECK((rs - rg - depth * n).norm() < 1e-12); // n points from the ghost to the fluid
      CHECK((m - (2 * rs - rg)).norm() < 1e-14);
      if (body.name == "sq") {
        CHECK_FALSE(polygon_contains(loop, m));
        CHECK(polygon_distance(loop, m) == Approx(depth).margin(1e-12));
      }
    }
    CHECK(split > 0); // every one of these has corners or a thin tip
  }
}

TEST_CASE("ellipse at 30 degrees: ghosts against the analytic ellipse equation", "[ghosts]") {
  const double lo = -2, hi = 2, dx = 0.05, h = 2 * dx, a = 0.9, b = 0.35, t = M_PI / 6;
  OutlineSpec e;
  e.name = "ell";
  e.shape = "ellipse";
  e.center = Vec(0.11, -0.07);
  e.semi_axes = Vec(a, b);
  e.angle_deg = 30;
  SceneSpec spec = tank(lo, hi, dx);
  spec.bodies = {e};
  const Scene scene = build_scene(spec);
  const Solid& s = scene.solids.front();
  auto body = [&](const Vec& p) { // world -> ellipse frame
    const Vec d = p - e.center;
    return Vec(std::cos(t) * d.x() + std::sin(t) * d.y(),
               -std::sin(t) * d.x() + std::cos(t) * d.y());
  };
  auto level = [&](const Vec& p) {
    const Vec q = body(p);
    return q.x() * q.x() / (a * a) + q.y() * q.y() / (b * b);
  };
  for (const Vec& p : scene.fluid)
    CHECK(level(p) > 1.0);
  std::size_t interior = 0;
  for (std::size_t g = 0; g < s.ghost_count(); ++g) {
    const Vec rg = s.ghost_position[g] + e.center, rs = s.surface_point[g] + e.center;
    const Vec m = s.mirror_node[g] + e.center, n = s.normal[g];
    const double depth = (rs - rg).norm();
    interior += level(rg) <= 1.0 ? 1 : 0;
    CHECK(depth <= 2 * h + 1e-12);
    if (g > 0 && s.ghost_position[g] == s.ghost_position[g - 1]) {
      // A split copy near an end (Shape::second_face): mirrored through the outline
      // polygon's far side, seen from the other side of its partner's.
      CHECK((s.sight_normal[g] + s.sight_normal[g - 1]).norm() < 1e-15);
      CHECK(polygon_distance(s.outline, rs) < 1e-12);
      CHECK((m - (2 * rs - rg)).norm() < 1e-14);
      continue;
    }
    CHECK(level(rs) == Approx(1.0).epsilon(1e-12)); // r_s on the ellipse
    const Vec q = body(rs), grad_body(q.x() / (a * a), q.y() / (b * b));
    const Vec grad(std::cos(t) * grad_body.x() - std::sin(t) * grad_body.y(),
                   std::sin(t) * grad_body.x() + std::cos(t) * grad_body.y());
    CHECK((n - grad.normalized()).norm() < 1e-9); // the ellipse's own normal
    CHECK((rs - rg - depth * n).norm() < 1e-9);   // along it: r_s is the foot point
    CHECK(level(m) > 1.0);                        // the mirror is in the fluid ...
    CHECK(polygon_distance(s.outline, m) == Approx(depth).margin(1e-5)); // ... at the depth
  }
  CHECK(interior == s.ghost_count());
}

TEST_CASE("a body thinner than 2h: every interior lattice point is a ghost", "[ghosts]") {
  const double lo = -1, hi = 1, dx = 0.05, a = 0.6, b = 0.08;
  OutlineSpec e;
  e.name = "plate";
  e.shape = "ellipse";
  e.center = Vec(0.01, 0.02);
  e.semi_axes = Vec(a, b);
  SceneSpec spec = tank(lo, hi, dx);
  spec.bodies = {e};
  const Scene scene = build_scene(spec);
  const Solid& s = scene.solids.front();
  const std::set<Key> interior = enumerate(lo, hi, dx, 0, [&](const Vec& p) {
    const Vec d = p - e.center;
    return d.x() * d.x() / (a * a) + d.y() * d.y() / (b * b) < 1.0;
  });
  CHECK(interior.size() > 20);
  CHECK(keys(s.ghost_position, e.center, lo, dx) == interior);
}

TEST_CASE("the same square as polygon file or ASCII or binary STL: same nodes and ghosts",
          "[ghosts][stl]") {
  const std::string binary = write_file(
      "square_prism_scene.stl", binary_stl(box_triangles(-0.5f, 0.5f, -0.5f, 0.5f, -1.f, 1.f)));
  std::vector<Solid> solids;
  for (const auto& [shape, file] :
       {std::pair<std::string, std::string>{"polygon", data("square.poly")},
        {"stl", data("square_prism.stl")},
        {"stl", binary}}) {
    OutlineSpec body = from_file("sq", shape, file, Vec(0.1, 0.2));
    body.angle_deg = 30;
    body.scale = 0.8;
    SceneSpec spec = tank(-2, 2, 0.05);
    spec.bodies = {body};
    solids.push_back(build_scene(spec).solids.front());
  }
  for (std::size_t k = 1; k < solids.size(); ++k) {
    CHECK(solids[k].outline == solids[0].outline);
    CHECK(solids[k].node_position == solids[0].node_position);
    CHECK(solids[k].node_normal == solids[0].node_normal);
    CHECK(solids[k].ghost_position == solids[0].ghost_position);
    CHECK(solids[k].surface_point == solids[0].surface_point);
    CHECK(solids[k].normal == solids[0].normal);
    CHECK(solids[k].mirror_node == solids[0].mirror_node);
  }
  CHECK(solids[0].ghost_count() > 100);
}

TEST_CASE("two bodies keep their own ghosts and the fluid avoids both repeatably", "[ghosts]") {
  SceneSpec spec = tank(-2, 2, 0.05);
  spec.bodies = {circle("left", Vec(-0.8, 0.0), 0.4), turned_square(10, Vec(0.8, 0.1), 0.6)};
  const Scene one = build_scene(spec), two = build_scene(spec);
  REQUIRE(one.solids.size() == 3);
  CHECK(one.solids[0].name == "left");
  CHECK(one.solids[1].name == "sq");
  CHECK(one.solids[2].name == "walls");
  CHECK(one.fluid == two.fluid);
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(one.solids[k].ghost_position == two.solids[k].ghost_position);
  for (const Vec& p : one.fluid) {
    CHECK((p - Vec(-0.8, 0.0)).norm() > 0.4);
    CHECK_FALSE(polygon_contains(one.solids[1].outline, p));
  }
}
