// Outlines as load_outline gives them: the polygon text format, the STL cut (ASCII and
// binary), the normal form (CCW, fixed first vertex) and the placement in the world.
#include "bodies/solid.hpp"
#include "helpers.hpp"

#include <catch2/catch.hpp>

using namespace geotest;
using dsph::geometry::load_outline;

namespace {

// The shoelace sum, > 0 counter-clockwise.
double signed_area(const std::vector<Vec>& v) {
  return dsph::outline_area(v);
}

const std::vector<Vec> kUnitSquare = {Vec(-0.5, -0.5), Vec(0.5, -0.5), Vec(0.5, 0.5),
                                      Vec(-0.5, 0.5)};

} // namespace

TEST_CASE("polygon file with comments and commas and blank lines: CCW from its lowest vertex",
          "[outline]") {
  const std::string file = write_file("cw_square.poly", "# a unit square given clockwise\n"
                                                        "-0.5, 0.5\n"
                                                        "  0.5 0.5   # top right\n"
                                                        "\n"
                                                        "0.5,-0.5\r\n"
                                                        "0 -0.5      # on a straight edge\n"
                                                        "-0.5 -0.5\n"
                                                        "-0.5 0.5    # repeats the first\n");
  const std::vector<Vec> v = load_outline(from_file("sq", "polygon", file));
  REQUIRE(v.size() == 4);
  for (std::size_t k = 0; k < 4; ++k)
    CHECK(v[k] == kUnitSquare[k]);
  CHECK(signed_area(v) == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("placement scales then rotates about the body origin then translates", "[outline]") {
  OutlineSpec spec = from_file("sq", "polygon", shapes("square.poly"));
  spec.scale = 2.0;
  spec.angle_deg = 90.0;
  spec.center = Vec(3.0, 4.0);
  const std::vector<Vec> v = load_outline(spec);
  REQUIRE(v.size() == 4);
  CHECK(signed_area(v) == Approx(4.0).epsilon(1e-12));
  // body (0.5, -0.5) -> scaled (1, -1) -> turned 90 deg (1, 1) -> moved (4, 5)
  bool found = false;
  for (const Vec& p : v)
    found = found || (p - Vec(4.0, 5.0)).norm() < 1e-12;
  CHECK(found);
  for (const Vec& p : v)
    CHECK((p - spec.center).cwiseAbs().maxCoeff() == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("STL cut of ASCII and binary prisms equals the same square given as a polygon file",
          "[outline][stl]") {
  const std::vector<Vec> poly = load_outline(from_file("p", "polygon", data("square.poly")));
  const std::vector<Vec> ascii = load_outline(from_file("a", "stl", data("square_prism.stl")));
  const std::string bin_file = write_file(
      "square_prism_binary.stl", binary_stl(box_triangles(-0.5f, 0.5f, -0.5f, 0.5f, -1.0f, 1.0f)));
  OutlineSpec bin_spec = from_file("b", "stl", bin_file);
  bin_spec.slice_z = 0.25;
  const std::vector<Vec> binary = load_outline(bin_spec);
  REQUIRE(poly.size() == 4);
  REQUIRE(ascii.size() == 4);
  REQUIRE(binary.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(poly[k] == kUnitSquare[k]);
    CHECK(ascii[k] == kUnitSquare[k]);
    CHECK(binary[k] == kUnitSquare[k]);
  }
}

TEST_CASE("STL prism of a 128-gon from cases/shapes cuts to its 128 vertices", "[outline][stl]") {
  OutlineSpec spec = from_file("cyl", "stl", shapes("cylinder_prism.stl"));
  spec.center = Vec(1.0, 2.0);
  const std::vector<Vec> v = load_outline(spec);
  REQUIRE(v.size() == 128);
  for (const Vec& p : v)
    CHECK((p - spec.center).norm() == Approx(0.5).epsilon(1e-7)); // float32 coordinates
  CHECK(signed_area(v) > 0);
}

TEST_CASE("circle and ellipse outlines lie on the true curve and run CCW", "[outline]") {
  const std::vector<Vec> c = load_outline(circle("c", Vec(1.0, -2.0), 0.75));
  REQUIRE(c.size() >= 1000);
  for (const Vec& p : c)
    CHECK((p - Vec(1.0, -2.0)).norm() == Approx(0.75).epsilon(1e-14));
  CHECK(signed_area(c) == Approx(M_PI * 0.75 * 0.75).epsilon(1e-5));

  OutlineSpec e;
  e.name = "e";
  e.shape = "ellipse";
  e.center = Vec(0.5, 0.25);
  e.semi_axes = Vec(1.0, 0.3);
  e.angle_deg = 30.0;
  const std::vector<Vec> v = load_outline(e);
  const double t = M_PI / 6.0;
  for (const Vec& p : v) {
    const Vec d = p - e.center;
    const double u = std::cos(t) * d.x() + std::sin(t) * d.y();
    const double w = -std::sin(t) * d.x() + std::cos(t) * d.y();
    CHECK(u * u / 1.0 + w * w / 0.09 == Approx(1.0).epsilon(1e-12));
  }
  CHECK(signed_area(v) == Approx(M_PI * 0.3).epsilon(1e-5));
}
