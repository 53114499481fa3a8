// The forces of a convergence study: each body's mean Cd_p, Cd_v, Cd and Cl over the
// case's analysis window at each resolution (and Morison's coefficients of an oscillating
// one), read back from each run's forces.csv, with
// the observed order and the Richardson estimate from each three successive resolutions
// (richardson.hpp), as columns of convergence.csv and as convergence_forces.png.
#pragma once

#include "base/case.hpp"
#include "readings/richardson.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dsph::app {

// The coefficients followed for a body: the means of Cd_p, Cd_v, Cd and Cl, and for a body
// on the harmonic law Morison's Cd and Ci over the window ("Cd_Morison", "Ci_Morison").
std::vector<std::string> convergence_coefficients(const Case::Body& b);

// One resolution's figures: means[b][q] for body b and coefficient q of
// convergence_coefficients(body b).
struct ForceMeans {
  double D_over_dx = 0.0;
  std::vector<std::vector<double>> means;
};

// The means over [c.analysis.window_start, window_end] of the run in `run_dir`: NaN, with
// a warning naming the file, when its forces.csv holds fewer than 4 rows in the window
// (the study's other columns are still worth having); throws std::runtime_error naming
// the file when there is no forces.csv.
ForceMeans window_means(const Case& c, double D_over_dx, const std::filesystem::path& run_dir);

// The columns convergence.csv gains, per body and coefficient: "<body>:<q>" (the mean),
// "order_<body>:<q>" and "richardson_<body>:<q>".
std::vector<std::string> force_columns(const Case& c);
// Row k's values for those columns: its means, and the order and estimate from rows
// k - 2, k - 1, k (NaN for the first two rows).
std::vector<double> force_row(const std::vector<ForceMeans>& runs, std::size_t k);

// Each body's line on stderr: the means at each resolution, the orders and estimates from
// the finest three; and convergence_forces.png, the means against D/dx.
void report_force_convergence(const Case& c, const std::vector<ForceMeans>& runs,
                              const std::filesystem::path& out);

} // namespace dsph::app
