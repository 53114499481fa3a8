// Progress of a long run on stderr: simulated time, steps per second and an ETA,
// refreshed about once a second.
#pragma once

#include <chrono>

namespace dsph::app {

class Progress {
public:
  // first_step: where the run starts (a restart), for the rate and the ETA. Without
  // `shown` (the ranks of a cut run but the first) it only keeps the time.
  Progress(long total_steps, double end_time, long first_step = 0, bool shown = true);
  void update(long step, double t);
  void finish(long step, double t);
  double elapsed_s() const;

private:
  long total_;
  long first_;
  double end_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  bool tty_;
  bool shown_;
  void print(long step, double t, bool final);
};

} // namespace dsph::app
