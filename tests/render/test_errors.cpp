// Failures are exceptions with the file in the message, and never leave half a file.
#include "png_pixels.hpp"

#include "render/chart.hpp"
#include "render/particle_pictures.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <stdexcept>

using namespace dsph::render;
using Catch::Matchers::Contains;
using dsph::render::testing::read_png;
using dsph::render::testing::ScratchFolder;

namespace {

Frame small_frame() {
  Frame frame;
  frame.lo = {0.0, 0.0};
  frame.hi = {2.0, 1.0};
  frame.width = 200;
  frame.height = 100;
  return frame;
}

} // namespace

TEST_CASE("errors: a missing folder throws a runtime_error naming the file", "[render][errors]") {
  ScratchFolder folder;
  const std::string path = folder.file("no_such_folder/trackers.png");
  CHECK_THROWS_WITH(render_trackers_png(path, small_frame(), {1.0}, {0.5}, {0}),
                    Contains("no_such_folder/trackers.png"));
  CHECK_THROWS_AS(render_trackers_png(path, small_frame(), {1.0}, {0.5}, {0}), std::runtime_error);
  CHECK_THROWS_AS(render_chart_png(path, "t", "x", "y", {}), std::runtime_error);
  CHECK(folder.entries().empty());
}

TEST_CASE("errors: a file that cannot be put in place throws and leaves no temporary",
          "[render][errors]") {
  ScratchFolder folder;
  // The target is a non-empty folder: the PNG is written, the rename must fail.
  const std::string path = folder.file("occupied.png");
  std::filesystem::create_directories(path + "/inside");
  CHECK_THROWS_AS(render_field_png(path, small_frame(), {1.0}, {0.5}, {2.0}, "p [Pa]", 0.1),
                  std::runtime_error);
  CHECK(folder.entries() == std::vector<std::string>{"occupied.png"});
  CHECK(std::filesystem::is_directory(path));
}

TEST_CASE("errors: arrays that do not fit together are refused", "[render][errors]") {
  ScratchFolder folder;
  const std::string path = folder.file("bad.png");
  CHECK_THROWS_AS(render_trackers_png(path, small_frame(), {1.0, 1.1}, {0.5}, {0, 1}),
                  std::invalid_argument);
  CHECK_THROWS_AS(render_trackers_png(path, small_frame(), {1.0}, {0.5}, {}),
                  std::invalid_argument);
  CHECK_THROWS_AS(render_field_png(path, small_frame(), {1.0}, {0.5}, {}, "p", 0.1),
                  std::invalid_argument);
  CHECK_THROWS_AS(render_chart_png(path, "t", "x", "y", {{"a", {1.0, 2.0}, {1.0}}}),
                  std::invalid_argument);
  CHECK_THROWS_AS(render_chart_png(path, "t", "x", "y", {}, 0, 100), std::invalid_argument);
  Frame inverted = small_frame();
  inverted.lo = {3.0, 0.0};
  CHECK_THROWS_AS(render_trackers_png(path, inverted, {}, {}, {}), std::invalid_argument);
  CHECK(folder.entries().empty());
}

TEST_CASE("errors: rendering again replaces the picture whole", "[render][errors]") {
  ScratchFolder folder;
  const std::string path = folder.file("frame.png");
  Frame frame = small_frame();
  render_trackers_png(path, frame, {1.0}, {0.5}, {0});
  frame.width = 300;
  render_trackers_png(path, frame, {1.0}, {0.5}, {1});
  CHECK(read_png(path).width == 300);
  CHECK(folder.entries() == std::vector<std::string>{"frame.png"});
}
