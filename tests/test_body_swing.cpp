// A free body's swing from bodies.csv's columns: a synthetic path of known mean, amplitude,
// frequency and drift is read back over a window.
#include "readings/body_swing.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;

TEST_CASE("A free body's swing: mean, amplitude, frequency and mean velocity over the window") {
  // y = 2 + 0.3 sin(2 pi f t), settling in x at -0.05 m/s, over t in [0, 20] s at 1 ms.
  const double f = 0.75, A = 0.3;
  const std::vector<std::string> columns = {"t",    "b:x",     "b:y",  "b:angle", "b:u",
                                            "b:v",  "b:omega", "b:ax", "b:ay",    "b:alpha",
                                            "b:Fx", "b:Fy",    "b:Mz"};
  std::vector<std::vector<double>> rows;
  for (long k = 0; k <= 20000; ++k) {
    const double t = 1e-3 * static_cast<double>(k);
    const double w = 2.0 * M_PI * f;
    rows.push_back({t, 1.0 - 0.05 * t, 2.0 + A * std::sin(w * t), 0.0, -0.05,
                    A * w * std::cos(w * t), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  }
  FreeMotion free;
  free.free = {true, true, false};
  // Over 12 whole periods, t in [4, 20] s.
  const std::vector<BodySwing> s = body_swings(columns, rows, 4.0, 20.0, {"b"}, {free});
  REQUIRE(s.size() == 1);
  REQUIRE(s[0].dofs.size() == 2);
  const DofSwing& x = s[0].dofs[0];
  const DofSwing& y = s[0].dofs[1];
  CHECK(x.dof == "x");
  CHECK(x.mean_velocity == Approx(-0.05));
  CHECK(x.value.mean == Approx(1.0 - 0.05 * 12.0)); // the path's middle, t = 12 s
  CHECK(y.dof == "y");
  CHECK(y.value.mean == Approx(2.0).margin(1e-4));
  CHECK(y.amplitude == Approx(A).epsilon(1e-6));
  CHECK(y.value.rms == Approx(A / std::sqrt(2.0)).epsilon(1e-3));
  CHECK(y.tone.frequency == Approx(f).margin(1.0 / 16.0)); // the window's resolution 1/16 Hz
  CHECK(std::abs(y.mean_velocity) < 1e-4);
  // The rotation is not free, so it is not read; a missing column is named.
  CHECK_THROWS_WITH(body_swings({"t", "b:x"}, rows, 4.0, 20.0, {"b"}, {free}),
                    Catch::Contains("b:u"));
}
