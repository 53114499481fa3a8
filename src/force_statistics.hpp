// What engineers read off a body's force history: the mean and the fluctuation of its
// drag and lift coefficients over a window of time, and the dominant frequency of its
// lift with the Strouhal number f L / U.
//
// The frequency is the peak of the power spectrum of Cl - mean(Cl) with a Hann window,
// evaluated as a direct Fourier sum at the sample times (so an uneven last sample does
// not matter) on a grid 1/8 of the resolution apart, refined by a parabola through the
// logarithm of the three powers around the peak. The resolution stated with it is that
// of the window, df = 1 / (t1 - t0): two frequencies closer than that are not told
// apart, and a single tone is found well within it.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace dsph {

struct SeriesStatistics {
  double mean = 0;
  double rms = 0; // of the fluctuation about the mean, sqrt(mean((x - mean)^2))
};

struct BodyForceStatistics {
  std::string body;
  SeriesStatistics Cd, Cd_p, Cd_v, Cl; // Cd = Cd_p + Cd_v, Cl = Cl_p + Cl_v
  // Dominant frequency of Cl [Hz] and f L / U; NaN when Cl does not fluctuate.
  double frequency = std::numeric_limits<double>::quiet_NaN();
  double strouhal = std::numeric_limits<double>::quiet_NaN();
};

struct ForceStatistics {
  double t0 = 0, t1 = 0;           // the window as sampled: first and last sample in it [s]
  long samples = 0;                // rows of forces.csv in the window
  double frequency_resolution = 0; // 1 / (t1 - t0) [Hz]
  double strouhal_resolution = 0;  // frequency_resolution L / U
  std::vector<BodyForceStatistics> bodies;
};

// From the columns and rows of forces.csv ("t", then "<body>:Cd_p", ... per body), over
// the rows with t in [window_start, window_end]. U and L are the case's reference speed and
// length. Throws std::invalid_argument when fewer than 4 rows lie in the window.
ForceStatistics force_statistics(const std::vector<std::string>& columns,
                                 const std::vector<std::vector<double>>& rows, double window_start,
                                 double window_end, double U, double L);

// The dominant frequency [Hz] of the samples (t_k, x_k) as described above; NaN when they
// do not vary. Needs at least 4 samples with increasing times.
double dominant_frequency(const std::vector<double>& t, const std::vector<double>& x);

} // namespace dsph
