// A stopwatch for the phases of a step: lap() gives the seconds since the last lap (or
// the start), total() since the start. Steady clock; a few tens of ns per reading.
#pragma once

#include <chrono>

namespace dsph {

class PhaseClock {
public:
  double lap() {
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }
  double total() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
};

} // namespace dsph
