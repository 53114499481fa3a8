// Bodies whose motion would carry them into a wall or into each other before the run's
// end are refused before it starts, with the time it would happen.
#include "body_clearance.hpp"
#include "input_error.hpp"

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

// The message of the InputError the check throws, or "" if it accepts.
std::string refusal(const std::vector<Solid>& solids, const Domain& d, double dt, long steps) {
  try {
    check_motion_clearance(solids, d, dt, steps);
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
