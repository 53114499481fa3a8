// The run's field pictures (app/pictures.cpp): the field interpolated to the pixels,
// so that a disordered particle set shows no background through the fluid.
#include "png_pixels.hpp"

#include "app/pictures.hpp"
#include "render/particle_pictures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace dsph;
using dsph::render::testing::near;
using dsph::render::testing::read_png;
using dsph::render::testing::ScratchFolder;

namespace {

// A 2 x 1 tank at dx = 0.02 with a disc of radius 0.2 at (0.6, 0.5): the lattice outside
// the disc, each particle moved by up to 0.45 dx along each axis and one in eight taken
// away, as a flow left disordered by the boundary's start would be.
struct DisorderedFrame {
  Case c;
  io::ParticleFrame particles;
  io::OutlineFrame bodies;
  std::size_t fluid = 0;
  DisorderedFrame() {
    c.name = "disordered";
    c.domain = Domain{{0.0, 0.0}, {2.0, 1.0}, {false, false}};
    c.resolution.dx = 0.02;
    c.render.width = 1200;
    c.render.height = 600;
    c.render.fields = {"vorticity", "pressure"};
    const double dx = c.resolution.dx;
    std::mt19937 random(20261216);
    std::uniform_real_distribution<double> jitter(-0.45 * dx, 0.45 * dx), keep(0.0, 1.0);
    for (int j = 0; j < 50; ++j)
      for (int i = 0; i < 100; ++i) {
        const double x = (i + 0.5) * dx + jitter(random), y = (j + 0.5) * dx + jitter(random);
        if (keep(random) < 0.125 || std::hypot(x - 0.6, y - 0.5) < 0.2)
          continue;
        particles.x.push_back(x);
        particles.y.push_back(y);
        particles.ux.push_back(0.0);
        particles.uy.push_back(0.0);
        particles.vorticity.push_back(std::sin(3.0 * x) * std::cos(4.0 * y));
        particles.pressure.push_back(y);
        particles.volume.push_back(dx * dx);
      }
    fluid = particles.x.size();
    bodies.names = {"disc"};
    bodies.nodes.emplace_back();
    for (int k = 0; k < 96; ++k)
      bodies.nodes[0].push_back(
          {0.6 + 0.2 * std::cos(2 * M_PI * k / 96), 0.5 + 0.2 * std::sin(2 * M_PI * k / 96)});
  }
};

// Pixels of the background colour inside the tank box (3 px in from its outline) and
// outside the disc (3 px clear of it).
std::size_t background_in_fluid(const std::string& png, const render::Frame& frame) {
  const auto image = read_png(png);
  const auto layout = render::detail::particle_layout(frame, true);
  const double ppu = layout.pixels_per_unit;
  std::size_t count = 0;
  for (int j = static_cast<int>(layout.box.y0) + 3; j < static_cast<int>(layout.box.y1) - 3; ++j)
    for (int i = static_cast<int>(layout.box.x0) + 3; i < static_cast<int>(layout.box.x1) - 3;
         ++i) {
      const double x = frame.lo[0] + (i + 0.5 - layout.box.x0) / ppu;
      const double y = frame.lo[1] + (j + 0.5 - layout.box.y0) / ppu;
      if (std::hypot(x - 0.6, y - 0.5) < 0.2 + 3.0 / ppu)
        continue;
      count += near(image.at(i, j), render::colours::background, 2) ? 1 : 0;
    }
  return count;
}

} // namespace

TEST_CASE("field pictures: no background pixel in the fluid of a disordered particle set",
          "[render][field]") {
  ScratchFolder folder;
  const DisorderedFrame d;
  app::draw_pictures(d.c, d.particles, d.bodies, d.fluid, nullptr, folder.path(), 7);
  const render::Frame frame = app::picture_frame(d.c, d.particles, d.bodies);
  for (const char* name : {"vorticity_000007.png", "pressure_000007.png"}) {
    INFO(name);
    CHECK(background_in_fluid(folder.file(name), frame) == 0);
  }
  // The same particles drawn as squares of side dx (the pictures before issue 19) show
  // the background through the holes: the check above can fail.
  const std::string squares = folder.file("squares.png");
  render::render_field_png(squares, frame, d.particles.x, d.particles.y, d.particles.vorticity,
                           "vorticity [1/s]", d.c.resolution.dx);
  const std::size_t holes = background_in_fluid(squares, frame);
  WARN("the disordered set drawn as squares: " << holes << " background pixels in the fluid");
  CHECK(holes > 1000);
}
