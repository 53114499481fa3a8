// The Wendland C2 kernel in 2D with compact support 2h (paper section II).
// W(q) = alpha (1 - q/2)^4 (1 + 2q), q = r/h, alpha = 7 / (4 pi h^2).
#pragma once

#include <cmath>

namespace dsph {

class WendlandC2 {
public:
  explicit WendlandC2(double h)
      : h_(h), inv_h_(1.0 / h), alpha_(7.0 / (4.0 * M_PI * h * h)), support_(2.0 * h) {}

  double h() const { return h_; }
  double support() const { return support_; }

  double value(double r) const { return r * inv_h_ >= 2.0 ? 0.0 : value_within(r); }

  // dW/dr, which is <= 0 everywhere.
  double derivative(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0)
      return 0.0;
    const double a = 1.0 - 0.5 * q;
    return -5.0 * alpha_ * inv_h_ * q * a * a * a;
  }

  // F(r) = W'(r) / r, so that grad_i W_ij = F(r_ij) (r_i - r_j). Finite at r = 0.
  double gradient_factor(double r) const {
    return r * inv_h_ >= 2.0 ? 0.0 : gradient_factor_within(r);
  }

  // value and gradient_factor for distances within the support (q <= 2), without the
  // test: for a double or for Lanes of distances (lanes.hpp).
  template <class T> T value_within(T r) const {
    const T q = r * inv_h_;
    const T a = 1.0 - 0.5 * q;
    const T a2 = a * a;
    return alpha_ * a2 * a2 * (1.0 + 2.0 * q);
  }

  template <class T> T gradient_factor_within(T r) const {
    const T a = 1.0 - 0.5 * (r * inv_h_);
    return -5.0 * alpha_ * inv_h_ * inv_h_ * a * a * a;
  }

private:
  double h_;
  double inv_h_;
  double alpha_;
  double support_;
};

} // namespace dsph
