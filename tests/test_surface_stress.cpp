// The surface pressure reading (src/readings/surface_stress.hpp) on a field given exactly at
// lattice points round a circle: what is left is the reading's own error, not the flow's.
#include "readings/surface_stress.hpp"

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

// The outline's curvature from its nodes and normals: 1/R round a circle; an ellipse's
// ab / (a^2 sin^2 t + b^2 cos^2 t)^(3/2) at the parameter t of each node; the same with
// the nodes in the other sense; a square's turning, sum kappa ds, 2 pi at its corners.
TEST_CASE("Outline curvature: a circle, an ellipse in either sense, a square's corners") {
  const int n = 400;
  const double a = 0.5, b = 0.2;
  std::vector<Vec> node, normal;
  std::vector<double> expected;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n, s = std::sin(t), c = std::cos(t);
    node.emplace_back(a * c, b * s);
    normal.push_back(Vec(b * c, a * s).normalized());
    expected.push_back(a * b / std::pow(a * a * s * s + b * b * c * c, 1.5));
  }
  const std::vector<double> kappa = outline_curvature(node, normal);
  double worst = 0.0;
  for (int k = 0; k < n; ++k)
    worst = std::max(worst, std::abs(kappa[k] / expected[k] - 1.0));
  WARN("ellipse 0.5 x 0.2, 400 nodes: curvature within " << worst << " (relative)");
  CHECK(worst < 2e-3);
  std::vector<Vec> reversed_node(node.rbegin(), node.rend()),
      reversed_normal(normal.rbegin(), normal.rend());
  const std::vector<double> reversed = outline_curvature(reversed_node, reversed_normal);
  for (int k = 0; k < n; ++k)
    CHECK(reversed[n - 1 - k] == Approx(kappa[k]).epsilon(1e-12));

  std::vector<Vec> circle_node, circle_normal;
  for (int k = 0; k < 64; ++k) {
    circle_normal.emplace_back(std::cos(2 * M_PI * k / 64), std::sin(2 * M_PI * k / 64));
    circle_node.push_back(0.5 * circle_normal.back());
  }
  for (double k : outline_curvature(circle_node, circle_normal))
    CHECK(k == Approx(2.0).epsilon(2e-3));

  // A unit square, 10 nodes a side, its corner nodes' normals along the diagonals.
  std::vector<Vec> square_node, square_normal;
  const Vec corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
            face[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 10; ++k) {
      square_node.push_back(corner[side] + 0.1 * k * (corner[(side + 1) % 4] - corner[side]));
      square_normal.push_back(k == 0 ? (face[side] + face[(side + 3) % 4]).normalized()
                                     : face[side]);
    }
  const std::vector<double> square = outline_curvature(square_node, square_normal);
  const std::vector<double> lengths = node_lengths(square_node);
  double turning = 0.0;
  for (std::size_t k = 0; k < square.size(); ++k) {
    turning += square[k] * lengths[k];
    if (k % 10 > 1 && k % 10 < 9)
      CHECK(square[k] == 0.0); // flat faces, away from the corners
  }
  CHECK(turning == Approx(2 * M_PI).epsilon(1e-12));
}

// I(a) = int_0^1 s^2 a / (1 + a s) ds against the midpoint rule, either side of the
// switch from the series to the closed form, convex and concave.
TEST_CASE("The turning integral against quadrature") {
  for (double a : {-0.4, -0.05, -0.009, 1e-4, 0.0099, 0.0101, 0.2, 1.0, 5.0}) {
    double sum = 0.0;
    const int m = 20000;
    for (int k = 0; k < m; ++k) {
      const double s = (k + 0.5) / m;
      sum += s * s * a / (1 + a * s) / m;
    }
    CHECK(turning_integral(a) == Approx(sum).epsilon(1e-7));
  }
  CHECK(turning_integral(-3.0) == turning_integral(-0.5)); // a concave radius below 2h
}

// Swirl round a circle spinning at Omega (0: at rest): u = Omega r + A (r - R) along the
// circle's tangent, so that w = A (r - R) relative to the body, zero at the wall and
// rising linearly into the fluid, as the turning terms assume; the pressure of the radial
// balance dp/dr = rho0 u^2 / r (exact for any swirl u(r)), p(R) = 1 at the wall. What the
// turning terms take off the pressure read a kernel length out is the field's own rise
// p(R + h) - p(R) less the rigid rotation's rho0 Omega^2 ((R + h)^2 - R^2) / 2, i.e.
// rho0 (A h)^2 I(h / R) + rho0 Omega A h^2. Returns the largest relative error of that
// over 64 stations, and the largest error of the wall pressure read with and without
// the turning terms.
struct SwirlReading {
  double term_error = 0.0, with = 0.0, without = 0.0;
};
SwirlReading read_swirl(double Omega) {
  const double R = 0.5, dx = R / 20, h = 2 * dx, A = 4.0, rho0 = 1.0;
  const auto pressure = [&](double r) {
    const double n = r - R;
    return 1.0 + rho0 * (0.5 * Omega * Omega * (r * r - R * R) + Omega * A * n * n +
                         A * A * (0.5 * (r * r - R * R) - 2 * R * n + R * R * std::log(r / R)));
  };
  std::vector<double> x, y, p, ux, uy, V;
  const int n = static_cast<int>(std::lround(4 * R / dx));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec r(-2 * R + (i + 0.5) * dx, -2 * R + (j + 0.5) * dx);
      const double radius = r.norm();
      if (radius <= R)
        continue;
      x.push_back(r[0]);
      y.push_back(r[1]);
      p.push_back(pressure(radius));
      const double u = Omega * radius + A * (radius - R);
      ux.push_back(-u * r[1] / radius);
      uy.push_back(u * r[0] / radius);
      V.push_back(dx * dx);
    }
  NeighbourGrid grid(Domain{{-2 * R, -2 * R}, {2 * R, 2 * R}, {false, false}}, 2 * h);
  grid.build({x.data(), y.data()}, x.size());
  const MlsFields fields{{x.data(), y.data()}, {ux.data(), uy.data()}, p.data(), V.data()};
  const WendlandC2 kernel(h);
  const double rigid = 0.5 * rho0 * Omega * Omega * ((R + h) * (R + h) - R * R);
  const double rise = pressure(R + h) - pressure(R) - rigid;
  SwirlReading out;
  for (int k = 0; k < 64; ++k) {
    const double theta = 2 * M_PI * (k + 0.3) / 64;
    SurfaceStation st;
    st.normal = Vec(std::cos(theta), std::sin(theta));
    st.x = R * st.normal;
    st.dp_dn = rho0 * Omega * Omega * R; // eq. (3): -rho0 a_B . n, a_B = -Omega^2 x
    st.rho0 = rho0;
    st.curvature = 1.0 / R;
    st.omega = Omega;
    st.u_body = Omega * (R + h) * Vec(-st.normal[1], st.normal[0]);
    const double read = surface_pressure(st, kernel, grid, fields);
    st.rho0 = 0.0;
    const double plain = surface_pressure(st, kernel, grid, fields);
    out.term_error = std::max(out.term_error, std::abs((plain - read) / rise - 1.0));
    out.with = std::max(out.with, std::abs(read - 1.0));
    out.without = std::max(out.without, std::abs(plain - 1.0));
  }
  WARN("swirl round a circle, R = 20 dx, Omega = "
       << Omega << ": the turning terms within " << 100 * out.term_error << " % of the rise "
       << rise << "; the wall pressure read within " << out.with << " with them, " << out.without
       << " without");
  return out;
}

// At rest: within 5 % (measured 2.4 %: the first-order MLS reads w_h about 1.2 % high on
// these curved streamlines; with the small-curvature form a / 3 in place of I(a), 10 % at
// a = h / R = 0.1), and the wall pressure read closer with them than without (what is
// left is the MLS's error on this curved p). Spinning at Omega = 2 rad/s (the Coriolis
// part rho0 Omega A h^2 = 0.020, sixteen times the centripetal one): within 5 %
// (measured 1.3 %); with the Coriolis sign flipped, 189 % off.
TEST_CASE("Surface pressure round a circle in swirl: the centripetal and Coriolis rise taken out") {
  const SwirlReading rest = read_swirl(0.0);
  CHECK(rest.term_error < 0.05);
  CHECK(rest.with < 0.5 * rest.without);
  CHECK(read_swirl(2.0).term_error < 0.05);
}
