// Force statistics from forces.csv's columns: a synthetic history of known mean,
// amplitude and frequency is read back, the frequency within the stated resolution.
#include "readings/acoustic_modes.hpp"
#include "readings/force_statistics.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;

namespace {

const std::vector<std::string> columns = {"t",        "cyl:Fx_p", "cyl:Fy_p",
                                          "cyl:Fx_v", "cyl:Fy_v", "cyl:Cd_p",
                                          "cyl:Cd_v", "cyl:Cl_p", "cyl:Cl_v"};

// Rows at t = k dt up to `end`: Cd_p = 1.2 + 0.05 sin(4 pi f t) (drag at twice the lift's
// frequency, as behind a cylinder), Cd_v = 0.1, Cl_p + Cl_v = 0.3 + 0.5 sin(2 pi f t + 0.4).
std::vector<std::vector<double>> history(double f, double dt, double end) {
  std::vector<std::vector<double>> rows;
  for (long k = 0; k * dt <= end + 1e-12; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double cl = 0.3 + 0.5 * std::sin(2.0 * M_PI * f * t + 0.4);
    rows.push_back(
        {t, 0, 0, 0, 0, 1.2 + 0.05 * std::sin(4.0 * M_PI * f * t), 0.1, 0.8 * cl, 0.2 * cl});
  }
  return rows;
}

} // namespace

TEST_CASE("Force statistics read back a synthetic lift's mean, amplitude and frequency") {
  // f = 0.2 Hz over [10, 40] s: 6 whole periods, resolution 1/30 Hz. U = 0.5, L = 2.
  const ForceStatistics s =
      force_statistics(columns, history(0.2, 0.05, 50.0), 10.0, 40.0, 0.5, 2.0);
  REQUIRE(s.bodies.size() == 1);
  const BodyForceStatistics& b = s.bodies[0];
  CHECK(b.body == "cyl");
  CHECK(s.samples == 601);
  CHECK(s.t0 == Approx(10.0));
  CHECK(s.t1 == Approx(40.0));
  CHECK(s.frequency_resolution == Approx(1.0 / 30.0));
  CHECK(s.strouhal_resolution == Approx(4.0 / 30.0));
  // One sample of 601 counted at both ends of the periods: 1/600 of the amplitude.
  CHECK(b.Cl.mean == Approx(0.3).margin(1e-3));
  CHECK(b.Cl.rms == Approx(0.5 / std::sqrt(2.0)).epsilon(2e-3));
  CHECK(b.Cd_p.mean == Approx(1.2).margin(1e-4));
  CHECK(b.Cd_v.mean == Approx(0.1).epsilon(1e-12));
  CHECK(b.Cd_v.rms == Approx(0.0).margin(1e-12));
  CHECK(b.Cd.mean == Approx(1.3).margin(1e-4));
  CHECK(b.Cd.rms == Approx(0.05 / std::sqrt(2.0)).epsilon(2e-3));
  INFO("frequency " << b.frequency << " Hz, resolution " << s.frequency_resolution);
  CHECK(std::abs(b.frequency - 0.2) < 0.02 * s.frequency_resolution);
  CHECK(b.strouhal == Approx(b.frequency * 2.0 / 0.5));
}

TEST_CASE("The lift's frequency is found off the grid, with an uneven last sample") {
  // 0.2137 Hz over [5, 37.3] s, 6.9 periods: neither a whole number of periods nor a
  // frequency on the grid of 1/T; the last row, at 37.3, is closer than dt to the one before.
  std::vector<std::vector<double>> rows = history(0.2137, 0.04, 37.28);
  std::vector<double> last = rows.back();
  last[0] = 37.3;
  last[7] = 0.8 * (0.3 + 0.5 * std::sin(2.0 * M_PI * 0.2137 * 37.3 + 0.4));
  last[8] = last[7] / 4.0;
  rows.push_back(last);
  const ForceStatistics s = force_statistics(columns, rows, 5.0, 40.0, 1.0, 1.0);
  const double f = s.bodies[0].frequency;
  INFO("frequency " << f << " Hz, resolution " << s.frequency_resolution);
  CHECK(std::abs(f - 0.2137) < 0.02 * s.frequency_resolution);
}

TEST_CASE("Of two tones in the lift the stronger is the dominant frequency") {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.02 * k;
    const double cl = 0.2 * std::sin(2.0 * M_PI * 0.9 * t) + 0.6 * std::sin(2.0 * M_PI * 0.3 * t);
    rows.push_back({t, 0, 0, 0, 0, 1.0, 0.0, cl, 0.0});
  }
  const ForceStatistics s = force_statistics(columns, rows, 0.0, 40.0, 1.0, 1.0);
  CHECK(std::abs(s.bodies[0].frequency - 0.3) < 0.02 * s.frequency_resolution);
}

TEST_CASE("A lift that does not fluctuate has no frequency, and a short window is refused") {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k <= 100; ++k)
    rows.push_back({0.1 * k, 0, 0, 0, 0, 1.0, 0.1, 0.0, 0.0});
  const ForceStatistics s = force_statistics(columns, rows, 0.0, 10.0, 1.0, 1.0);
  CHECK(std::isnan(s.bodies[0].frequency));
  CHECK(std::isnan(s.bodies[0].strouhal));
  CHECK(s.bodies[0].Cl.rms == 0.0);
  CHECK_THROWS_WITH(force_statistics(columns, rows, 2.05, 2.35, 1.0, 1.0),
                    Catch::Contains("holds 3 force samples; the statistics need at least 4"));
}

namespace {

// Cl = A_s sin(2 pi f_s t) + A_a sin(2 pi f_a t), t = k 0.01 up to 40 s; Cd = 1.
std::vector<std::vector<double>> two_tones(double f_s, double A_s, double f_a, double A_a) {
  std::vector<std::vector<double>> rows;
  for (long k = 0; k <= 4000; ++k) {
    const double t = 0.01 * static_cast<double>(k);
    const double cl = A_s * std::sin(2.0 * M_PI * f_s * t) + A_a * std::sin(2.0 * M_PI * f_a * t);
    rows.push_back({t, 0, 0, 0, 0, 0.9, 0.1, cl, 0.0});
  }
  return rows;
}

} // namespace

// The shipped cylinder's tank (5 D high, c0 = 10 U): its first mode across is c0 / 2H =
// 1 Hz, the third 3 Hz (it printed "Strouhal 2.888" before acoustic modes were named).
TEST_CASE("A lift at the tank's acoustic mode is named as such, the shedding beside it is the "
          "Strouhal number, and extremes and a tone's amplitude are read back") {
  Case c;
  c.fluid.c0 = 10.0;
  c.domain.lo = {0.0, 0.0};
  c.domain.hi = {22.0, 5.0};
  const std::vector<AcousticMode> across = tank_acoustic_modes(c, 10.0, 1);
  REQUIRE(across.size() == 10);
  CHECK(across[0].frequency == Approx(1.0));
  CHECK(across[2].frequency == Approx(3.0));
  CHECK(across[2].name == "n = 3 along y, c0 / 2L");
  CHECK(tank_acoustic_modes(c, 1.0, 0).front().frequency == Approx(10.0 / 44.0));
  // A louder acoustic tone at 2.95 Hz and the shedding at 0.2 Hz (St 0.2 for U = L = 1).
  const ForceStatistics both =
      force_statistics(columns, two_tones(0.2, 0.3, 2.95, 0.6), 5.0, 40.0, 1.0, 1.0, across);
  const BodyForceStatistics& b = both.bodies[0];
  CHECK(b.peak.frequency == Approx(2.95).epsilon(0.01));
  CHECK(b.peak.amplitude == Approx(0.6).epsilon(0.03));
  CHECK(b.peak_mode == "n = 3 along y, c0 / 2L");
  CHECK(b.strouhal == Approx(0.2).epsilon(0.01));
  CHECK(b.shedding_amplitude == Approx(0.3).epsilon(0.03));
  CHECK(b.Cl.max == Approx(0.9).epsilon(0.02));
  CHECK(b.Cl.min == Approx(-0.9).epsilon(0.02));
  CHECK(b.Cd.max == Approx(1.0));
  // The acoustic tone alone: no Strouhal number.
  const ForceStatistics acoustic =
      force_statistics(columns, two_tones(0.2, 0.0, 2.95, 0.6), 5.0, 40.0, 1.0, 1.0, across);
  CHECK(acoustic.bodies[0].peak_mode == "n = 3 along y, c0 / 2L");
  CHECK(std::isnan(acoustic.bodies[0].strouhal));
  // Without the modes named, the same tone would read as a Strouhal number of 2.95: no
  // body sheds there, and none is reported.
  const ForceStatistics unnamed =
      force_statistics(columns, two_tones(0.2, 0.0, 2.95, 0.6), 5.0, 40.0, 1.0, 1.0);
  CHECK(std::isnan(unnamed.bodies[0].strouhal));
  CHECK(unnamed.bodies[0].peak.frequency == Approx(2.95).epsilon(0.01));
  // A tone of two periods in the window is not told from noise: no Strouhal number.
  const ForceStatistics short_window =
      force_statistics(columns, two_tones(0.2, 0.3, 2.95, 0.0), 30.0, 40.0, 1.0, 1.0, across);
  CHECK(short_window.bodies[0].peak.frequency == Approx(0.2).epsilon(0.05));
  CHECK(std::isnan(short_window.bodies[0].strouhal));
  // A lift that does not shed (its tone 0.01): no Strouhal number either.
  const ForceStatistics quiet =
      force_statistics(columns, two_tones(0.2, 0.01, 2.95, 0.0), 5.0, 40.0, 1.0, 1.0, across);
  CHECK(std::isnan(quiet.bodies[0].strouhal));
}

// A lifting body sheds about a large mean lift (a cambered or inclined section): Cl =
// 2.0 + 0.1 sin(2 pi f t), its mean twenty times its swing. The spectrum is of Cl less its
// mean, so the shedding is found at f; with the mean left in, the Hann window's leakage
// of the mean (at zero frequency) outweighs the tone.
TEST_CASE("A lifting body's shedding is found about a mean lift twenty times its swing") {
  const double f = 0.3, U = 1.0, L = 1.0;
  std::vector<std::vector<double>> rows;
  for (long k = 0; k * 0.05 <= 40.0 + 1e-12; ++k) {
    const double t = static_cast<double>(k) * 0.05;
    const double cl = 2.0 + 0.1 * std::sin(2.0 * M_PI * f * t);
    rows.push_back({t, 0, 0, 0, 0, 0.9, 0.1, 0.9 * cl, 0.1 * cl});
  }
  const ForceStatistics s = force_statistics(columns, rows, 10.0, 40.0, U, L);
  REQUIRE(s.bodies.size() == 1);
  const BodyForceStatistics& b = s.bodies[0];
  CHECK(b.Cl.mean == Approx(2.0).margin(1e-3));
  INFO("shedding " << b.frequency << " Hz, St " << b.strouhal << ", peak " << b.peak.frequency);
  CHECK(std::abs(b.peak.frequency - f) < 0.02 * s.frequency_resolution);
  CHECK(std::abs(b.frequency - f) < 0.02 * s.frequency_resolution);
  CHECK(b.strouhal == Approx(b.frequency * L / U));
  CHECK(b.shedding_amplitude == Approx(0.1).epsilon(0.02));
}
