// The particle loop: its cell blocks against the grid's cells, its neighbour lists
// against a brute-force search, and the lists a pass keeps against a fresh search.
#include "neighbours/neighbour_loop.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <map>
#include <random>
#include <tuple>
#include <vector>

using namespace dsph;

namespace {

struct Points {
  PerAxis<std::vector<double>> r, normal;
  std::vector<double> plane;
  PerAxis<const double*> view() const { return {r[0].data(), r[1].data()}; }
};

Points random_points(const Domain& d, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), plane(-0.3, 0.1);
  Points p;
  for (int a = 0; a < dim; ++a) {
    std::uniform_real_distribution<double> u(d.lo[a], d.hi[a]);
    for (int k = 0; k < n; ++k)
      p.r[a].push_back(u(rng));
  }
  for (int k = 0; k < n; ++k) {
    const double t = angle(rng);
    p.normal[0].push_back(std::cos(t));
    p.normal[1].push_back(std::sin(t));
    p.plane.push_back(plane(rng));
  }
  return p;
}

// One neighbour as the loop hands it to a pass: (i, j, ghost?) -> exact r_ij and r2.
using Seen = std::map<std::tuple<int, int, bool>, std::tuple<double, double, double>>;

Seen run_pass(const NeighbourGrid& grid, const Points& fluid, const OtherPoints& ghosts,
              NeighbourLists* lists, NeighbourLists::Use use) {
  std::vector<Seen> per_particle(fluid.r[0].size());
  for_each_particle(
      grid, fluid.view(), ghosts, lists, use, 0,
      [&](std::int32_t i, const NeighbourList& f, const NeighbourList& g, double*) {
        for (const auto* list : {&f, &g})
          for (std::size_t k = 0; k < list->size; ++k) {
            const std::int32_t s = list->slot[k];
            per_particle[i][{i, list->j[s], list == &g}] = {list->dx[s], list->dy[s], list->r2[s]};
          }
      });
  Seen all;
  for (const Seen& s : per_particle)
    all.insert(s.begin(), s.end());
  return all;
}

// The neighbours by definition: every pair within the support, ghosts on their side.
Seen brute_force(const Domain& d, double support, const Points& fluid, const Points& ghost) {
  Seen seen;
  for (std::size_t i = 0; i < fluid.r[0].size(); ++i)
    for (const bool is_ghost : {false, true}) {
      const Points& other = is_ghost ? ghost : fluid;
      for (std::size_t j = 0; j < other.r[0].size(); ++j) {
        const double ex = d.displacement(0, fluid.r[0][i], other.r[0][j]);
        const double ey = d.displacement(1, fluid.r[1][i], other.r[1][j]);
        const double r2 = ex * ex + ey * ey;
        const bool side =
            !is_ghost || ex * other.normal[0][j] + ey * other.normal[1][j] > other.plane[j];
        if (r2 < support * support && r2 > 0.0 && side)
          seen[{int(i), int(j), is_ghost}] = {ex, ey, r2};
      }
    }
  return seen;
}

bool same_neighbours(const Seen& a, const Seen& b, bool bitwise) {
  if (a.size() != b.size())
    return false;
  for (auto ia = a.begin(), ib = b.begin(); ia != a.end(); ++ia, ++ib) {
    if (ia->first != ib->first)
      return false;
    const auto [ax, ay, a2] = ia->second;
    const auto [bx, by, b2] = ib->second;
    if (bitwise ? std::memcmp(&ia->second, &ib->second, sizeof(ia->second)) != 0
                : std::abs(ax - bx) + std::abs(ay - by) > 1e-12 || std::abs(a2 - b2) > 1e-12)
      return false;
  }
  return true;
}

} // namespace

TEST_CASE("A block's runs are its cells in the same order, across periodic sides") {
  for (const bool px : {false, true})
    for (const bool py : {false, true}) {
      const Domain d{{0.0, -1.0}, {2.3, 0.7}, {px, py}};
      NeighbourGrid grid(d, 0.31, 0.2);
      const Points p = random_points(d, 800, 5);
      grid.build(p.view(), 800);
      for (int c = 0; c < static_cast<int>(grid.cell_count()); ++c) {
        std::vector<std::tuple<std::int32_t, double, double>> by_cell, by_run;
        grid.for_each_block_cell(c, [&](int cell, double sx, double sy) {
          const auto [first, last] = grid.cell_range(cell);
          for (std::int32_t k = first; k < last; ++k)
            by_cell.emplace_back(k, sx, sy);
        });
        grid.for_each_block_run(c,
                                [&](std::int32_t first, std::int32_t last, double sx, double sy) {
                                  for (std::int32_t k = first; k < last; ++k)
                                    by_run.emplace_back(k, sx, sy);
                                });
        REQUIRE(by_run == by_cell);
      }
    }
}

TEST_CASE("Kept neighbour lists replay the search bit for bit, and go stale with the grid") {
  for (const bool periodic : {false, true}) {
    const Domain d{{0.0, -1.0}, {2.3, 0.7}, {periodic, periodic}};
    const double support = 0.31;
    // About 9 points a cell: blocks of ~225 slots, so masks of several words.
    Points fluid = random_points(d, 1500, 11 + periodic);
    const Points ghost = random_points(d, 300, 21 + periodic);
    NeighbourGrid grid(d, support), ghost_grid(d, support);
    grid.build(fluid.view(), 1500);
    ghost_grid.build(ghost.view(), 300);
    const OtherPoints ghosts{&ghost_grid,
                             ghost.view(),
                             {ghost.normal[0].data(), ghost.normal[1].data()},
                             ghost.plane.data()};

    const Seen expected = brute_force(d, support, fluid, ghost);
    CHECK(expected.size() > 30000);
    NeighbourLists lists;
    const Seen recorded = run_pass(grid, fluid, ghosts, &lists, NeighbourLists::Use::record);
    CHECK(same_neighbours(recorded, expected, false));
    CHECK(lists.recorded_over(grid, &ghost_grid));
    const Seen replayed = run_pass(grid, fluid, ghosts, &lists, NeighbourLists::Use::replay);
    CHECK(same_neighbours(replayed, recorded, true));

    // The replay reads the record, it does not search: with the points nudged and the
    // grid left as it is (outside the contract, to tell the two apart), it hands back
    // the recorded pairs, where a search finds another set.
    for (std::size_t k = 0; k < fluid.r[0].size(); ++k)
      fluid.r[0][k] += 0.01 * std::sin(static_cast<double>(k));
    auto pairs = [](const Seen& seen) {
      std::vector<std::tuple<int, int, bool>> keys;
      for (const auto& entry : seen)
        keys.push_back(entry.first);
      return keys;
    };
    CHECK(lists.recorded_over(grid, &ghost_grid));
    CHECK(pairs(run_pass(grid, fluid, ghosts, &lists, NeighbourLists::Use::replay)) ==
          pairs(recorded));
    CHECK(pairs(run_pass(grid, fluid, ghosts, nullptr, NeighbourLists::Use::search)) !=
          pairs(recorded));

    // Points moved and the grid rebuilt: the kept lists are stale, a replay searches.
    for (double& x : fluid.r[0])
      x = d.lo[0] + std::fmod(x - d.lo[0] + 0.05, d.length(0));
    grid.build(fluid.view(), 1500);
    CHECK_FALSE(lists.recorded_over(grid, &ghost_grid));
    const Seen moved = run_pass(grid, fluid, ghosts, &lists, NeighbourLists::Use::replay);
    CHECK(same_neighbours(moved, brute_force(d, support, fluid, ghost), false));
  }
}

TEST_CASE("A pass sums into each point's home tile and skips the points it does not compute") {
  const Domain d{{0.0, 0.0}, {2.0, 1.0}, {true, false}};
  const double support = 0.06;
  NeighbourGrid grid(d, support, 2 * support);
  const Points fluid = random_points(d, 3000, 21);
  grid.build(fluid.view(), 3000);
  // Home tiles as a rank holding tiles 3, 7 and 12 would see them: a point of another
  // rank (a halo's) is not computed; the others' homes need not be their cells' tiles.
  const std::vector<int> mine = {3, 7, 12};
  std::vector<std::int32_t> home(3000);
  for (std::size_t i = 0; i < home.size(); ++i)
    home[i] = i % 4 == 0 ? -1 : mine[i % 3];
  std::vector<double> expected(mine.size() * 2, 0.0);
  std::vector<int> computed(3000, 0);
  const std::vector<double> partials = tile_partials(
      grid, fluid.view(), OtherPoints{}, nullptr, NeighbourLists::Use::search, 2,
      HomeTiles{home.data(), &mine},
      [&](std::int32_t i, const NeighbourList& list, const NeighbourList&, double* partial) {
        ++computed[i];
        partial[0] += 1.0;
        partial[1] += static_cast<double>(list.size);
      });
  for (std::size_t i = 0; i < home.size(); ++i) {
    CHECK(computed[i] == (home[i] < 0 ? 0 : 1));
    if (home[i] < 0)
      continue;
    const std::size_t k =
        static_cast<std::size_t>(std::find(mine.begin(), mine.end(), home[i]) - mine.begin());
    expected[2 * k] += 1.0;
    std::size_t neighbours = 0;
    grid.for_each_neighbour(Vec(fluid.r[0][i], fluid.r[1][i]), fluid.view(),
                            [&](std::int32_t, const Vec&, double) { ++neighbours; });
    expected[2 * k + 1] += static_cast<double>(neighbours);
  }
  CHECK(partials == expected); // counts: exact in any order
  // A home tile not among those returned is a caller's error.
  const std::vector<int> fewer = {3, 7};
  CHECK_THROWS_AS(tile_partials(grid, fluid.view(), OtherPoints{}, nullptr,
                                NeighbourLists::Use::search, 2, HomeTiles{home.data(), &fewer},
                                [](std::int32_t, const NeighbourList&, const NeighbourList&,
                                   double* partial) { partial[0] += 1.0; }),
                  std::logic_error);
}
