// The documented colours and the layout arithmetic, checked without rendering.
#include "render/colours.hpp"
#include "render/detail/layout.hpp"
#include "render/frame.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using namespace dsph::render;

TEST_CASE("colours: the diverging map is symmetric about 0 and clamped", "[render][colours]") {
  const double limit = 2.0;
  CHECK(diverging_colour(-limit, limit) == colours::diverging_negative);
  CHECK(diverging_colour(limit, limit) == colours::diverging_positive);
  CHECK(diverging_colour(-10.0, limit) == colours::diverging_negative);
  CHECK(diverging_colour(10.0, limit) == colours::diverging_positive);
  CHECK(diverging_colour(0.0, limit) == colours::diverging_zero);
  CHECK(diverging_colour(std::nan(""), limit) == colours::not_a_number);
  // Cool below zero, warm above.
  const Rgb cool = diverging_colour(-1.0, limit);
  const Rgb warm = diverging_colour(1.0, limit);
  CHECK(cool.b > cool.r);
  CHECK(warm.r > warm.b);
}

TEST_CASE("colours: bands alternate, series colours are distinct", "[render][colours]") {
  CHECK(band_colour(0) == colours::band_0);
  CHECK(band_colour(1) == colours::band_1);
  CHECK(band_colour(2) == colours::band_0);
  CHECK(band_colour(-1) == colours::band_1);
  CHECK(colours::band_0 != colours::band_1);
  for (std::size_t a = 0; a < colours::series.size(); ++a) {
    CHECK(colours::series[a] != colours::background);
    CHECK(colours::series[a] != colours::text);
    for (std::size_t b = a + 1; b < colours::series.size(); ++b) {
      CHECK(colours::series[a] != colours::series[b]);
    }
  }
  CHECK_FALSE(series_dashed(colours::series.size() - 1));
  CHECK(series_dashed(colours::series.size()));
  CHECK(series_colour(colours::series.size()) == colours::series[0]);
}

TEST_CASE("layout: the tank box fits the view with its aspect ratio kept", "[render][layout]") {
  Frame frame;
  frame.lo = {-1.0, 2.0};
  frame.hi = {7.0, 4.0}; // 8 x 2
  frame.width = 1600;
  frame.height = 400;
  frame.label = "t = 1";
  for (bool bar : {false, true}) {
    const auto layout = detail::particle_layout(frame, bar);
    INFO("colour bar " << bar);
    CHECK(layout.box.width() / layout.box.height() == Approx(4.0));
    CHECK(layout.box.x0 >= layout.scene.x0 + layout.margin - 1e-9);
    CHECK(layout.box.x1 <= layout.scene.x1 - layout.margin + 1e-9);
    CHECK(layout.box.y0 >= layout.margin - 1e-9);
    CHECK(layout.box.y1 <= frame.height - layout.margin - layout.font_size + 1e-9); // label
    CHECK(layout.scene.x1 <= layout.colour_bar.x0 + 1e-9);
    CHECK(bar == (layout.colour_bar.width() > 0.0));
    const auto lo = detail::to_pixel(layout, frame, frame.lo[0], frame.lo[1]);
    const auto hi = detail::to_pixel(layout, frame, frame.hi[0], frame.hi[1]);
    CHECK(lo[0] == Approx(layout.box.x0));
    CHECK(lo[1] == Approx(layout.box.y0));
    CHECK(hi[0] == Approx(layout.box.x1));
    CHECK(hi[1] == Approx(layout.box.y1));
  }
}

TEST_CASE("layout: particle sizes in whole pixels", "[render][layout]") {
  Frame frame;
  frame.lo = {0.0, 0.0};
  frame.hi = {1.0, 1.0};
  frame.width = frame.height = 500;
  const auto layout = detail::particle_layout(frame, false);
  CHECK(detail::point_size_pixels(layout, 0.0) == 2);
  CHECK(detail::point_size_pixels(layout, 1e-9) == 1);
  CHECK(detail::point_size_pixels(layout, 10.0) == 64);
  CHECK(detail::point_size_pixels(layout, 0.01) ==
        static_cast<int>(std::ceil(0.01 * layout.pixels_per_unit)));
}

TEST_CASE("frame: invalid frames are refused with a reason", "[render][layout]") {
  Frame frame;
  CHECK_NOTHROW(validate(frame));
  Frame inverted = frame;
  inverted.hi = {0.0, 1.0};
  CHECK_THROWS_AS(validate(inverted), std::invalid_argument);
  Frame tiny = frame;
  tiny.width = 0;
  CHECK_THROWS_AS(validate(tiny), std::invalid_argument);
  Frame line = frame;
  line.bodies.push_back(Polygon{{{0.1, 0.1}, {0.2, 0.2}}});
  CHECK_THROWS_AS(validate(line), std::invalid_argument);
  Frame nan = frame;
  nan.bodies.push_back(Polygon{{{0.1, 0.1}, {0.2, std::nan("")}, {0.3, 0.1}}});
  CHECK_THROWS_AS(validate(nan), std::invalid_argument);
}
