// The observed order and Richardson estimate of three resolutions (richardson.hpp)
// against figures made with a known order and limit.
#include "readings/richardson.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>

using namespace dsph;

TEST_CASE("Richardson: a figure f* + C N^-p gives back p and f*, for any refinement ratios") {
  for (const double p : {1.0, 1.5, 2.0})
    for (const auto& N : {std::array<double, 3>{10, 20, 40}, std::array<double, 3>{10, 16, 40},
                          std::array<double, 3>{20, 30, 80}}) {
      auto f = [&](double n) { return 5.58 - 3.0 * std::pow(n, -p); };
      const Extrapolation x = richardson(N[0], f(N[0]), N[1], f(N[1]), N[2], f(N[2]));
      INFO("p = " << p << ", N = " << N[0] << ", " << N[1] << ", " << N[2]);
      CHECK(x.order == Approx(p).epsilon(1e-9));
      CHECK(x.estimate == Approx(5.58).epsilon(1e-9));
    }
}

TEST_CASE("Richardson: no order where the figure oscillates, stands still or the "
          "resolutions do not increase") {
  CHECK(std::isnan(richardson(10, 1.0, 20, 1.2, 40, 1.1).order));
  CHECK(std::isnan(richardson(10, 1.0, 20, 1.0, 40, 1.1).order));
  CHECK(std::isnan(richardson(10, 1.0, 20, 1.2, 40, 1.2).estimate));
  CHECK(std::isnan(richardson(20, 1.0, 10, 1.2, 40, 1.3).order));
}
