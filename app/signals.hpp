// SIGINT and SIGTERM during a run: noted by a handler, acted on by the run loop between
// steps (it writes a checkpoint and exits with 128 + the signal's number).
#pragma once

namespace dsph::app {

// Installs the handlers for the lifetime of the guard and restores the previous ones
// after it. While one is installed, a second signal of either kind ends the process at
// once with the default action.
class InterruptGuard {
public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // The signal received since the guard was made (SIGINT or SIGTERM), or 0.
  static int received();
};

} // namespace dsph::app
