// How long build_scene takes for about 10^6 fluid particles around three bodies. Hidden
// (run with `geometry_tests "[timing]"`): it prints figures, it never asserts a time.
#include "helpers.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <iostream>

using namespace geotest;
using dsph::geometry::build_scene;

TEST_CASE("scene build time for about a million fluid particles", "[.][timing]") {
  for (double dx : {0.01, 0.005}) {
    SceneSpec spec = tank(0, 10.5, dx); // 1.1 10^6 lattice points at dx = 0.01, 4.4 10^6 at 0.005
    OutlineSpec ellipse;
    ellipse.name = "ellipse";
    ellipse.shape = "ellipse";
    ellipse.center = Vec(5.0, 2.5);
    ellipse.semi_axes = Vec(1.0, 0.4);
    ellipse.angle_deg = 30;
    OutlineSpec wing = from_file("wing", "polygon", shapes("naca0012.poly"), Vec(7.0, 6.5));
    wing.scale = 3.0;
    wing.angle_deg = -10;
    OutlineSpec hull = from_file("hull", "stl", shapes("cylinder_prism.stl"), Vec(3.0, 7.0));
    hull.scale = 2.0;
    spec.bodies = {circle("cyl", Vec(2.5, 3.0), 1.0), ellipse, wing, hull};
    const auto start = std::chrono::steady_clock::now();
    const auto scene = build_scene(spec);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::size_t ghosts = 0, nodes = 0;
    for (const auto& s : scene.solids) {
      ghosts += s.ghost_count();
      nodes += s.node_position.size();
    }
    std::cout << "dx = " << dx << ": " << scene.fluid.size() << " fluid, " << ghosts
              << " ghost particles, " << nodes << " body nodes; build_scene " << seconds << " s\n";
    CHECK(scene.fluid.size() > 0.9 / (dx * dx * 10));
  }
}
