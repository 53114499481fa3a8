// What the benchmarks read off the probes, from synthetic probes.csv rows whose answers
// are known in closed form: the pressure difference's statistics, Schäfer & Turek's
// Δp(t_0 + 1/(2f)) half a period after the lift's maximum, and the recirculation length.
#include "readings/probe_readings.hpp"
#include "readings/shedding_cycle.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;

namespace {

// Rows t, probe, point, x, y, u, v, p, omega.
std::vector<double> row(double t, double probe, double point, double x, double u, double p) {
  return {t, probe, point, x, 0.0, u, 0.0, p, 0.0};
}

} // namespace

TEST_CASE("The pressure difference of two probes, and its reading half a period after the lift's "
          "maximum") {
  // f = 3 Hz over [5, 8] s (9 periods), dt = 0.005 s. Cl = sin(2 pi f t - 0.7), largest at
  // 2 pi f t_0 = 0.7 + pi/2; Δp = p_front - p_rear = 2.4 + 0.06 cos(4 pi f t) +
  // 0.02 sin(2 pi f t): at t_0 + 1/(2f) its phase 2 pi f t = 0.7 + 3 pi/2, so
  // Δp = 2.4 + 0.06 cos(1.4 + 3 pi) + 0.02 sin(0.7 + 3 pi/2).
  const double f = 3.0;
  std::vector<std::vector<double>> rows;
  std::vector<double> t, cl;
  for (int k = 0; k <= 600; ++k) {
    const double tk = 5.0 + 0.005 * k, w = 2.0 * M_PI * f * tk;
    const double dp = 2.4 + 0.06 * std::cos(2.0 * w) + 0.02 * std::sin(w);
    rows.push_back(row(tk, 0, 0, 0.15, 0.0, 10.0 + dp));
    rows.push_back(row(tk, 1, 0, 0.25, 0.0, 10.0));
    t.push_back(tk);
    cl.push_back(std::sin(w - 0.7));
  }
  const PressureDifference plain = pressure_difference(rows, 0, 1, 5.0, 8.0);
  CHECK(plain.samples == 601);
  CHECK(plain.dp.mean == Approx(2.4).margin(2e-4));
  CHECK(plain.last == Approx(2.4 + 0.06 * std::cos(2.0 * 2.0 * M_PI * f * 8.0) +
                             0.02 * std::sin(2.0 * M_PI * f * 8.0)));
  CHECK(std::isnan(plain.half_period_after_lift_max));
  const SheddingCycle lift = shedding_cycle(t, cl, f);
  const double expected =
      2.4 + 0.06 * std::cos(1.4 + 3.0 * M_PI) + 0.02 * std::sin(0.7 + 1.5 * M_PI);
  const PressureDifference d = pressure_difference(rows, 0, 1, 5.0, 8.0, &lift);
  CHECK(d.half_period_after_lift_max == Approx(expected).margin(1e-4));
  // Read at the lift's maximum itself it would be another figure.
  CHECK(std::abs(expected -
                 (2.4 + 0.06 * std::cos(1.4 + M_PI) + 0.02 * std::sin(0.7 + 0.5 * M_PI))) > 0.01);
  CHECK_THROWS(pressure_difference(rows, 0, 1, 9.0, 10.0));
}

TEST_CASE("The recirculation length is where the velocity along a line turns from back to "
          "forward") {
  // A line of 11 points from x = 0.25 to 0.35, u = x - 0.2834 (back flow up to 0.0334 m
  // from the line's start); a later sample with none, and one after t1.
  std::vector<std::vector<double>> rows;
  for (int k = 0; k <= 10; ++k) {
    const double x = 0.25 + 0.01 * k;
    rows.push_back(row(1.0, 2, k, x, x - 0.2834, 0.0));
    rows.push_back(row(3.0, 2, k, x, 1.0, 0.0));
  }
  const Recirculation r = recirculation_length(rows, 2, 2.0);
  CHECK(r.t == 1.0);
  CHECK(r.length == Approx(0.0334).margin(1e-12));
  CHECK(std::isnan(recirculation_length(rows, 2, 3.0).length));
}
