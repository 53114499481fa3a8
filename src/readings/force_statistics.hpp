// What engineers read off a body's force history: the mean, the fluctuation and the
// extremes of its drag and lift coefficients over a window of time, and the frequency of
// its lift's shedding with the Strouhal number f L / U, told apart from the tank's
// acoustic modes (a closed tank rings at n c0 / 2L, which is no Strouhal number).
//
// The frequency is the peak of the power spectrum of Cl - mean(Cl) with a Hann window,
// evaluated as a direct Fourier sum at the sample times (so an uneven last sample does
// not matter) on a grid 1/8 of the resolution apart, refined by a parabola through the
// logarithm of the three powers around the peak. The resolution stated with it is that
// of the window, df = 1 / (t1 - t0): two frequencies closer than that are not told
// apart, and a single tone is found well within it.
#pragma once

#include "acoustic_modes.hpp"
#include "morison.hpp"
#include "shedding_cycle.hpp"

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dsph {

struct SeriesStatistics {
  double mean = 0;
  double rms = 0; // of the fluctuation about the mean, sqrt(mean((x - mean)^2))
  double min = 0, max = 0;
};

// A tone of a series: its frequency [Hz] and amplitude (of A sin(2 pi f t)).
struct Tone {
  double frequency = std::numeric_limits<double>::quiet_NaN();
  double amplitude = 0.0;
};

struct BodyForceStatistics {
  std::string body;
  SeriesStatistics Cd, Cd_p, Cd_v, Cl; // Cd = Cd_p + Cd_v, Cl = Cl_p + Cl_v
  // The strongest tone of Cl - mean(Cl), and the name of the tank's acoustic mode it lies
  // at (acoustic_modes.hpp; empty: none).
  Tone peak;
  std::string peak_mode;
  // The lift's shedding: the strongest tone away from the tank's acoustic modes, when the
  // lift sheds (its amplitude at least 0.02, a quarter of Cl's variance in it, less that of
  // an acoustic tone at the peak, three periods of it in the window, and f L / U
  // in [0.02, 1], where bodies shed: 0.2 for a cylinder, 0.3 in the Schäfer-Turek channel),
  // its frequency [Hz] and f L / U; NaN when it does not (a steady or an acoustic lift).
  double frequency = std::numeric_limits<double>::quiet_NaN();
  double strouhal = std::numeric_limits<double>::quiet_NaN();
  double shedding_amplitude = 0.0;
  // When it sheds: Cd's and Cl's parts periodic at that frequency (shedding_cycle.hpp),
  // whose extremes are what the benchmarks' c_D,max and c_L,max are.
  std::optional<SheddingCycle> Cd_cycle, Cl_cycle;
  // For a body on the harmonic law (oscillating in line): Morison's coefficients over the
  // window (morison.hpp); the caller fills it, knowing the motion and the body's area.
  std::optional<MorisonFit> morison;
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
// `modes`: the tank's acoustic modes (tank_acoustic_modes), whose peaks are named as such
// and not taken for shedding.
ForceStatistics force_statistics(const std::vector<std::string>& columns,
                                 const std::vector<std::vector<double>>& rows, double window_start,
                                 double window_end, double U, double L,
                                 const std::vector<AcousticMode>& modes = {});

// The dominant frequency [Hz] of the samples (t_k, x_k) as described above; NaN when they
// do not vary. Needs at least 4 samples with increasing times.
double dominant_frequency(const std::vector<double>& t, const std::vector<double>& x);
// The strongest tone of x - mean(x) outside the bands [f - w, f + w] of `excluded`
// (frequency, half width pairs); no frequency when x does not vary.
Tone strongest_tone(const std::vector<double>& t, const std::vector<double>& x,
                    const std::vector<std::pair<double, double>>& excluded = {});

} // namespace dsph
