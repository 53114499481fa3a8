// The four stages of classical Runge-Kutta, with the stage states formed from the
// step's initial state and the weighted sum accumulated in a fixed order.
#include "runge_kutta.hpp"

#include "neighbours/parallel.hpp"

namespace dsph {

void RungeKutta4::step(double t, double dt, std::vector<double>& y, const Rhs& rhs) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(y.size());
  stage_state_.resize(y.size());
  derivative_.resize(y.size());
  accumulated_ = y;
  for (int s = 0; s < 4; ++s) {
    const std::vector<double>& ys = s == 0 ? y : stage_state_;
    rhs(t + stage_offset[s] * dt, ys, derivative_, s);
    const double w = stage_weight[s] * dt;
    const double next_offset = s < 3 ? stage_offset[s + 1] * dt : 0.0;
    const bool last = s == 3;
    double* acc = accumulated_.data();
    double* st = stage_state_.data();
    const double* k = derivative_.data();
    const double* y0 = y.data();
    parallel_for(n, [=](std::ptrdiff_t i) {
      acc[i] += w * k[i];
      if (!last)
        st[i] = y0[i] + next_offset * k[i];
    });
  }
  y.swap(accumulated_);
}

} // namespace dsph
