#include "signals.hpp"

#include <csignal>

namespace dsph::app {

namespace {

volatile std::sig_atomic_t signal_received = 0;
struct sigaction previous_int, previous_term;

void note_signal(int number) {
  signal_received = number;
  // The next one is not deferred: a user pressing Ctrl-C twice means it.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

} // namespace

InterruptGuard::InterruptGuard() {
  signal_received = 0;
  struct sigaction action = {};
  action.sa_handler = note_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

int InterruptGuard::received() {
  return signal_received;
}

} // namespace dsph::app
