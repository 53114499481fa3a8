// Due probes read together, so that the stage is evaluated once for all of them.
#include "probe_sampler.hpp"

#include <cmath>

namespace dsph::app {

namespace {

constexpr std::size_t kTime = 0, kProbe = 1; // columns of a row

// How many multiples of `every` lie at or before t (round-off absorbed).
double multiples(double t, double every) {
  return std::floor(t / every + 1e-9);
}

} // namespace

ProbeSampler::ProbeSampler(const Case& c, const LedgerHistory& rows)
    : case_(c), last_(c.probes.size(), -1.0) {
  for (const std::vector<double>& row : rows.rows)
    last_.at(static_cast<std::size_t>(row[kProbe])) = row[kTime];
}

std::vector<std::size_t> ProbeSampler::due(double t, bool ledger_sample, bool end) const {
  std::vector<std::size_t> due;
  for (std::size_t k = 0; k < case_.probes.size(); ++k) {
    const Case::Probe& probe = case_.probes[k];
    if (last_[k] == t)
      continue;
    const bool now =
        end || (probe.every > 0.0
                    ? last_[k] < 0.0 || multiples(t, probe.every) > multiples(last_[k], probe.every)
                    : ledger_sample);
    if (now)
      due.push_back(k);
  }
  return due;
}

void ProbeSampler::sample(Simulation& sim, const std::vector<std::size_t>& due,
                          LedgerHistory& rows) const {
  if (due.empty())
    return;
  const double t = sim.time();
  std::vector<Vec> points;
  for (const std::size_t k : due)
    points.insert(points.end(), case_.probes[k].points.begin(), case_.probes[k].points.end());
  const std::vector<ProbeValues> values = sim.probe(points);
  std::size_t at = 0;
  for (const std::size_t k : due) {
    const Case::Probe& probe = case_.probes[k];
    for (std::size_t j = 0; j < probe.points.size(); ++j, ++at) {
      const ProbeValues& v = values[at];
      rows.rows.push_back({t, static_cast<double>(k), static_cast<double>(j), probe.points[j][0],
                           probe.points[j][1], v.u, v.v, v.p, v.omega});
    }
  }
}

void ProbeSampler::done(const std::vector<std::size_t>& due, double t) {
  for (const std::size_t k : due)
    last_[k] = t;
}

} // namespace dsph::app
