// One status line, rewritten in place on a terminal and appended otherwise.
#include "progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace dsph::app {

Progress::Progress(long total_steps, double end_time, long first_step, bool shown)
    : total_(total_steps), first_(first_step), end_(end_time),
      start_(std::chrono::steady_clock::now()), last_(start_), tty_(::isatty(STDERR_FILENO)),
      shown_(shown) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(long step, double t) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 1.0 : 10.0))
    return;
  last_ = now;
  print(step, t, false);
}

void Progress::finish(long step, double t) {
  print(step, t, true);
}

void Progress::print(long step, double t, bool final) {
  if (!shown_)
    return;
  const double elapsed = elapsed_s();
  const double rate = elapsed > 0 ? (step - first_) / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - step) / rate : 0.0;
  const int m = static_cast<int>(eta) / 60, s = static_cast<int>(eta) % 60;
  std::fprintf(stderr, "%st = %.4g / %.4g s  step %ld/%ld  %.1f steps/s  %s %d:%02d%s",
               tty_ ? "\r" : "", t, end_, step, total_, rate, final ? "took" : "ETA",
               final ? static_cast<int>(elapsed) / 60 : m,
               final ? static_cast<int>(elapsed) % 60 : s, tty_ && !final ? "   " : "\n");
  std::fflush(stderr);
}

} // namespace dsph::app
