// What a benchmark reads off the probes (probes.csv's rows: t, probe, point, x, y, u, v,
// p, omega, the probe by its index): the pressure difference between two point probes
// over a window, and the length of the recirculation behind a body along a line probe.
#pragma once

#include "force_statistics.hpp"

#include <cstddef>
#include <limits>
#include <vector>

namespace dsph {

// p_a - p_b at the samples of probes a and b (point probes, indices) with t in
// [t0, t1]: its statistics and its value at the last of them. Given a shedding body's
// lift cycle (shedding_cycle.hpp), also Schäfer & Turek's 2D-2 reading: the cycle of
// p_a - p_b at the lift's frequency, read half a period after the lift's maximum,
// Δp(t_0 + 1/(2f)) (NaN without a lift cycle, or with fewer samples than its harmonics
// need). Throws std::invalid_argument when no sample of both lies in the window.
struct PressureDifference {
  SeriesStatistics dp; // [Pa]
  double last = 0.0;
  long samples = 0;
  double half_period_after_lift_max = std::numeric_limits<double>::quiet_NaN(); // [Pa]
};
PressureDifference pressure_difference(const std::vector<std::vector<double>>& rows, std::size_t a,
                                       std::size_t b, double t0, double t1,
                                       const SheddingCycle* lift = nullptr);

// Along line probe `line` at its last sample at or before t1: the distance from its first
// point to where u . e, e the line's direction, first turns from negative to not negative
// (linear between points): the recirculation length L_a when the line starts at the
// body's rear and runs down its wake. NaN when u . e is nowhere negative along it.
struct Recirculation {
  double length = std::numeric_limits<double>::quiet_NaN(); // [m]
  double t = 0.0;                                           // of the sample [s]
};
Recirculation recirculation_length(const std::vector<std::vector<double>>& rows, std::size_t line,
                                   double t1);

} // namespace dsph
