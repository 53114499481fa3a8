// Means, fluctuations and the lift's dominant frequency from forces.csv's rows.
#include "force_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>

namespace dsph {

namespace {

SeriesStatistics statistics(const std::vector<double>& x) {
  SeriesStatistics s;
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  for (double v : x)
    s.mean += v;
  s.mean /= static_cast<double>(x.size());
  for (double v : x)
    s.rms += (v - s.mean) * (v - s.mean);
  s.rms = std::sqrt(s.rms / static_cast<double>(x.size()));
  return s;
}

std::size_t column_index(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end())
    throw std::invalid_argument("forces: no column '" + name + "'");
  return static_cast<std::size_t>(it - columns.begin());
}

// Power of the windowed samples y at frequency f.
double power(const std::vector<double>& t, const std::vector<double>& y, double f) {
  std::complex<double> sum = 0.0;
  const double w = -2.0 * M_PI * f;
  for (std::size_t k = 0; k < t.size(); ++k)
    sum += y[k] * std::polar(1.0, w * (t[k] - t.front()));
  return std::norm(sum);
}

} // namespace

double dominant_frequency(const std::vector<double>& t, const std::vector<double>& x) {
  return strongest_tone(t, x).frequency;
}

Tone strongest_tone(const std::vector<double>& t, const std::vector<double>& x,
                    const std::vector<std::pair<double, double>>& excluded) {
  const std::size_t n = t.size();
  if (n < 4 || x.size() != n)
    throw std::invalid_argument("dominant_frequency: needs at least 4 samples");
  const double span = t.back() - t.front();
  const SeriesStatistics s = statistics(x);
  if (!(span > 0.0) || !(s.rms > 1e-14 * std::max(1.0, std::abs(s.mean))))
    return Tone{};
  std::vector<double> y(n);
  double window_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double hann = 0.5 * (1.0 - std::cos(2.0 * M_PI * (t[k] - t.front()) / span));
    y[k] = (x[k] - s.mean) * hann;
    window_sum += hann;
  }
  auto allowed = [&](double f) {
    for (const auto& [centre, half_width] : excluded)
      if (std::abs(f - centre) <= half_width)
        return false;
    return true;
  };
  // From the resolution 1/span to the Nyquist frequency of the mean spacing.
  constexpr int refinement = 8;
  const double step = 1.0 / (span * refinement);
  const double nyquist = 0.5 * static_cast<double>(n - 1) / span;
  const int count = static_cast<int>(nyquist / step);
  double best = -1.0;
  int peak = refinement;
  std::vector<double> p(static_cast<std::size_t>(count + 2), 0.0);
  for (int m = refinement - 1; m <= count + 1; ++m)
    p[static_cast<std::size_t>(m)] = power(t, y, m * step);
  for (int m = refinement; m <= count; ++m)
    if (p[static_cast<std::size_t>(m)] > best && allowed(m * step)) {
      best = p[static_cast<std::size_t>(m)];
      peak = m;
    }
  if (best < 0.0)
    return Tone{};
  // Parabola through ln P at the peak and its two neighbours.
  const double a = std::log(p[static_cast<std::size_t>(peak - 1)] + 1e-300);
  const double b = std::log(p[static_cast<std::size_t>(peak)] + 1e-300);
  const double c = std::log(p[static_cast<std::size_t>(peak + 1)] + 1e-300);
  const double curvature = a - 2.0 * b + c;
  const double offset = curvature < 0.0 ? std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5) : 0.0;
  const double f = (peak + offset) * step;
  // A sin(2 pi f t) windowed sums to about (A / 2) sum(w) at f.
  return Tone{f, 2.0 * std::sqrt(power(t, y, f)) / window_sum};
}

ForceStatistics force_statistics(const std::vector<std::string>& columns,
                                 const std::vector<std::vector<double>>& rows, double window_start,
                                 double window_end, double U, double L,
                                 const std::vector<AcousticMode>& modes) {
  const std::size_t t_col = column_index(columns, "t");
  std::vector<const std::vector<double>*> in;
  for (const std::vector<double>& row : rows)
    if (row[t_col] >= window_start && row[t_col] <= window_end)
      in.push_back(&row);
  if (in.size() < 4) {
    std::ostringstream m;
    m << "the window [" << window_start << ", " << window_end << "] s holds " << in.size()
      << " force samples; the statistics need at least 4";
    throw std::invalid_argument(m.str());
  }
  ForceStatistics f;
  f.samples = static_cast<long>(in.size());
  f.t0 = (*in.front())[t_col];
  f.t1 = (*in.back())[t_col];
  f.frequency_resolution = 1.0 / (f.t1 - f.t0);
  f.strouhal_resolution = f.frequency_resolution * L / U;
  std::vector<double> t;
  for (const auto* row : in)
    t.push_back((*row)[t_col]);
  for (const std::string& name : columns) {
    const std::size_t colon = name.rfind(":Cd_p");
    if (colon == std::string::npos || colon + 5 != name.size())
      continue;
    BodyForceStatistics b;
    b.body = name.substr(0, colon);
    const std::size_t cdp = column_index(columns, b.body + ":Cd_p");
    const std::size_t cdv = column_index(columns, b.body + ":Cd_v");
    const std::size_t clp = column_index(columns, b.body + ":Cl_p");
    const std::size_t clv = column_index(columns, b.body + ":Cl_v");
    std::vector<double> Cd, Cd_p, Cd_v, Cl;
    for (const auto* row : in) {
      const std::vector<double>& r = *row;
      Cd_p.push_back(r[cdp]);
      Cd_v.push_back(r[cdv]);
      Cd.push_back(r[cdp] + r[cdv]);
      Cl.push_back(r[clp] + r[clv]);
    }
    b.Cd = statistics(Cd);
    b.Cd_p = statistics(Cd_p);
    b.Cd_v = statistics(Cd_v);
    b.Cl = statistics(Cl);
    // A peak within the window's resolution (or 5 %) of an acoustic mode is that mode's.
    std::vector<std::pair<double, double>> bands;
    for (const AcousticMode& m : modes)
      bands.emplace_back(m.frequency, std::max(f.frequency_resolution, 0.05 * m.frequency));
    b.peak = strongest_tone(t, Cl);
    for (std::size_t k = 0; k < modes.size() && std::isfinite(b.peak.frequency); ++k)
      if (std::abs(b.peak.frequency - bands[k].first) <= bands[k].second) {
        b.peak_mode = modes[k].name;
        break;
      }
    const Tone shedding = b.peak_mode.empty() ? b.peak : strongest_tone(t, Cl, bands);
    const double A = shedding.amplitude;
    const double St = shedding.frequency * L / U;
    // The variance of Cl less that of an acoustic tone at its peak.
    const double variance = b.Cl.rms * b.Cl.rms -
                            (b.peak_mode.empty() ? 0.0 : 0.5 * b.peak.amplitude * b.peak.amplitude);
    const double periods = shedding.frequency * (f.t1 - f.t0);
    if (std::isfinite(shedding.frequency) && A >= 0.02 && St >= 0.02 && St <= 1.0 &&
        periods >= 3.0 && 0.5 * A * A >= 0.25 * variance) {
      b.frequency = shedding.frequency;
      b.strouhal = b.frequency * L / U;
      b.shedding_amplitude = A;
      if (t.size() >= 18) { // 2 (2K + 1) for K = 4, fewer harmonics need fewer
        b.Cd_cycle = shedding_cycle(t, Cd, b.frequency);
        b.Cl_cycle = shedding_cycle(t, Cl, b.frequency);
      }
    }
    f.bodies.push_back(std::move(b));
  }
  return f;
}

} // namespace dsph
