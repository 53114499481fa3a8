// A free body's swing over the window, from bodies.csv.
#include "body_swing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dsph {

std::vector<BodySwing> body_swings(const std::vector<std::string>& columns,
                                   const std::vector<std::vector<double>>& rows, double t0,
                                   double t1, const std::vector<std::string>& bodies,
                                   const std::vector<FreeMotion>& free) {
  const char* const column[free_dof_count] = {"x", "y", "angle"};
  const char* const rate[free_dof_count] = {"u", "v", "omega"};
  const std::vector<std::string> names = free_dof_names();
  std::vector<BodySwing> swings;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    BodySwing s;
    s.body = bodies[b];
    for (int d = 0; d < free_dof_count; ++d) {
      if (!free[b].free[d])
        continue;
      const auto index = [&](const char* what) {
        const std::string name = bodies[b] + ":" + what;
        const auto it = std::find(columns.begin(), columns.end(), name);
        if (it == columns.end())
          throw std::invalid_argument("bodies.csv has no column " + name);
        return static_cast<std::size_t>(it - columns.begin());
      };
      const std::size_t k = index(column[d]), kv = index(rate[d]);
      std::vector<double> t, x;
      double velocity = 0.0;
      for (const std::vector<double>& row : rows)
        if (row[0] >= t0 && row[0] <= t1) {
          t.push_back(row[0]);
          x.push_back(row[k]);
          velocity += row[kv];
        }
      if (t.size() < 4)
        throw std::invalid_argument("the window [" + std::to_string(t0) + ", " +
                                    std::to_string(t1) + "] s holds " + std::to_string(t.size()) +
                                    " rows of bodies.csv, not 4");
      DofSwing w;
      w.dof = names[d];
      double sum = 0.0;
      for (const double v : x)
        sum += v;
      w.value.mean = sum / static_cast<double>(x.size());
      double var = 0.0;
      for (const double v : x)
        var += (v - w.value.mean) * (v - w.value.mean);
      w.value.rms = std::sqrt(var / static_cast<double>(x.size()));
      w.value.min = *std::min_element(x.begin(), x.end());
      w.value.max = *std::max_element(x.begin(), x.end());
      w.amplitude = 0.5 * (w.value.max - w.value.min);
      w.tone = strongest_tone(t, x);
      w.mean_velocity = velocity / static_cast<double>(t.size());
      s.dofs.push_back(w);
    }
    swings.push_back(s);
  }
  return swings;
}

} // namespace dsph
