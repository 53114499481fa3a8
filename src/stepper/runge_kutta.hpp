// Classical fourth-order Runge-Kutta over a flat state. It only advances numbers:
// the right-hand side (fluid, ghosts, ledger powers) is a function given to it.
#pragma once

#include <functional>
#include <vector>

namespace dsph {

class RungeKutta4 {
public:
  // rhs(t, y, dydt, stage) fills dydt for the state y at time t; stage is 0..3.
  using Rhs = std::function<void(double, const std::vector<double>&, std::vector<double>&, int)>;

  // The stage times within a step are t, t + dt/2, t + dt/2, t + dt and their
  // weights 1/6, 1/3, 1/3, 1/6.
  static constexpr double stage_offset[4] = {0.0, 0.5, 0.5, 1.0};
  static constexpr double stage_weight[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};

  // Advances y from t to t + dt in place.
  void step(double t, double dt, std::vector<double>& y, const Rhs& rhs);
  // A buffer of n doubles that a step does not need between steps, lent out (for a
  // reordered copy of the state, or a derivative evaluated outside a step) so that
  // the state is not held a fifth time; the next step overwrites it.
  std::vector<double>& spare(std::size_t n) {
    derivative_.resize(n);
    return derivative_;
  }
  std::size_t memory_bytes() const {
    return (stage_state_.capacity() + derivative_.capacity() + accumulated_.capacity()) *
           sizeof(double);
  }

private:
  std::vector<double> stage_state_;
  std::vector<double> derivative_;
  std::vector<double> accumulated_;
};

} // namespace dsph
