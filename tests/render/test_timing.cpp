// How long a 1600 x 400 picture of a million particles takes (reported, not asserted).
#include "png_pixels.hpp"

#include "render/particle_pictures.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

using namespace dsph::render;
using dsph::render::testing::count_near;
using dsph::render::testing::read_png;
using dsph::render::testing::ScratchFolder;

TEST_CASE("timing: a frame of a million particles", "[render][timing]") {
  ScratchFolder folder;
  Frame frame;
  frame.lo = {0.0, 0.0};
  frame.hi = {8.0, 2.0};
  frame.bodies.push_back(dsph::render::testing::circle(2.0, 1.0, 0.25));
  frame.label = "tU/D = 3.50";
  // 2000 x 500 lattice: 10^6 particles.
  const int nx = 2000;
  const int ny = 500;
  const double dx = frame.hi[0] / nx;
  std::vector<double> x, y, value;
  std::vector<int> band;
  x.reserve(nx * ny);
  y.reserve(nx * ny);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      x.push_back((i + 0.5) * dx);
      y.push_back((j + 0.5) * dx);
      value.push_back(std::sin(3.0 * x.back()) * std::cos(2.0 * y.back()));
      band.push_back((j / 50) % 2);
    }
  }
  REQUIRE(x.size() == 1000000);

  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  render_trackers_png(folder.file("trackers.png"), frame, x, y, band, dx);
  const auto t1 = clock::now();
  render_field_png(folder.file("field.png"), frame, x, y, value, "vorticity [1/s]", dx);
  const auto t2 = clock::now();
  const double trackers_s = std::chrono::duration<double>(t1 - t0).count();
  const double field_s = std::chrono::duration<double>(t2 - t1).count();
  WARN("10^6 particles, 1600x400: trackers " << trackers_s << " s, field " << field_s << " s");
  if (trackers_s > 3.0 || field_s > 3.0) {
    WARN("slower than the 3 s aimed at");
  }
  // The pictures are real, not just timed.
  CHECK(count_near(read_png(folder.file("trackers.png")), colours::band_1, 0) > 50000);
  CHECK(count_near(read_png(folder.file("field.png")), colours::diverging_positive, 30) > 1000);
}
