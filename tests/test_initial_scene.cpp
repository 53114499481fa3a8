// The initial scene without holes: the lattice cut at the body's surface itself, so that
// the kernel sum sum_j W_ij V_j over fluid and the ghosts a particle sees is 1 for every
// particle of the first layers round a body, smooth or with corners and thin tips. With every
// cell whole (scheme.surface_cells = "whole"), where each point stands for dx^2: a hole in
// the ghosts' layout shows as a sum below 1. Split at the outline (the default), the points
// beside the surface stand for between about 0.5 and 1.7 dx^2 where they sit on the lattice,
// and the sum departs from 1 by the same token, not by a hole (measured at D/dx = 20: within
// 2.4 % round the circle, 4.3 % round the ellipse, 4.6 % round the square at 10 and 45
// degrees, 4.2 % round the NACA 0012; WARN).
#include "bodies/solid.hpp"
#include "boundary_scene.hpp"
#include "io/case_file.hpp"
#include "stepper/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace dsph;
using namespace dsph::boundary_test;

namespace {

struct KernelSumRange {
  double lowest = 1.0, highest = 1.0;
  std::size_t particles = 0; // fluid particles within the kernel support of the surface
};

// Over the fluid particles within 2h of the body's outline at t = 0.
KernelSumRange first_layers(const std::string& case_file, std::vector<std::string> overrides) {
  overrides.push_back("resolution.D_over_dx=20");
  const io::LoadedCase loaded =
      io::load_case(std::string(DELTASPH_SOURCE_DIR "/cases/") + case_file, overrides);
  Simulation sim = make_simulation(loaded.data);
  const OutputFields& out = sim.output_fields();
  const Solid& body = sim.solids().front();
  REQUIRE(!body.is_walls());
  const RigidState state = rigid_state(body.motion, 0.0);
  const double reach = 2.0 * loaded.data.h();
  const StateView<const double> y = sim.state();
  KernelSumRange range;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    if (distance_to_outline(body, state, Vec(y.r[0][i], y.r[1][i])) > reach)
      continue;
    ++range.particles;
    range.lowest = std::min(range.lowest, out.kernel_sum[i]);
    range.highest = std::max(range.highest, out.kernel_sum[i]);
  }
  return range;
}

void check_full_support(const std::string& case_file, std::vector<std::string> overrides) {
  std::vector<std::string> split_cells = overrides;
  split_cells.push_back("scheme.surface_cells=split");
  const KernelSumRange split = first_layers(case_file, split_cells);
  WARN(case_file << " with the cells split: kernel sum in [" << split.lowest << ", "
                 << split.highest << "]");
  overrides.push_back("scheme.surface_cells=whole");
  const KernelSumRange range = first_layers(case_file, overrides);
  INFO(case_file << ": " << range.particles << " particles within 2h, kernel sum in ["
                 << range.lowest << ", " << range.highest << "]");
  REQUIRE(range.particles > 100);
  CHECK(range.lowest > 0.99);
  CHECK(range.highest < 1.01);
}

} // namespace

TEST_CASE("Initial scene: the kernel sum is 1 within 1 % round a circle") {
  check_full_support("cylinder.toml", {});
}

TEST_CASE("Initial scene: the kernel sum is 1 within 1 % round the paper's inclined ellipse") {
  check_full_support("ellipse.toml", {});
}

TEST_CASE("Initial scene: the kernel sum is 1 within 1 % round a square, on and off the lattice") {
  check_full_support("square_prism.toml", {"body[0].angle_deg=0.0"});
  check_full_support("square_prism.toml", {"body[0].angle_deg=45.0"});
  check_full_support("square_prism.toml", {"body[0].angle_deg=10.0"});
}

TEST_CASE("Initial scene: the kernel sum is 1 within 1 % round the NACA 0012, trailing edge too") {
  check_full_support("naca0012.toml", {});
}

// With the cells the surface cuts split (the default), the fluid's mass at the start is rho0
// times the tank's area less the body's, the outline's own (shoelace) area: to round-off,
// where whole cells miss it by rho0 (N dx^2 - A), N the lattice points inside the body.
// (The mass's own rounding: 1e-11 of it allowed; whole cells miss by a few 1e-5 of it here.)
TEST_CASE("Initial scene: the fluid's mass is rho0 times the tank's area less the body's") {
  for (const char* case_file : {"cylinder.toml", "square_prism.toml", "naca0012.toml"}) {
    CAPTURE(case_file);
    const io::LoadedCase loaded =
        io::load_case(std::string(DELTASPH_SOURCE_DIR "/cases/") + case_file,
                      {"resolution.D_over_dx=20", "scheme.surface_cells=split"});
    const Case& c = loaded.data;
    Simulation sim = make_simulation(c);
    double lattice_area = 1.0;
    for (int a = 0; a < dim; ++a)
      lattice_area *= std::floor(c.domain.length(a) / c.resolution.dx + 1e-9) * c.resolution.dx;
    const Solid& body = sim.solids().front();
    const double area = std::abs(outline_area(body.outline));
    double mass = 0.0;
    for (double m : sim.mass())
      mass += m;
    WARN(case_file << ": fluid mass " << mass << " kg/m against rho0 (lattice area - A) = "
                   << c.fluid.rho0 * (lattice_area - area));
    CHECK(mass == Approx(c.fluid.rho0 * (lattice_area - area)).epsilon(1e-11));
  }
}
