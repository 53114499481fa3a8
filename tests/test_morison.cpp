// Morison's coefficients fitted back from forces made with known ones, and the outline
// area they take the inertia's scale from.
#include "bodies/solid.hpp"
#include "readings/morison.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace dsph;

namespace {

// u = U sin(2 pi t / T) sampled over `periods` whole periods, and Cd(t) from Morison's
// equation with the given coefficients for a circle of diameter L.
struct Samples {
  std::vector<double> Cd, u, dudt;
};
Samples oscillation(double Cd_M, double Ci, double periods, double noise = 0.0) {
  const double U = 1.0, T = 5.0, L = 1.0, A = M_PI / 4.0, w = 2.0 * M_PI / T;
  Samples s;
  const int n = static_cast<int>(200 * periods);
  for (int k = 0; k < n; ++k) {
    const double t = T * periods * k / n;
    const double u = U * std::sin(w * t), a = U * w * std::cos(w * t);
    s.u.push_back(u);
    s.dudt.push_back(a);
    // A tone at 6 times the motion's frequency stands for the tank's sound: orthogonal to
    // both regressors over whole periods (|u| u holds odd harmonics only), so it leaves
    // the coefficients.
    s.Cd.push_back(Cd_M * std::abs(u) * u / (U * U) + Ci * 2.0 * A * a / (U * U * L) +
                   noise * std::sin(6.0 * w * t));
  }
  return s;
}

} // namespace

TEST_CASE("Morison: the coefficients of Dütsch et al.'s KC = 5 cylinder come back") {
  const Samples s = oscillation(2.09, 1.45, 3.0);
  const MorisonFit f = morison_fit(s.Cd, s.u, s.dudt, 1.0, 1.0, M_PI / 4.0);
  CHECK(f.Cd == Approx(2.09).epsilon(1e-12));
  CHECK(f.Ci == Approx(1.45).epsilon(1e-12));
  CHECK(f.misfit <= 1e-12);
  CHECK(f.samples == 600);
  // With the tone, the coefficients stay and the misfit is the tone's share of Cd's rms.
  const Samples noisy = oscillation(2.09, 1.45, 3.0, 0.5);
  const MorisonFit g = morison_fit(noisy.Cd, noisy.u, noisy.dudt, 1.0, 1.0, M_PI / 4.0);
  CHECK(g.Cd == Approx(2.09).epsilon(1e-3));
  CHECK(g.Ci == Approx(1.45).epsilon(1e-3));
  CHECK(g.misfit > 0.1);
  CHECK(g.misfit < 0.2);
}

TEST_CASE("Morison: a motion whose two terms cannot be told apart is refused") {
  const std::vector<double> rest(10, 0.0), one(10, 1.0);
  CHECK_THROWS_WITH(morison_fit(one, rest, rest, 1.0, 1.0, 1.0), Catch::Contains("independent"));
  // A constant velocity and acceleration: |u| u and du/dt proportional.
  CHECK_THROWS_WITH(morison_fit(one, one, one, 1.0, 1.0, 1.0), Catch::Contains("independent"));
  CHECK_THROWS_AS(morison_fit({1, 2, 3}, {1, 2, 3}, {1, 2, 3}, 1.0, 1.0, 1.0),
                  std::invalid_argument);
  CHECK_THROWS_AS(morison_fit(one, rest, {1.0}, 1.0, 1.0, 1.0), std::invalid_argument);
}

TEST_CASE("The outline's area: a unit square either way round, a fine circle") {
  const std::vector<Vec> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK(outline_area(square) == 1.0);
  CHECK(outline_area({{0, 0}, {0, 1}, {1, 1}, {1, 0}}) == -1.0);
  std::vector<Vec> circle;
  for (int k = 0; k < 1000; ++k)
    circle.emplace_back(0.5 * std::cos(2 * M_PI * k / 1000), 0.5 * std::sin(2 * M_PI * k / 1000));
  // The inscribed polygon's area (n/2) r^2 sin(2 pi / n), within 7e-6 of pi r^2.
  CHECK(outline_area(circle) == Approx(500 * 0.25 * std::sin(2 * M_PI / 1000)).epsilon(1e-13));
}
