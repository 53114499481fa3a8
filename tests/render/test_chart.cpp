// Pixel facts of line charts: one curve per series, each in its documented colour.
#include "png_pixels.hpp"

#include "render/chart.hpp"
#include "render/colours.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph::render;
using dsph::render::testing::columns_with;
using dsph::render::testing::count_near;
using dsph::render::testing::read_png;
using dsph::render::testing::ScratchFolder;

TEST_CASE("chart: one curve per series, each in its own colour across the plot",
          "[render][chart]") {
  ScratchFolder folder;
  const std::size_t n_series = colours::series.size();
  std::vector<Series> series(n_series);
  for (std::size_t s = 0; s < n_series; ++s) {
    series[s].name = "P_" + std::to_string(s);
    for (int k = 0; k <= 400; ++k) {
      const double t = 0.025 * k;
      series[s].x.push_back(t);
      series[s].y.push_back(3.0 * static_cast<double>(s) + std::sin(t + static_cast<double>(s)));
    }
  }
  const std::string path = folder.file("powers.png");
  render_chart_png(path, "powers", "t U/D [-]", "power [W/m]", series, 1200, 700);

  const auto image = read_png(path);
  REQUIRE(image.width == 1200);
  REQUIRE(image.height == 700);
  CHECK(image.at(2, 2) == colours::background);
  for (std::size_t s = 0; s < n_series; ++s) {
    INFO("series " << s);
    const Rgb c = series_colour(s);
    // A curve spans most of the plot's width; the legend's sample line alone spans a few
    // dozen columns.
    CHECK(columns_with(image, c, 8) > 600);
    CHECK(count_near(image, c, 8) > 1200);
  }
  CHECK(count_near(image, colours::text, 60) > 500); // title, axis titles, tick labels
}

TEST_CASE("chart: series of unequal x ranges and an empty series", "[render][chart]") {
  ScratchFolder folder;
  std::vector<Series> series{{"E_K", {0.0, 1.0, 2.0}, {0.0, 1.0, 4.0}},
                             {"E_C", {1.0, 5.0}, {2.0, -1.0}},
                             {"empty", {}, {}}};
  const std::string path = folder.file("energy.png");
  render_chart_png(path, "energy", "t [s]", "energy [J/m]", series, 600, 400);
  const auto image = read_png(path);
  CHECK(count_near(image, series_colour(0), 8) > 100);
  CHECK(count_near(image, series_colour(1), 8) > 100);
}

// The ledger's energy.png had its legend over the end of W_bf: five curves that all end
// at the top right, where the legend used to stand, and one that fills the top left.
// Every curve must still show in the last tenth of the plot's width.
TEST_CASE("chart: the legend hides no curve", "[render][chart]") {
  ScratchFolder folder;
  std::vector<Series> series(6);
  for (std::size_t s = 0; s < series.size(); ++s) {
    series[s].name = "W_" + std::to_string(s) + " (a long name, as the ledger's are)";
    for (int k = 0; k <= 200; ++k) {
      const double t = 0.05 * k;
      series[s].x.push_back(t);
      series[s].y.push_back(s == 5 ? 10.0 - t : t * (1.0 - 0.05 * static_cast<double>(s)));
    }
  }
  const std::string path = folder.file("energy.png");
  render_chart_png(path, "energy", "t U/D [-]", "energy [J/m]", series, 1200, 600);
  const auto image = read_png(path);
  const dsph::render::detail::PixelRect right_end{0.86 * image.width, 0.0, 0.95 * image.width,
                                                  static_cast<double>(image.height)};
  for (std::size_t s = 0; s < series.size(); ++s) {
    INFO("series " << s);
    CHECK(count_near(image, series_colour(s), 8, right_end) > 60);
  }
}
