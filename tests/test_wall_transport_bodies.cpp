// The transport at the walls (wall_transport.hpp) above a curved surface and at a corner,
// where the ghosts a particle sees belong to different surface points and only the nearest
// one gives the surface below it: the expected velocities come from the outline's exact
// geometry (the circle's radius through the particle, the square's face), not from the
// ghosts the code builds.
#include "boundary_scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace dsph;
using namespace dsph::boundary_test;

namespace {

constexpr double dx = 0.05;

Case tank_with(const Case::Body& b) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {2.0, 1.5}, {false, false}};
  c.resolution.dx = dx;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  c.scheme.shifting = Shifting::none; // carried by u alone but for the walls' correction
  c.scheme.wall_transport = WallTransport::no_penetration;
  c.bodies = {b};
  return c;
}

// A test particle: where it is, its velocity, and the surface's exact height and normal.
struct Probe {
  Vec x, u, n;
  double z; // height above the surface along n [m]
};

// The scene's fluid with the probes added (none of the lattice's particles within dx of a
// probe, so that each probe's own neighbours are the scene's), one stage evaluated; the
// largest error of the carried velocity against the law with the exact surface.
double largest_error(const Case& c, const std::vector<Probe>& probes, double tolerance) {
  const geometry::Scene scene = geometry::build_scene(c);
  FluidParticles lattice = initial_particles(c, scene.fluid, scene.fluid_volume);
  FluidParticles fluid;
  for (std::size_t i = 0; i < lattice.size(); ++i) {
    const Vec xi(lattice.r[0][i], lattice.r[1][i]);
    const bool clear = std::all_of(probes.begin(), probes.end(),
                                   [&](const Probe& p) { return (p.x - xi).norm() > dx; });
    if (clear)
      fluid.push_back(xi, Vec::Zero(), lattice.rho[i], lattice.mass[i]);
  }
  const std::size_t first = fluid.size();
  for (const Probe& p : probes)
    fluid.push_back(p.x, p.u, c.fluid.rho0, c.fluid.rho0 * dx * dx);
  Simulation sim(c, fluid, geometry::make_solids(c, scene));
  std::vector<double> dydt;
  sim.derivative(dydt);
  const StateView<const double> rate(sim.layout(), dydt.data());
  double worst = 0.0;
  for (std::size_t k = 0; k < probes.size(); ++k) {
    const Probe& p = probes[k];
    const double into = p.u.dot(p.n); // the body is at rest
    const double w = std::clamp(p.z / (0.5 * dx), 0.0, 1.0);
    const Vec expected = into < 0.0 ? Vec(p.u - ((1.0 - w) * into) * p.n) : p.u;
    const Vec carried(rate.r[0][first + k], rate.r[1][first + k]);
    const double error = (carried - expected).norm() / p.u.norm();
    INFO("probe at " << p.x.transpose() << ", z = " << p.z / dx << " dx: carried at "
                     << carried.transpose() << ", expected " << expected.transpose());
    CHECK(error < tolerance);
    worst = std::max(worst, error);
  }
  return worst;
}

} // namespace

TEST_CASE("Above a cylinder a particle within dx/2 of the surface is not carried into it, "
          "along the radius through it") {
  // R = 0.3 = 6 dx at (1, 0.75); probes round the circle at heights 0 to 0.4 dx, moving
  // into it at 0.7 m/s with 0.3 m/s along it (|u| = 0.76 m/s). The ghosts' surface points
  // are the body nodes, dx apart along the circle: the nearest lies within dx/(2R) =
  // 0.083 rad of the radius through the probe, which turns the correction (at most
  // 0.7 m/s) by up to 0.058 m/s and lowers the height by up to R (1 - cos 0.083) = 0.02 dx
  // (w by 0.04 of 0.7 m/s): 0.1 |u| in all, where the other ghosts within 2h lie up to
  // 40 degrees round (measured: 0.056 |u| at most).
  Case::Body b;
  b.shape.name = "cylinder";
  b.shape.shape = "circle";
  b.shape.center = Vec(1.0, 0.75);
  b.shape.radius = 0.3;
  std::vector<Probe> probes;
  const std::vector<double> heights = {0.0, 0.1, 0.25, 0.4};
  for (int k = 0; k < 12; ++k) {
    const double angle = 2.0 * M_PI * (k + 0.37) / 12.0;
    const Vec n(std::cos(angle), std::sin(angle)), t(-n[1], n[0]);
    const double z = heights[k % heights.size()] * dx;
    probes.push_back({b.shape.center + (b.shape.radius + z) * n, -0.7 * n + 0.3 * t, n, z});
  }
  const double worst = largest_error(tank_with(b), probes, 0.1);
  WARN("largest error of the carried velocity above the cylinder: " << worst << " |u|");
}

TEST_CASE("Near a square's corner a particle is held by the face below it, not by the "
          "corner's other face") {
  // A square of side 0.6 at (1, 0.75): probes above its top face and beside its right face,
  // 0.3 dx to 1 dx from the corner (1.3, 1.05), moving into their face and towards the
  // corner. The other face's ghosts lie within 2h of them too. The face is flat and the
  // nearest surface point on it, so the law holds to round-off (measured: 6e-16 |u|). The
  // first ghost each probe meets here happens to be its own face's: a transport that took
  // the first ghost instead of the nearest passes this test and fails the cylinder's.
  Case::Body b;
  b.shape.name = "square";
  b.shape.shape = "polygon";
  b.shape.file = DELTASPH_SOURCE_DIR "/cases/shapes/square.poly";
  b.shape.center = Vec(1.0, 0.75);
  b.shape.scale = 0.6;
  const Vec corner(1.3, 1.05), up(0.0, 1.0), right(1.0, 0.0);
  std::vector<Probe> probes;
  const std::vector<double> heights = {0.0, 0.2, 0.4};
  for (std::size_t k = 0; k < heights.size(); ++k) {
    const double z = heights[k] * dx, back = (0.3 + 0.35 * k) * dx;
    // Above the top face, moving down and right; beside the right face, moving left and up.
    probes.push_back({corner + z * up - back * right, Vec(0.3, -0.7), up, z});
    probes.push_back({corner + z * right - back * up, Vec(-0.7, 0.3), right, z});
  }
  const double worst = largest_error(tank_with(b), probes, 1e-12);
  WARN("largest error of the carried velocity at the square's corner: " << worst << " |u|");
}
