// The surface pressure reading (src/surface_stress.hpp) on a field given exactly at
// lattice points round a circle: what is left is the reading's own error, not the flow's.
#include "surface_stress.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace dsph;

// A circle of R = 10 dx in fluid whose pressure p = 3 + 2x - y is linear, its normal
// gradient at each station given as eq. (3) would give it: read to round-off (measured
// 5e-15). Without the normal gradient (dp_dn = 0) it is off by up to h |grad p| = 0.22.
TEST_CASE("Surface pressure round a circle: a linear field to round-off") {
  const double R = 0.5, dx = R / 10, h = 2 * dx;
  const auto pressure = [](const Vec& r) { return 3.0 + 2.0 * r[0] - r[1]; };
  std::vector<double> x, y, p, zero, V;
  const int n = static_cast<int>(std::lround(8 * R / dx));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec r(-4 * R + (i + 0.5) * dx, -4 * R + (j + 0.5) * dx);
      if (r.norm() <= R)
        continue;
      x.push_back(r[0]);
      y.push_back(r[1]);
      p.push_back(pressure(r));
      zero.push_back(0.0);
      V.push_back(dx * dx);
    }
  NeighbourGrid grid(Domain{{-4 * R, -4 * R}, {4 * R, 4 * R}, {false, false}}, 2 * h);
  grid.build({x.data(), y.data()}, x.size());
  const MlsFields fields{{x.data(), y.data()}, {zero.data(), zero.data()}, p.data(), V.data()};
  const WendlandC2 kernel(h);
  double worst = 0.0;
  for (int k = 0; k < 64; ++k) {
    const double theta = 2 * M_PI * (k + 0.3) / 64;
    SurfaceStation st;
    st.normal = Vec(std::cos(theta), std::sin(theta));
    st.x = R * st.normal;
    st.dp_dn = Vec(2.0, -1.0).dot(st.normal);
    worst = std::max(worst, std::abs(surface_pressure(st, kernel, grid, fields) - pressure(st.x)));
  }
  WARN("round a circle, R = 10 dx: the linear pressure read within " << worst);
  CHECK(worst < 1e-10);
}

// The sums round an outline: a uniform pressure exerts no force on a closed outline, a
// uniform shear along t none either, and p - p_ref = 1 on one half of a circle pushes it
// with 2R towards the other half.
TEST_CASE("Surface force of a circle's distributions") {
  const double R = 0.5;
  std::vector<Vec> node, normal;
  for (int k = 0; k < 400; ++k) {
    const double theta = 2 * M_PI * k / 400;
    normal.emplace_back(std::cos(theta), std::sin(theta));
    node.push_back(R * normal.back());
  }
  const std::vector<double> lengths = node_lengths(node);
  double perimeter = 0.0;
  for (double l : lengths)
    perimeter += l;
  CHECK(perimeter == Approx(2 * M_PI * R).epsilon(1e-4));
  std::vector<SurfaceStress> uniform(node.size(), SurfaceStress{5.0, 0.3});
  const SurfaceForce none = surface_force(normal, lengths, uniform, 2.0);
  CHECK(none.pressure.norm() < 1e-12);
  CHECK(none.viscous.norm() < 1e-12);
  std::vector<SurfaceStress> front(node.size(), SurfaceStress{2.0, 0.0});
  for (std::size_t k = 0; k < node.size(); ++k)
    if (normal[k][0] > 1e-9)
      front[k].pressure = 3.0;
  const SurfaceForce push = surface_force(normal, lengths, front, 2.0);
  CHECK(push.pressure[0] == Approx(-2 * R).epsilon(1e-3));
  CHECK(std::abs(push.pressure[1]) < 1e-12);
}
