// When an output falls due: at the first step on or after each multiple of its
// interval, once even if a step spans several multiples, and once more at the end.
#pragma once

namespace dsph::app {

class Interval {
public:
  // every <= 0: never due before the end. dt: the step, to absorb round-off in t.
  // first: the first multiple of `every` that is due (0: due at the start already).
  Interval(double every, double dt, long first = 0)
      : every_(every), slack_(1e-9 * dt), next_(first) {}

  bool due(double t) const { return every_ > 0.0 && t != last_ && t >= next_ * every_ - slack_; }
  // At the end of a run: due unless the output was written at t already.
  bool due_at_end(double t) const { return t != last_; }
  void done(double t) {
    last_ = t;
    if (every_ > 0.0)
      while (next_ * every_ <= t + slack_)
        ++next_;
  }

  // The count of multiples passed and the time of the last output, kept in checkpoints.
  long next() const { return next_; }
  double last() const { return last_; }
  void resume(long next, double last) {
    next_ = next;
    last_ = last;
  }

private:
  double every_;
  double slack_;
  long next_;
  double last_ = -1.0;
};

} // namespace dsph::app
