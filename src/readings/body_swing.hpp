// What a free body's path says over a window of time (free_motion.hpp): for each of its
// free degrees of freedom the mean, the fluctuation, the amplitude (half the range) and the
// frequency of its strongest tone, and its mean velocity (a settling body's terminal
// velocity), read from the rows of bodies.csv.
#pragma once

#include "bodies/free_motion.hpp"
#include "force_statistics.hpp"

#include <string>
#include <vector>

namespace dsph {

struct DofSwing {
  std::string dof;            // "x", "y" or "rotation"
  SeriesStatistics value;     // of the position [m] or the angle [rad]
  double amplitude = 0.0;     // (max - min) / 2, [m] or [rad]
  Tone tone;                  // the strongest tone of value - mean [Hz]
  double mean_velocity = 0.0; // [m/s] or [rad/s]: the mean of u, v or omega
};

struct BodySwing {
  std::string body;
  std::vector<DofSwing> dofs; // the free ones, in FreeDof order
};

// From bodies.csv's columns ("t", then "<body>:x", "<body>:y", "<body>:angle", ... "<body>:u",
// "<body>:v", "<body>:omega", ...) and rows,
// over the rows with t in [t0, t1], for each named body and its free degrees of freedom.
// Throws std::invalid_argument when a column is missing or fewer than 4 rows lie in the
// window.
std::vector<BodySwing> body_swings(const std::vector<std::string>& columns,
                                   const std::vector<std::vector<double>>& rows, double t0,
                                   double t1, const std::vector<std::string>& bodies,
                                   const std::vector<FreeMotion>& free);

} // namespace dsph
