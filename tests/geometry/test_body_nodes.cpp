// Body nodes (section II-A): equispaced at about dx along the true outline, a node on every
// polygon corner, unit normals pointing out of the body into the fluid.
#include "helpers.hpp"

#include <catch2/catch.hpp>

using namespace geotest;
using dsph::geometry::build_scene;
using dsph::geometry::Solid;

namespace {

// The body's nodes in world coordinates.
std::vector<Vec> world_nodes(const Solid& s) {
  std::vector<Vec> out;
  for (const Vec& p : s.node_position)
    out.push_back(p + s.reference_point);
  return out;
}

// Largest relative deviation of the distance between consecutive nodes from dx.
double spacing_error(const std::vector<Vec>& nodes, double dx) {
  double worst = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k)
    worst = std::max(worst, std::abs((nodes[(k + 1) % nodes.size()] - nodes[k]).norm() / dx - 1));
  return worst;
}

Solid single_body(const OutlineSpec& body, double dx, double half = 3.0) {
  SceneSpec spec = tank(-half, half, dx);
  spec.bodies = {body};
  return build_scene(spec).solids.front();
}

} // namespace

TEST_CASE("circle nodes: perimeter within 0.5 % and spacing within 5 % of dx and outward normals",
          "[nodes]") {
  const double dx = 0.02;
  for (double radius : {0.1, 0.25, 0.5, 1.3}) {
    CAPTURE(radius, radius / dx);
    const Vec c(0.013, -0.021);
    const Solid s = single_body(circle("cyl", c, radius), dx);
    const std::vector<Vec> nodes = world_nodes(s);
    CHECK(std::abs(perimeter(nodes) / (2 * M_PI * radius) - 1) < 0.005);
    CHECK(spacing_error(nodes, dx) < 0.05);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      CHECK((nodes[k] - c).norm() == Approx(radius).epsilon(1e-14));
      CHECK(s.node_normal[k].norm() == Approx(1.0).epsilon(1e-14));
      CHECK(s.node_normal[k].dot((nodes[k] - c).normalized()) == Approx(1.0).epsilon(1e-14));
    }
  }
}

TEST_CASE("square nodes keep one node on each corner and even spacing between corners", "[nodes]") {
  for (double dx : {0.1, 0.03}) {
    CAPTURE(dx);
    const Solid s = single_body(from_file("sq", "polygon", data("square.poly")), dx);
    const std::vector<Vec> nodes = world_nodes(s);
    const long per_side = std::lround(1.0 / dx);
    REQUIRE(nodes.size() == static_cast<std::size_t>(4 * per_side));
    CHECK(spacing_error(nodes, dx) < 0.05);
    for (const Vec& corner : {Vec(-0.5, -0.5), Vec(0.5, -0.5), Vec(0.5, 0.5), Vec(-0.5, 0.5)}) {
      std::size_t hits = 0;
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        if ((nodes[k] - corner).norm() < 1e-15) {
          ++hits;
          CHECK((s.node_normal[k] - corner.normalized()).norm() < 1e-15); // the bisector
        }
      }
      CHECK(hits == 1);
    }
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Vec& n = s.node_normal[k];
      CHECK(n.norm() == Approx(1.0).epsilon(1e-15));
      const bool corner = std::abs(std::abs(nodes[k].x()) - 0.5) < 1e-12 &&
                          std::abs(std::abs(nodes[k].y()) - 0.5) < 1e-12;
      if (!corner) { // on a side: the side's own normal, outward
        const Vec expected = std::abs(std::abs(nodes[k].x()) - 0.5) < 1e-12
                                 ? Vec(std::copysign(1.0, nodes[k].x()), 0.0)
                                 : Vec(0.0, std::copysign(1.0, nodes[k].y()));
        CHECK((n - expected).norm() < 1e-15);
      }
    }
  }
}

TEST_CASE("NACA 0012 nodes keep the trailing-edge corner with even spacing and outward normals",
          "[nodes]") {
  const double dx = 0.01;
  OutlineSpec wing = from_file("wing", "polygon", shapes("naca0012.poly"));
  wing.angle_deg = 8.0;
  const Solid s = single_body(wing, dx);
  const std::vector<Vec> nodes = world_nodes(s);
  CHECK(spacing_error(nodes, dx) < 0.05);
  // the trailing edge, rotated by 8 degrees about the origin, is a node
  const Vec te(0.5 * std::cos(8.0 * M_PI / 180), 0.5 * std::sin(8.0 * M_PI / 180));
  double nearest_te = INFINITY;
  for (const Vec& p : nodes)
    nearest_te = std::min(nearest_te, (p - te).norm());
  CHECK(nearest_te < 1e-12);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    CHECK(s.node_normal[k].norm() == Approx(1.0).epsilon(1e-14));
    CHECK_FALSE(polygon_contains(s.outline, nodes[k] + 1e-6 * s.node_normal[k])); // outward
    CHECK(polygon_contains(s.outline, nodes[k] - 1e-6 * s.node_normal[k]));
  }
}

TEST_CASE("ellipse at 30 degrees: nodes on the analytic ellipse and normals along its gradient",
          "[nodes][ellipse]") {
  const double a = 1.0, b = 0.4, dx = 0.02, t = M_PI / 6;
  OutlineSpec e;
  e.name = "ell";
  e.shape = "ellipse";
  e.center = Vec(0.3, -0.2);
  e.semi_axes = Vec(a, b);
  e.angle_deg = 30.0;
  const Solid s = single_body(e, dx);
  const std::vector<Vec> nodes = world_nodes(s);
  // Ramanujan's second approximation, relative error ~1e-6 at this aspect ratio
  const double hh = (a - b) * (a - b) / ((a + b) * (a + b));
  const double ramanujan = M_PI * (a + b) * (1 + 3 * hh / (10 + std::sqrt(4 - 3 * hh)));
  CHECK(std::abs(perimeter(nodes) / ramanujan - 1) < 0.005);
  CHECK(spacing_error(nodes, dx) < 0.05);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Vec d = nodes[k] - e.center;
    const double u = std::cos(t) * d.x() + std::sin(t) * d.y();
    const double w = -std::sin(t) * d.x() + std::cos(t) * d.y();
    CHECK(u * u / (a * a) + w * w / (b * b) == Approx(1.0).epsilon(1e-12));
    const Vec grad_body(u / (a * a), w / (b * b));
    const Vec grad(std::cos(t) * grad_body.x() - std::sin(t) * grad_body.y(),
                   std::sin(t) * grad_body.x() + std::cos(t) * grad_body.y());
    CHECK((s.node_normal[k] - grad.normalized()).norm() < 1e-12);
  }
}
