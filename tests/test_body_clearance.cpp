// Bodies that lie, or whose motion would carry them, within the kernel support 2h of a wall
// or of each other, or into them, before the run's end are refused before it starts, with
// the gap, the time it would happen and, at the start, the resolution that resolves it.
#include "base/input_error.hpp"
#include "bodies/body_clearance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace dsph;

namespace {

// A disc of radius r at `centre` (a 256-gon), moving at constant velocity v.
Solid disc(const std::string& name, const Vec& centre, double r, const Vec& v) {
  Solid s;
  s.name = name;
  s.reference_point = centre;
  for (int k = 0; k < 256; ++k) {
    const double a = 2.0 * M_PI * k / 256;
    s.outline.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  s.motion.law = MotionLawKind::table;
  s.motion.table = {{0.0, v[0], v[1], 0.0}, {1.0, v[0], v[1], 0.0}};
  return s;
}

// The same solid at rest (the fixed law).
Solid fixed(Solid s) {
  s.motion = MotionLaw{};
  return s;
}

// The message of the InputError the check throws, or "" if it accepts.
std::string refusal(const std::vector<Solid>& solids, const Domain& d, double dt, long steps,
                    const Clearance& clearance = Clearance{}) {
  try {
    check_motion_clearance(solids, d, clearance, dt, steps);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("A body carried into the tank's wall is refused at the time it reaches it") {
  const Domain tank{{0.0, 0.0}, {5.0, 2.0}, {false, false}};
  // The rightmost vertex starts at x = 2.5 and moves at 1 m/s: the wall x = 5 at t = 2.5.
  const std::vector<Solid> solids = {disc("cyl", Vec(2.0, 1.0), 0.5, Vec(1.0, 0.0))};
  CHECK(refusal(solids, tank, 0.01, 240).empty()); // to t = 2.4: clear
  const std::string m = refusal(solids, tank, 0.01, 300);
  INFO(m);
  CHECK_THAT(m, Catch::Contains("body 'cyl'") && Catch::Contains("wall x = 5") &&
                    Catch::Contains("at t = 2.5 s") && Catch::Contains("time.end = 3 s"));
  // Along a periodic axis there is no wall to reach.
  const Domain channel{{0.0, 0.0}, {5.0, 2.0}, {true, false}};
  CHECK(refusal(solids, channel, 0.01, 300).empty());
  // Downwards onto the floor y = 0 from 0.5: at t = 0.5 / 0.8 = 0.625.
  const std::string floor =
      refusal({disc("cyl", Vec(2.0, 1.0), 0.5, Vec(0.0, -0.8))}, tank, 0.005, 400);
  CHECK_THAT(floor, Catch::Contains("wall y = 0 at t = 0.625 s"));
}

TEST_CASE("Bodies carried into each other are refused at the time they meet") {
  const Domain tank{{0.0, 0.0}, {8.0, 2.0}, {false, false}};
  // Gap 2 - 0.8 = 1.2 closed at 1 m/s: they meet at t = 1.2 (a 256-gon's vertex meets
  // the other's edge a little later, within one sample of 0.01 s here).
  const std::vector<Solid> solids = {disc("a", Vec(1.0, 1.0), 0.4, Vec(1.0, 0.0)),
                                     disc("b", Vec(3.0, 1.0), 0.4, Vec(0.0, 0.0))};
  CHECK(refusal(solids, tank, 0.01, 119).empty());
  const std::string m = refusal(solids, tank, 0.01, 200);
  INFO(m);
  CHECK_THAT(m, Catch::Contains("bodies 'a' and 'b'") && Catch::Contains("into each other"));
  const double t = std::stod(m.substr(m.find("at t = ") + 7));
  CHECK(t >= 1.2);
  CHECK(t <= 1.21 + 1e-9);
}

TEST_CASE(
    "A body within 2h of a wall is refused with the gap and the resolution that resolves it") {
  const Domain tank{{0.0, 0.0}, {5.0, 2.0}, {false, false}};
  // A cylinder of D = 1 at rest, 0.1 D above the floor; h/dx = 2.
  const std::vector<Solid> at_rest = {fixed(disc("cyl", Vec(2.0, 0.6), 0.5, Vec(0.0, 0.0)))};
  const Clearance d_over_dx_20{0.2, 2.0, 1.0}; // dx = 0.05: 2h = 0.2 > 0.1
  const std::string m = refusal(at_rest, tank, 0.01, 100, d_over_dx_20);
  INFO(m);
  CHECK_THAT(m, Catch::Contains("body 'cyl': it lies 0.1 m from the tank's wall y = 0") &&
                    Catch::Contains("2h = 0.2 m") && Catch::Contains("dx <= 0.025 m") &&
                    Catch::Contains("resolution.D_over_dx >= 40"));
  // At the resolution the message names, 2h equals the gap: accepted.
  CHECK(refusal(at_rest, tank, 0.01, 100, Clearance{0.1, 2.0, 1.0}).empty());
  // A body carried towards a wall is refused when it comes within 2h, before it touches:
  // the rightmost vertex from x = 2.5 at 1 m/s is 0.2 from x = 5 at t = 2.3.
  const std::vector<Solid> moving = {disc("cyl", Vec(2.0, 1.0), 0.5, Vec(1.0, 0.0))};
  CHECK(refusal(moving, tank, 0.01, 229, d_over_dx_20).empty());
  const std::string near = refusal(moving, tank, 0.01, 300, d_over_dx_20);
  INFO(near);
  CHECK_THAT(near,
             Catch::Contains(
                 "within the kernel support 2h = 0.2 m of the tank's wall x = 5 at t = 2.31 s"));
}

TEST_CASE("Bodies within 2h of each other are refused, at the start and along their motion") {
  const Domain tank{{0.0, 0.0}, {8.0, 2.0}, {false, false}};
  const Clearance support{0.2, 2.0, 1.0};
  // 0.15 apart at rest: dx <= 0.15 / 4 resolves it, D/dx >= 27.
  std::vector<Solid> apart = {fixed(disc("a", Vec(1.0, 1.0), 0.4, Vec(0.0, 0.0))),
                              fixed(disc("b", Vec(1.95, 1.0), 0.4, Vec(0.0, 0.0)))};
  const std::string m = refusal(apart, tank, 0.01, 100, support);
  INFO(m);
  CHECK_THAT(m, Catch::Contains("bodies 'a' and 'b': they lie 0.15 m apart") &&
                    Catch::Contains("resolution.D_over_dx >= 27"));
  // 0.25 apart: clear of 2h = 0.2.
  apart[1].reference_point = Vec(2.05, 1.0);
  CHECK(refusal(apart, tank, 0.01, 100, support).empty());
  // Gap 1.2 closed at 1 m/s: within 0.2 after t = 1.0, before they meet at 1.2.
  const std::vector<Solid> closing = {disc("a", Vec(1.0, 1.0), 0.4, Vec(1.0, 0.0)),
                                      disc("b", Vec(3.0, 1.0), 0.4, Vec(0.0, 0.0))};
  const std::string near = refusal(closing, tank, 0.01, 200, support);
  INFO(near);
  CHECK_THAT(near, Catch::Contains("their motions carry them within the kernel support 2h = 0.2 m "
                                   "of each other at t = 1.01 s"));
}

TEST_CASE("A body spinning in place is refused when its turning outline reaches a wall") {
  // A plate 2 x 0.2 m about its centre (2, 0.9), turning at 0.5 rad/s under the fixed law:
  // its lowest corner is at y = 0.9 - sin(theta) - 0.1 cos(theta), which reaches the floor
  // at theta = asin(0.9 / sqrt(1.01)) - atan(0.1) = 1.00996 rad, t = 2.0199 s. Unturned it
  // stays 0.8 m above the floor.
  Solid plate;
  plate.name = "plate";
  plate.reference_point = Vec(2.0, 0.9);
  plate.outline = {Vec(-1.0, -0.1), Vec(1.0, -0.1), Vec(1.0, 0.1), Vec(-1.0, 0.1)};
  plate.motion.law = MotionLawKind::fixed;
  plate.motion.omega = 0.5;
  const Domain tank{{0.0, 0.0}, {5.0, 2.0}, {false, false}};
  CHECK(refusal({plate}, tank, 0.01, 201).empty()); // to t = 2.01: clear
  const std::string m = refusal({plate}, tank, 0.01, 400);
  INFO(m);
  CHECK_THAT(m, Catch::Contains("body 'plate'") && Catch::Contains("wall y = 0"));
  const double t = std::stod(m.substr(m.find("at t = ") + 7));
  CHECK(t >= 2.0199);
  CHECK(t <= 2.0299 + 1e-9);
}
