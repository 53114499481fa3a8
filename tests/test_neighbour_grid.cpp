// The neighbour grid against a brute-force N^2 search, open and periodic.
#include "neighbours/neighbour_grid.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

using namespace dsph;

namespace {

using Pairs = std::set<std::pair<int, int>>;

Pairs brute_force(const Domain& d, const PerAxis<std::vector<double>>& r, double support) {
  Pairs pairs;
  const std::size_t n = r[0].size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j)
        continue;
      const double dx = d.displacement(0, r[0][i], r[0][j]);
      const double dy = d.displacement(1, r[1][i], r[1][j]);
      const double r2 = dx * dx + dy * dy;
      if (r2 < support * support && r2 > 0.0)
        pairs.emplace(int(i), int(j));
    }
  return pairs;
}

Pairs from_grid(const Domain& d, const PerAxis<std::vector<double>>& r, double support,
                double pad) {
  NeighbourGrid grid(d, support, pad);
  const PerAxis<const double*> p{r[0].data(), r[1].data()};
  grid.build(p, r[0].size());
  Pairs pairs;
  for (std::size_t i = 0; i < r[0].size(); ++i)
    grid.for_each_neighbour(Vec(r[0][i], r[1][i]), p,
                            [&](std::int32_t j, const Vec& d_ij, double r2) {
                              CHECK(r2 == Approx(d_ij.squaredNorm()));
                              const bool inserted = pairs.emplace(int(i), int(j)).second;
                              CHECK(inserted); // each neighbour exactly once
                            });
  return pairs;
}

PerAxis<std::vector<double>> random_points(const Domain& d, int n, unsigned seed, double margin) {
  std::mt19937 rng(seed);
  PerAxis<std::vector<double>> r;
  for (int a = 0; a < dim; ++a) {
    std::uniform_real_distribution<double> u(d.lo[a] - margin, d.hi[a] + margin);
    for (int k = 0; k < n; ++k)
      r[a].push_back(u(rng));
  }
  return r;
}

} // namespace

TEST_CASE("Neighbour grid equals brute force on random points") {
  for (const bool periodic : {false, true}) {
    Domain d{{0.0, -1.0}, {2.3, 0.7}, {periodic, periodic}};
    const double support = 0.31;
    const auto r = random_points(d, 1500, 7 + periodic, periodic ? 0.0 : 0.4);
    const Pairs expected = brute_force(d, r, support);
    CHECK(expected.size() > 1000);
    CHECK(from_grid(d, r, support, 0.4) == expected);
  }
}

TEST_CASE("Neighbour grid equals brute force on a lattice, periodic in x only") {
  Domain d{{0.0, 0.0}, {1.0, 0.6}, {true, false}};
  const double dx = 0.025, support = 4 * dx;
  PerAxis<std::vector<double>> r;
  for (double y = -0.5 * dx; y < 0.6 + 3 * dx; y += dx)
    for (int ix = 0; ix < 40; ++ix) {
      r[0].push_back((ix + 0.5) * dx);
      r[1].push_back(y);
    }
  const Pairs expected = brute_force(d, r, support);
  CHECK(from_grid(d, r, support, 4 * dx) == expected);
}

TEST_CASE("A periodic axis shorter than three supports is refused") {
  Domain d{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  CHECK_THROWS_WITH(NeighbourGrid(d, 0.34), Catch::Contains("three kernel supports"));
}

TEST_CASE("Minimum-image displacement is exactly antisymmetric") {
  Domain d{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const double a = u(rng), b = u(rng);
    CHECK(d.displacement(0, a, b) == -d.displacement(0, b, a));
  }
}

// A body carried out through a periodic side is drawn where its fluid is: the shift
// brings its reference point back into the box by whole periods, along periodic axes
// only.
TEST_CASE("Domain::image_shift brings a point into the box by whole periods") {
  const Domain d{{0.0, -1.0}, {20.0, 4.0}, {true, false}};
  const Vec shift = d.image_shift(Vec(31.5, 7.0));
  CHECK(shift[0] == Approx(-20.0));
  CHECK(shift[1] == 0.0);
  CHECK(d.image_shift(Vec(-0.5, 0.0))[0] == Approx(20.0));
  CHECK(d.image_shift(Vec(3.0, 0.0)).norm() == 0.0);
}
