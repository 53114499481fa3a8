// Kernel tests: normalisation, zero gradient sum and the first moment on a lattice.
#include "fluid/kernel.hpp"

#include "base/dimension.hpp"

#include <catch2/catch.hpp>

using namespace dsph;

namespace {

// Sums f(r_ij) over a Cartesian lattice of spacing dx around a point at offset `shift`.
template <class F> void lattice_sum(double dx, double support, const Vec& shift, F&& f) {
  const int m = static_cast<int>(support / dx) + 2;
  for (int iy = -m; iy <= m; ++iy)
    for (int ix = -m; ix <= m; ++ix) {
      const Vec r_ij = shift - Vec(ix * dx, iy * dx);
      if (r_ij.norm() < support)
        f(r_ij);
    }
}

} // namespace

TEST_CASE("Wendland C2 integrates to one over its support") {
  const WendlandC2 W(0.7);
  // Radial integral 2 pi int_0^{2h} W(r) r dr by the midpoint rule.
  const int steps = 200000;
  const double dr = W.support() / steps;
  double integral = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double r = (k + 0.5) * dr;
    integral += 2.0 * M_PI * W.value(r) * r * dr;
  }
  CHECK(integral == Approx(1.0).epsilon(1e-9));
  CHECK(W.value(W.support()) == 0.0);
  CHECK(W.derivative(W.support() * 1.0001) == 0.0);
}

TEST_CASE("Wendland C2 derivative matches the finite difference of its value") {
  const WendlandC2 W(1.3);
  for (double r = 0.05; r < W.support(); r += 0.1) {
    const double e = 1e-6;
    const double fd = (W.value(r + e) - W.value(r - e)) / (2 * e);
    CHECK(W.derivative(r) == Approx(fd).epsilon(1e-7));
    CHECK(W.gradient_factor(r) * r == Approx(W.derivative(r)).epsilon(1e-14));
  }
}

TEST_CASE("Lattice sums at h/dx = 2: partition of unity, zero gradient, first moment -I") {
  const double dx = 0.1;
  const WendlandC2 W(2.0 * dx);
  const double V = dx * dx;
  for (const bool centred : {true, false}) {
    const Vec shift = centred ? Vec(0.0, 0.0) : Vec(0.37 * dx, -0.21 * dx);
    double sum = 0.0;
    double gradient_scale = 0.0;
    Vec grad = Vec::Zero();
    Mat moment = Mat::Zero();
    int neighbours = 0;
    lattice_sum(dx, W.support(), shift, [&](const Vec& r_ij) {
      const double r = r_ij.norm();
      sum += W.value(r) * V;
      const Vec gradW = W.gradient_factor(r) * r_ij;
      grad += gradW * V;
      gradient_scale += gradW.norm() * V;
      moment += r_ij * gradW.transpose() * V;
      ++neighbours;
    });
    CHECK(sum == Approx(1.0).epsilon(2e-3));
    // On the lattice point the sum vanishes by symmetry; off it, it is the
    // quadrature error of a smooth kernel sampled at h/dx = 2.
    CHECK(grad.norm() < (centred ? 1e-14 : 5e-3) * gradient_scale);
    CHECK((moment + Mat::Identity()).norm() < 2e-3);
    // pi (2h)^2 / dx^2 = 50.3 points expected in the support.
    CHECK(neighbours >= 44);
    CHECK(neighbours <= 54);
    INFO("gradient sum " << grad.norm() << " of scale " << gradient_scale);
  }
}
