// The state that Runge-Kutta advances, as one flat array of structure-of-arrays
// blocks: positions, velocities and densities of the fluid particles, then the
// time integrals of the ledger's powers (eq. 20), integrated with the same weights,
// then the positions of the passive Lagrangian trackers, advanced by the same stages.
#pragma once

#include "base/dimension.hpp"

#include <cstddef>
#include <vector>

namespace dsph {

// Time integrals carried in the state; their derivatives come from the stage powers.
enum class Integral : int { Q_V, Q_delta, W_bf, W_s, dW, W_shift, count };
inline constexpr int integral_count = static_cast<int>(Integral::count);

class StateLayout {
public:
  StateLayout() = default;
  explicit StateLayout(std::size_t fluid, std::size_t trackers = 0) : n_(fluid), m_(trackers) {}

  std::size_t fluid() const { return n_; }
  std::size_t trackers() const { return m_; }
  std::size_t size() const { return (2 * dim + 1) * n_ + integral_count + dim * m_; }
  std::size_t position(int a) const { return a * n_; }
  std::size_t velocity(int a) const { return (dim + a) * n_; }
  std::size_t density() const { return 2 * dim * n_; }
  std::size_t integral(Integral k) const { return (2 * dim + 1) * n_ + static_cast<int>(k); }
  std::size_t tracker(int a) const { return (2 * dim + 1) * n_ + integral_count + a * m_; }
  // Number of particle blocks (each n long) at the front of the state.
  static constexpr int particle_blocks = 2 * dim + 1;

private:
  std::size_t n_ = 0;
  std::size_t m_ = 0;
};

// Typed views into a flat state (or into its time derivative, which has the same
// layout: dr/dt = u, du/dt, drho/dt, dQ/dt, then the trackers' velocities).
template <class T> struct StateView {
  PerAxis<T*> r{};
  PerAxis<T*> u{};
  T* rho = nullptr;
  T* integral = nullptr;
  PerAxis<T*> tracker{};

  StateView() = default;
  StateView(const StateLayout& layout, T* data) {
    for (int a = 0; a < dim; ++a) {
      r[a] = data + layout.position(a);
      u[a] = data + layout.velocity(a);
    }
    rho = data + layout.density();
    integral = data + layout.integral(Integral::Q_V);
    for (int a = 0; a < dim; ++a)
      tracker[a] = data + layout.tracker(a);
  }
  T& operator[](Integral k) const { return integral[static_cast<int>(k)]; }
};

} // namespace dsph
