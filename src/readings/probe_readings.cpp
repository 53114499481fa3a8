// Pressure differences and recirculation lengths from the probes' rows.
#include "probe_readings.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

namespace dsph {

namespace {

enum Column { kT, kProbe, kPoint, kX, kY, kU, kV, kP };

} // namespace

PressureDifference pressure_difference(const std::vector<std::vector<double>>& rows, std::size_t a,
                                       std::size_t b, double t0, double t1,
                                       const SheddingCycle* lift) {
  std::map<double, double> pa, pb; // by time
  for (const std::vector<double>& r : rows) {
    if (!(r[kT] >= t0 && r[kT] <= t1))
      continue;
    if (r[kProbe] == static_cast<double>(a))
      pa[r[kT]] = r[kP];
    else if (r[kProbe] == static_cast<double>(b))
      pb[r[kT]] = r[kP];
  }
  std::vector<double> dp, times;
  for (const auto& [t, p] : pa)
    if (const auto other = pb.find(t); other != pb.end()) {
      dp.push_back(p - other->second);
      times.push_back(t);
    }
  if (dp.empty())
    throw std::invalid_argument("no sample of both probes lies in the window");
  PressureDifference d;
  d.samples = static_cast<long>(dp.size());
  d.last = dp.back();
  double sum = 0.0;
  d.dp.min = d.dp.max = dp.front();
  for (const double v : dp) {
    sum += v;
    d.dp.min = std::min(d.dp.min, v);
    d.dp.max = std::max(d.dp.max, v);
  }
  d.dp.mean = sum / static_cast<double>(dp.size());
  for (const double v : dp)
    d.dp.rms += (v - d.dp.mean) * (v - d.dp.mean);
  d.dp.rms = std::sqrt(d.dp.rms / static_cast<double>(dp.size()));
  if (lift && times.size() >= static_cast<std::size_t>(2 * (2 * lift->harmonics + 1)))
    d.half_period_after_lift_max = shedding_cycle(times, dp, lift->frequency, lift->harmonics)
                                       .at(lift->time_of_max + 0.5 / lift->frequency);
  return d;
}

Recirculation recirculation_length(const std::vector<std::vector<double>>& rows, std::size_t line,
                                   double t1) {
  Recirculation r;
  double last = -std::numeric_limits<double>::infinity();
  for (const std::vector<double>& row : rows)
    if (row[kProbe] == static_cast<double>(line) && row[kT] <= t1)
      last = std::max(last, row[kT]);
  if (!std::isfinite(last))
    return r;
  r.t = last;
  std::map<double, const std::vector<double>*> points; // by point index
  for (const std::vector<double>& row : rows)
    if (row[kProbe] == static_cast<double>(line) && row[kT] == last)
      points[row[kPoint]] = &row;
  if (points.size() < 2)
    return r;
  const std::vector<double>& first = *points.begin()->second;
  const std::vector<double>& end = *points.rbegin()->second;
  const double ex = end[kX] - first[kX], ey = end[kY] - first[kY];
  const double length = std::hypot(ex, ey);
  auto along = [&](const std::vector<double>& p) { return (p[kU] * ex + p[kV] * ey) / length; };
  auto distance = [&](const std::vector<double>& p) {
    return std::hypot(p[kX] - first[kX], p[kY] - first[kY]);
  };
  bool backflow = false;
  const std::vector<double>* previous = nullptr;
  for (const auto& [k, p] : points) {
    const double u = along(*p);
    if (u < 0.0)
      backflow = true;
    else if (backflow && previous) {
      const double u0 = along(*previous), s0 = distance(*previous), s1 = distance(*p);
      r.length = s0 + (s1 - s0) * (-u0) / (u - u0);
      return r;
    }
    previous = p;
  }
  return r;
}

} // namespace dsph
