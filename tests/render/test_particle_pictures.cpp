// Pixel facts of tracker and field pictures: body colour at a body's centre, both tracker
// bands and both ends of the diverging map present, outline, label and scalar bar drawn.
#include "png_pixels.hpp"

#include "render/colours.hpp"
#include "render/detail/layout.hpp"
#include "render/particle_pictures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph::render;
using dsph::render::testing::circle;
using dsph::render::testing::count_near;
using dsph::render::testing::pixel_at_world;
using dsph::render::testing::read_png;
using dsph::render::testing::ScratchFolder;

namespace {

// A 4 x 1 tank with a cylinder of diameter 0.5 at (1, 0.5), as in the paper's first case.
Frame tank_with_cylinder() {
  Frame frame;
  frame.lo = {0.0, 0.0};
  frame.hi = {4.0, 1.0};
  frame.bodies.push_back(circle(1.0, 0.5, 0.25));
  frame.label = "tU/D = 3.50";
  frame.width = 800;
  frame.height = 240;
  return frame;
}

// Particles on a lattice of spacing dx filling the tank, also inside the body (the body
// must hide them).
struct Lattice {
  std::vector<double> x, y;
};

Lattice lattice(const Frame& frame, double dx) {
  Lattice l;
  for (double y = frame.lo[1] + 0.5 * dx; y < frame.hi[1]; y += dx) {
    for (double x = frame.lo[0] + 0.5 * dx; x < frame.hi[0]; x += dx) {
      l.x.push_back(x);
      l.y.push_back(y);
    }
  }
  return l;
}

} // namespace

TEST_CASE("tracker picture: body colour at the body centre, both bands present",
          "[render][trackers]") {
  ScratchFolder folder;
  const Frame frame = tank_with_cylinder();
  const double dx = 0.02;
  const Lattice p = lattice(frame, dx);
  std::vector<int> band(p.x.size());
  for (std::size_t i = 0; i < band.size(); ++i) {
    band[i] = static_cast<int>(std::floor(p.y[i] / 0.2)); // horizontal stripes 0,1,0,1,0
  }
  const std::string path = folder.file("trackers.png");
  render_trackers_png(path, frame, p.x, p.y, band, dx);

  const auto image = read_png(path);
  REQUIRE(image.width == frame.width);
  REQUIRE(image.height == frame.height);
  const auto layout = detail::particle_layout(frame, false);

  CHECK(pixel_at_world(image, layout, frame, 1.0, 0.5) == colours::body_fill);
  CHECK(pixel_at_world(image, layout, frame, 1.1, 0.45) == colours::body_fill);
  CHECK(image.at(1, 1) == colours::background); // the margin

  // Both bands, each over a large part of the fluid: stripes 0, 2, 4 against 1, 3.
  const std::size_t fluid_pixels =
      static_cast<std::size_t>(layout.box.width() * layout.box.height());
  const auto band0 = count_near(image, colours::band_0, 0);
  const auto band1 = count_near(image, colours::band_1, 0);
  CHECK(band0 > fluid_pixels / 2);
  CHECK(band1 > fluid_pixels / 4);
  CHECK(pixel_at_world(image, layout, frame, 3.0, 0.1) == colours::band_0);
  CHECK(pixel_at_world(image, layout, frame, 3.0, 0.3) == colours::band_1);

  // The tank outline runs along the box's bottom edge.
  const auto edge = detail::to_pixel(layout, frame, 2.0, 0.0);
  bool outline = false;
  for (int dj = -2; dj <= 2; ++dj) {
    outline = outline || image.at(static_cast<int>(edge[0]), static_cast<int>(edge[1]) + dj) ==
                             colours::tank_outline;
  }
  CHECK(outline);

  // The label: dark text pixels in the strip above the box, top left.
  const detail::PixelRect label_strip{0, layout.box.y1 + 1, 0.5 * image.width,
                                      static_cast<double>(image.height)};
  CHECK(count_near(image, colours::text, 60, label_strip) > 30);
}

TEST_CASE("tracker picture: a concave body is filled only inside its outline",
          "[render][trackers]") {
  ScratchFolder folder;
  Frame frame;
  frame.lo = {0.0, 0.0};
  frame.hi = {2.0, 1.0};
  frame.width = 400;
  frame.height = 200;
  // A "U" opening upwards: the notch between its arms is fluid, not body.
  frame.bodies.push_back(Polygon{{{0.5, 0.2},
                                  {1.5, 0.2},
                                  {1.5, 0.8},
                                  {1.2, 0.8},
                                  {1.2, 0.4},
                                  {0.8, 0.4},
                                  {0.8, 0.8},
                                  {0.5, 0.8}}});
  const std::string path = folder.file("concave.png");
  render_trackers_png(path, frame, {}, {}, {});

  const auto image = read_png(path);
  const auto layout = detail::particle_layout(frame, false);
  CHECK(pixel_at_world(image, layout, frame, 0.65, 0.6) == colours::body_fill); // left arm
  CHECK(pixel_at_world(image, layout, frame, 1.35, 0.6) == colours::body_fill); // right arm
  CHECK(pixel_at_world(image, layout, frame, 1.0, 0.3) == colours::body_fill);  // base
  CHECK(pixel_at_world(image, layout, frame, 1.0, 0.6) == colours::background); // the notch
}

TEST_CASE("field picture: both ends of the diverging map, zero in between, scalar bar",
          "[render][field]") {
  ScratchFolder folder;
  const Frame frame = tank_with_cylinder();
  const double dx = 0.02;
  const Lattice p = lattice(frame, dx);
  std::vector<double> value(p.x.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    value[i] = 10.0 * (p.x[i] - 2.0); // -20 at the left wall, +20 at the right
  }
  const double limit = 15.0;
  const std::string path = folder.file("vorticity.png");
  render_field_png(path, frame, p.x, p.y, value, "vorticity [1/s]", dx, limit);

  const auto image = read_png(path);
  REQUIRE(image.width == frame.width);
  const auto layout = detail::particle_layout(frame, true);
  const detail::PixelRect scene = layout.scene;
  const detail::PixelRect bar = layout.colour_bar;

  // In the tank: clamped ends near both walls, the neutral grey in the middle.
  const auto negative = count_near(image, colours::diverging_negative, 0, scene);
  const auto positive = count_near(image, colours::diverging_positive, 0, scene);
  CHECK(negative > 1000);
  CHECK(positive > 1000);
  CHECK(pixel_at_world(image, layout, frame, 0.1, 0.2) == colours::diverging_negative);
  CHECK(pixel_at_world(image, layout, frame, 3.9, 0.2) == colours::diverging_positive);
  // A particle of the lattice: x = 2.51, value 5.1.
  CHECK(pixel_at_world(image, layout, frame, 2.51, 0.21) == diverging_colour(5.1, limit));
  CHECK(pixel_at_world(image, layout, frame, 1.0, 0.5) == colours::body_fill);

  // The scalar bar shows the whole map (sampled in bands, so the ends only nearly match
  // the table's), and its title and labels are written.
  CHECK(count_near(image, colours::diverging_negative, 20, bar) > 20);
  CHECK(count_near(image, colours::diverging_positive, 20, bar) > 20);
  CHECK(count_near(image, colours::text, 120, bar) > 100);
}

TEST_CASE("field picture: NaN values get their own colour", "[render][field]") {
  ScratchFolder folder;
  Frame frame;
  frame.lo = {0.0, 0.0};
  frame.hi = {1.0, 1.0};
  frame.width = 300;
  frame.height = 200;
  const std::string path = folder.file("nan.png");
  render_field_png(path, frame, {0.5, 0.25}, {0.5, 0.5}, {std::nan(""), 1.0}, "p [Pa]", 0.1);
  const auto image = read_png(path);
  const auto layout = detail::particle_layout(frame, true);
  CHECK(pixel_at_world(image, layout, frame, 0.5, 0.5) == colours::not_a_number);
  CHECK(pixel_at_world(image, layout, frame, 0.25, 0.5) == colours::diverging_positive);
}
