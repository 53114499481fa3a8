// The background pressure a case gets when it names none (src/fluid/background_pressure.hpp):
// the rule's figures for the shipped flows, and, on the moving cylinder, that the fluid
// stays out of tension with it.
#include "fluid/background_pressure.hpp"
#include "fluid/initial_conditions.hpp"
#include "geometry/case_scene.hpp"
#include "io/case_file.hpp"
#include "stepper/simulation.hpp"
#include "stepper/time_step.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace dsph;

namespace {

// A shipped case with its p_background line dropped, and --set overrides.
io::LoadedCase without_background_pressure(const std::string& file,
                                           const std::vector<std::string>& overrides = {}) {
  std::ifstream in(DELTASPH_SOURCE_DIR "/cases/" + file);
  std::ostringstream text;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("p_background", 0) != 0)
      text << line << "\n";
  io::LoadedCase loaded =
      io::load_case_text(text.str(), file, DELTASPH_SOURCE_DIR "/cases", overrides);
  REQUIRE_FALSE(loaded.background_pressure_given);
  return loaded;
}

BackgroundPressure default_for(const Case& c) {
  const geometry::Scene scene = geometry::build_scene(c);
  const TimeStep ts = choose_time_step(c);
  return default_background_pressure(c, geometry::make_solids(c, scene), ts.dt, ts.steps);
}

} // namespace

TEST_CASE("A case without a background pressure gets one from its flow's speeds") {
  // The cylinder: U = 1 after the ramp, D = 1 in a 5 m tank (b = 0.2), the ramp's peak
  // acceleration a = 2 U / t_ramp = 2 (S'(1/2) = 2), l = D / 2: 1.5 (1 / 0.8)^2 + 1.
  const BackgroundPressure cylinder =
      default_for(without_background_pressure("cylinder.toml").data);
  INFO(cylinder.why);
  CHECK(cylinder.value == Approx(1.5 / 0.64 + 1.0).epsilon(1e-12));
  CHECK_THAT(cylinder.why, Catch::Contains("body 'cylinder'") && Catch::Contains("b = 0.2"));
  // Taylor-Green: no body, so none (a background pressure only adds error there).
  const io::LoadedCase tg = io::load_case(DELTASPH_SOURCE_DIR "/cases/taylor_green.toml");
  REQUIRE_FALSE(tg.background_pressure_given);
  CHECK(default_for(tg.data).value == 0.0);
  // Fluid at rest, no body moving: nothing to offset.
  const io::LoadedCase still = io::load_case(DELTASPH_SOURCE_DIR "/cases/hydrostatic.toml");
  CHECK(default_for(still.data).value == 0.0);
}

TEST_CASE("The set default is in the case and in its resolved text, marked as the default") {
  io::LoadedCase loaded = without_background_pressure("cylinder.toml");
  io::set_default_background_pressure(loaded, 2.75, "the rule");
  CHECK(loaded.data.fluid.p_background == 2.75);
  CHECK_THAT(loaded.resolved_toml,
             Catch::Contains("# p_background: not given; the default for this flow, the rule\n"
                             "p_background = 2.75  #"));
  // Read back, the resolved case names it: a restart reads the same case.
  const io::LoadedCase again = io::load_case_text(loaded.resolved_toml, "resolved", ".");
  CHECK(again.background_pressure_given);
  CHECK(again.data.fluid.p_background == 2.75);
}

TEST_CASE("With the default background pressure the moving cylinder's fluid stays out of tension") {
  // D/dx = 10 over the start and the growth of the wake; p_b = 0 would leave the suction
  // of the shoulders and the wake as tension.
  io::LoadedCase loaded =
      without_background_pressure("cylinder.toml", {"resolution.D_over_dx=10", "time.end=4"});
  Case& c = loaded.data;
  c.fluid.p_background = default_for(c).value;
  const geometry::Scene scene = geometry::build_scene(c);
  Simulation sim(c, initial_particles(c, scene.fluid, scene.fluid_volume),
                 geometry::make_solids(c, scene));
  double lowest = c.fluid.p_background, most_in_tension = 0.0;
  while (sim.step_index() < sim.time_step().steps) {
    REQUIRE_NOTHROW(sim.step());
    const std::vector<double>& p = sim.fluid_fields().pressure;
    const auto end = p.begin() + static_cast<long>(sim.fluid_count());
    lowest = std::min(lowest, *std::min_element(p.begin(), end));
    const double in_tension =
        static_cast<double>(std::count_if(p.begin(), end, [](double v) { return v < 0.0; }));
    most_in_tension =
        std::max(most_in_tension, in_tension / static_cast<double>(sim.fluid_count()));
  }
  const double rho_u2 = c.fluid.rho0 * c.reference.U * c.reference.U;
  WARN("cylinder D/dx = 10 to tU/D = 4 with p_b = "
       << c.fluid.p_background << ": lowest pressure " << lowest / rho_u2 << " rho0 U^2, at most "
       << most_in_tension << " of the fluid in tension; Shepard fallbacks "
       << sim.extension_counts().shepard << ", mirror nodes without fluid "
       << sim.extension_counts().empty);
  // Measured: at most 1.8e-4 of the fluid (2 particles) below p = 0 at any step, the lowest
  // -0.098 rho0 U^2 (-0.03 p_b): single particles' acoustic noise, no region in tension.
  // With p_b = 0 (to tU/D = 6): 0.24 of the fluid in tension, down to -5.2 rho0 U^2, 306
  // Shepard fallbacks.
  CHECK(most_in_tension < 1e-3);
  CHECK(lowest > -0.1 * c.fluid.p_background);
  CHECK(sim.extension_counts().shepard == 0);
  CHECK(sim.extension_counts().empty == 0);
}

TEST_CASE("A cylinder 0.1 D above the floor, at the resolution where that is 2h, holds its fluid") {
  // D/dx = 40: the gap is 2h, the least clearance check and run accept. The fluid in the
  // gap is sucked hardest (blockage 0.4 in this 2.5 D tank), so without enough background
  // pressure voids open there: measured to tU/D = 3 in an 8 D tank, 6 250 Shepard
  // fallbacks and 206 mirror nodes without fluid at p_b = 2, none at the default 5.17;
  // to tU/D = 1.5 in a 5 D tank, 1 936 and 38 at p_b = 2.
  io::LoadedCase loaded = without_background_pressure(
      "cylinder.toml",
      {"resolution.D_over_dx=40", "time.end=1.5", "domain.box=[[0.0, 0.0], [4.0, 2.5]]",
       "trackers.region=[[0.5, 0.2], [3.5, 2.3]]", "body[0].center=[1.5, 0.6]",
       "probe[0].point=[3.0, 1.5]", "probe[1].line=[[3.5, 0.1], [3.5, 2.4]]"});
  Case& c = loaded.data;
  c.fluid.p_background = default_for(c).value;
  const geometry::Scene scene = geometry::build_scene(c);
  Simulation sim(c, initial_particles(c, scene.fluid, scene.fluid_volume),
                 geometry::make_solids(c, scene));
  double deepest = 0.0;
  while (sim.step_index() < sim.time_step().steps) {
    REQUIRE_NOTHROW(sim.step());
    deepest = std::max(deepest, sim.particles_inside_bodies(0.5 * c.resolution.dx).max_depth);
  }
  WARN("cylinder 0.1 D above the floor, D/dx = 40, to tU/D = 1.5, p_b = "
       << c.fluid.p_background << ": Shepard fallbacks " << sim.extension_counts().shepard
       << ", mirror nodes without fluid " << sim.extension_counts().empty << ", deepest "
       << deepest / c.resolution.dx << " dx");
  CHECK(sim.extension_counts().shepard == 0);
  CHECK(sim.extension_counts().empty == 0);
  CHECK(deepest < 0.5 * c.resolution.dx);
}
