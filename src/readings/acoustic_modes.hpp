// The tank's acoustic modes: the frequencies at which sound standing along an axis of the
// tank rings, which a force history picks up beside (or instead of) vortex shedding.
//
// With the weakly compressible fluid's speed of sound c0 and the tank's length L along
// an axis: both ends reflecting (walls, or an inflow, which imposes the velocity) give
// n c0 / 2L; a reflecting end and an outflow that holds or copies the pressure
// (`pressure`, `zero_gradient`) give (2n - 1) c0 / 4L; a periodic axis n c0 / L; an axis
// with a characteristic outflow none (it lets the sound out).
#pragma once

#include "base/case.hpp"

#include <string>
#include <vector>

namespace dsph {

struct AcousticMode {
  double frequency = 0.0; // [Hz]
  int axis = 0;           // the sound stands along it
  std::string name;       // e.g. "n = 1 along y, c0 / 2L"
};

// Every mode below f_max [Hz] along the axis `axis` (-1: along either), lowest first.
// A lift across a stream rings at the modes across it: a mode along the stream, which
// the drag feels, is no peak of the lift's (the towed cylinder's first mode along its
// 22 D tank, 0.23 Hz, lies next to its shedding's 0.2 Hz).
std::vector<AcousticMode> tank_acoustic_modes(const Case& c, double f_max, int axis = -1);

} // namespace dsph
