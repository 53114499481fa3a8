// The shedding's cycle: the part of a force history periodic at the shedding frequency,
// read back from a synthetic history whose periodic part's extremes are known in closed
// form, with an acoustic tone and noise on top that the largest sample does not shed.
#include "readings/force_statistics.hpp"
#include "readings/shedding_cycle.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

using namespace dsph;

namespace {

// c + A cos(theta) + B cos(2 theta), B < A / 4: its extremes are at theta = 0 and pi,
// c + A + B and c - A + B (the derivative -sin(theta) (A + 4B cos(theta)) vanishes nowhere
// else).
constexpr double c = 3.2, A = 0.6, B = 0.1;
double periodic(double theta) {
  return c + A * std::cos(theta) + B * std::cos(2.0 * theta);
}

// A deterministic noise, uniform in [-1, 1].
struct Noise {
  std::uint64_t state = 12345;
  double operator()() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / static_cast<double>(1ULL << 52) - 1.0;
  }
};

} // namespace

TEST_CASE("The shedding's cycle reads back a periodic part's extremes under an acoustic tone "
          "and noise") {
  // f = 2.963 Hz (the Schäfer-Turek 2D-2 channel's shedding) over [5, 8] s: 8.9 periods,
  // not a whole number; dt = 0.00625 s as forces.csv's there. On top: a tone at 18.3 Hz (the
  // channel's first acoustic mode across) of amplitude 0.1 and noise of amplitude 0.1.
  const double f = 2.963;
  std::vector<double> t, x;
  Noise noise;
  for (int k = 0; k <= 480; ++k) {
    const double tk = 5.0 + 0.00625 * k;
    t.push_back(tk);
    x.push_back(periodic(2.0 * M_PI * f * tk) + 0.1 * std::sin(2.0 * M_PI * 18.3 * tk) +
                0.1 * noise());
  }
  const SheddingCycle s = shedding_cycle(t, x, f);
  CHECK(s.harmonics == 4);
  INFO("max " << s.max << ", min " << s.min << ", mean " << s.mean);
  CHECK(s.max == Approx(c + A + B).margin(0.01));
  CHECK(s.min == Approx(c - A + B).margin(0.01));
  CHECK(s.mean == Approx(c).margin(0.005));
  // What is left is the tone and the noise: sqrt(0.1^2 / 2 + 0.1^2 / 3) = 0.0913.
  CHECK(s.residual_rms == Approx(0.0913).epsilon(0.05));
  // The largest sample carries them: 0.1-0.2 above the periodic part's maximum.
  CHECK(*std::max_element(x.begin(), x.end()) > c + A + B + 0.1);
}

TEST_CASE("The shedding's cycle keeps no harmonic above the samples' Nyquist frequency, and "
          "refuses too few samples") {
  std::vector<double> t, x;
  for (int k = 0; k < 40; ++k) {
    t.push_back(0.1 * k);
    x.push_back(periodic(2.0 * M_PI * 1.1 * t.back()));
  }
  // Nyquist 5 Hz: 4 harmonics of 1.1 Hz; of 2.1 Hz only 2.
  CHECK(shedding_cycle(t, x, 1.1).harmonics == 4);
  CHECK(shedding_cycle(t, x, 1.1).max == Approx(c + A + B).margin(1e-9));
  CHECK(shedding_cycle(t, x, 2.1).harmonics == 2);
  CHECK_THROWS(shedding_cycle(std::vector<double>(t.begin(), t.begin() + 10),
                              std::vector<double>(x.begin(), x.begin() + 10), 1.1));
  CHECK_THROWS(shedding_cycle(t, x, 0.0));
}

TEST_CASE("A shedding body's statistics carry the cycle's extremes, not those of the samples") {
  // The shedding at 0.2 Hz with tones on top: Cl = 0.8 sin(2 pi 0.2 t) + 0.2 sin(2 pi 2.95 t),
  // Cd = 1 + 0.05 cos(2 pi 0.4 t) + 0.1 sin(2 pi 7.1 t).
  const std::vector<std::string> columns = {"t",        "cyl:Fx_p", "cyl:Fy_p",
                                            "cyl:Fx_v", "cyl:Fy_v", "cyl:Cd_p",
                                            "cyl:Cd_v", "cyl:Cl_p", "cyl:Cl_v"};
  std::vector<std::vector<double>> rows;
  for (long k = 0; k <= 4000; ++k) {
    const double tk = 0.01 * static_cast<double>(k);
    const double cl =
        0.8 * std::sin(2.0 * M_PI * 0.2 * tk) + 0.2 * std::sin(2.0 * M_PI * 2.95 * tk);
    const double cd =
        1.0 + 0.05 * std::cos(2.0 * M_PI * 0.4 * tk) + 0.1 * std::sin(2.0 * M_PI * 7.1 * tk);
    rows.push_back({tk, 0, 0, 0, 0, cd - 0.1, 0.1, cl, 0.0});
  }
  const ForceStatistics s = force_statistics(columns, rows, 5.0, 40.0, 1.0, 1.0);
  const BodyForceStatistics& b = s.bodies[0];
  REQUIRE(b.Cl_cycle);
  REQUIRE(b.Cd_cycle);
  CHECK(b.Cl.max == Approx(1.0).epsilon(0.01));
  CHECK(b.Cl_cycle->max == Approx(0.8).margin(0.005));
  CHECK(b.Cl_cycle->min == Approx(-0.8).margin(0.005));
  CHECK(b.Cl_cycle->residual_rms == Approx(0.2 / std::sqrt(2.0)).epsilon(0.02));
  CHECK(b.Cd.max == Approx(1.15).margin(0.01));
  CHECK(b.Cd_cycle->max == Approx(1.05).margin(0.002));
  CHECK(b.Cd_cycle->min == Approx(0.95).margin(0.002));
}
