// The shedding's cycle of a force coefficient: its part periodic at the shedding
// frequency f,
//   x_f(t) = c_0 + sum_{k=1..K} (a_k cos 2 pi k f t + b_k sin 2 pi k f t),
// fitted by least squares to the samples of the window (the normal equations of 2K + 1
// unknowns), its extremes over one period, and the rms of what the fit leaves (the tank's
// acoustic ringing and the particles' noise of a weakly compressible flow, which the
// incompressible benchmarks do not have). Schäfer & Turek's c_D,max and c_L,max are the
// extremes of a periodic signal: of x_f, not of the largest noisy sample. With K = 4 the
// lift's first four harmonics and the drag's first two (it oscillates at 2f) are kept.
#pragma once

#include <vector>

namespace dsph {

struct SheddingCycle {
  int harmonics = 0;       // K, fewer than asked where the samples do not resolve K f
  double mean = 0;         // c_0
  double min = 0, max = 0; // of x_f over a period
  double residual_rms = 0; // sqrt(mean((x - x_f)^2)) over the samples
  double time_of_max = 0;  // the first time at or after the window's start where x_f = max [s]
  double frequency = 0;    // f [Hz]
  double t_origin = 0;     // the window's first sample time, the phases' origin [s]
  std::vector<double> coefficients; // c_0, a_1, b_1, ..., a_K, b_K
  // x_f(t).
  double at(double t) const;
};

// From the samples (t_k, x_k) and the shedding frequency f [Hz], K harmonics at most.
// Throws std::invalid_argument for mismatched lengths, f not positive, or fewer than
// 2 (2K + 1) samples.
SheddingCycle shedding_cycle(const std::vector<double>& t, const std::vector<double>& x, double f,
                             int harmonics = 4);

} // namespace dsph
