// The delta-SPH right-hand side of one stage (density gradient, then eq. 1-2 with the
// ledger's powers) cut among the ranks, against one process: a Taylor-Green box with
// its particles and densities disturbed, every particle's du/dt and drho/dt and every
// power bitwise the same. The halo goes out twice, as a distributed stage will send it:
// the state before the passes, the density gradient of the halo's particles between
// them.
#include "decomposition/halo_plan.hpp"
#include "decomposition/mpi_session.hpp"
#include "decomposition/order_keys.hpp"
#include "decomposition/row_exchange.hpp"
#include "decomposition/tile_reduction.hpp"
#include "fluid/density_gradient.hpp"
#include "fluid/fluid_rhs.hpp"
#include "fluid/initial_conditions.hpp"
#include "stepper/simulation.hpp"
#include "tests/periodic_box.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace dsph;
using namespace dsph::decomposition;

namespace {

// The fluid of one process or of one rank, with each particle's id and order key.
struct Fluid {
  std::vector<long> id;
  std::vector<std::uint64_t> key;
  PerAxis<std::vector<double>> r, u;
  std::vector<double> rho, mass;

  std::size_t size() const { return id.size(); }
  static constexpr std::size_t row_width = 8;
  void add_row(std::vector<double>& rows, std::size_t i) const {
    rows.insert(rows.end(), {static_cast<double>(id[i]), static_cast<double>(key[i]), r[0][i],
                             r[1][i], u[0][i], u[1][i], rho[i], mass[i]});
  }
  void add(const double* row) {
    id.push_back(static_cast<long>(row[0]));
    key.push_back(static_cast<std::uint64_t>(row[1]));
    for (int a = 0; a < dim; ++a) {
      r[a].push_back(row[2 + a]);
      u[a].push_back(row[4 + a]);
    }
    rho.push_back(row[6]);
    mass.push_back(row[7]);
  }
  Fluid permuted(const std::vector<std::int32_t>& order) const {
    Fluid f;
    std::vector<double> row;
    for (std::int32_t i : order) {
      row.clear();
      add_row(row, static_cast<std::size_t>(i));
      f.add(row.data());
    }
    return f;
  }
};

// The results of the stage, by particle id.
struct Stage {
  std::vector<double> du, dv, drho;
  StagePowers powers;
};

// The passes over `fluid` (sorted by key), computing the points whose home tile is
// >= 0; `between` is called after the density gradient, to bring the halo's. Returns the
// dydt of every point and the home tiles' partials.
struct Passes {
  StateLayout layout;
  std::vector<double> state, dydt, partials;
  FluidFields fields;
};
template <class Between>
Passes run_passes(const Case& c, const SchemeParameters& scheme, const Fluid& fluid,
                  const std::vector<std::int32_t>& home, const std::vector<int>* tiles,
                  NeighbourGrid& grid, Between&& between) {
  Passes p;
  const std::size_t n = fluid.size();
  p.layout = StateLayout(n);
  p.state.assign(p.layout.size(), 0.0);
  p.dydt.assign(p.layout.size(), 0.0);
  const StateView<double> y(p.layout, p.state.data());
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < dim; ++a) {
      y.r[a][i] = fluid.r[a][i];
      y.u[a][i] = fluid.u[a][i];
    }
    y.rho[i] = fluid.rho[i];
  }
  p.fields.resize(n);
  p.fields.update_position(c.domain, {y.r[0], y.r[1]}, n);
  grid.build({p.fields.position[0].data(), p.fields.position[1].data()}, n);
  p.fields.update_pressure_and_volume(scheme, y.rho, fluid.mass.data(), n);
  const GhostParticles no_ghosts;
  const OtherPoints no_ghost_points;
  compute_density_gradient(scheme, grid, y.rho, p.fields, no_ghost_points, no_ghosts);
  between(p.fields);
  p.partials = fluid_rhs_partials(scheme, grid, StateView<const double>(p.layout, p.state.data()),
                                  fluid.mass.data(), p.fields, no_ghost_points, no_ghosts, 0,
                                  StateView<double>(p.layout, p.dydt.data()), nullptr,
                                  HomeTiles{home.data(), tiles});
  return p;
}

std::vector<std::int32_t> home_tiles(const NeighbourGrid& grid, const Fluid& f) {
  std::vector<std::int32_t> home;
  for (std::size_t i = 0; i < f.size(); ++i)
    home.push_back(grid.tile_of(grid.cell_of(Vec(f.r[0][i], f.r[1][i]))));
  return home;
}

void keep(Stage& stage, const Passes& p, const Fluid& f, const std::vector<std::int32_t>& home) {
  const StateView<const double> d(p.layout, p.dydt.data());
  for (std::size_t i = 0; i < f.size(); ++i)
    if (home[i] >= 0) {
      stage.du[f.id[i]] = d.u[0][i];
      stage.dv[f.id[i]] = d.u[1][i];
      stage.drho[f.id[i]] = d.rho[i];
    }
}

} // namespace

TEST_CASE("The right-hand side of a stage cut among the ranks is bitwise one process's") {
  const Case c = test::taylor_green_box(64, 2.0);
  const SchemeParameters scheme = make_scheme(c);
  const double pad = 2.0 * c.h();
  // The Taylor-Green lattice, each particle moved by up to a fifth of dx and its
  // density off by up to 0.2 %, so that pressure, the delta-term and every power work.
  const FluidParticles lattice = fill_tank(c);
  Fluid all;
  for (std::size_t i = 0; i < lattice.size(); ++i) {
    std::mt19937 rng(static_cast<unsigned>(7 + i));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double row[8] = {static_cast<double>(i),
                           static_cast<double>(i),
                           c.domain.wrap(0, lattice.r[0][i] + 0.2 * c.resolution.dx * u(rng)),
                           c.domain.wrap(1, lattice.r[1][i] + 0.2 * c.resolution.dx * u(rng)),
                           lattice.u[0][i],
                           lattice.u[1][i],
                           lattice.rho[i] * (1.0 + 2e-3 * u(rng)),
                           lattice.mass[i]};
    all.add(row);
  }
  const std::size_t n = all.size();

  // One process: sorted by cell, the passes over every particle.
  NeighbourGrid grid(c.domain, scheme.kernel.support(), pad);
  grid.build({all.r[0].data(), all.r[1].data()}, n);
  all = all.permuted(grid.sorted());
  grid.build({all.r[0].data(), all.r[1].data()}, n);
  const std::vector<std::int32_t> home = home_tiles(grid, all);
  Stage one{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), {}};
  {
    Passes p = run_passes(c, scheme, all, home, nullptr, grid, [](FluidFields&) {});
    keep(one, p, all, home);
    one.powers = stage_powers(sum_in_order(p.partials, fluid_rhs_slots(0)), 0,
                              StateView<double>(p.layout, p.dydt.data()));
  }

  // The ranks: each its own tiles' particles, with their keys from its own sort.
  const int rank = world_rank();
  std::vector<double> cost(static_cast<std::size_t>(grid.tile_count()), 0.0);
  for (std::int32_t t : home)
    cost[t] += 1.0;
  const TilePartition partition(grid.tiles_per_axis(), cost, world_size());
  const HaloPlan plan(grid, partition, NeighbourGrid::block_radius + 1);
  Fluid own;
  std::vector<double> row;
  for (std::size_t i = 0; i < n; ++i)
    if (partition.owner(home[i]) == rank) {
      row.clear();
      all.add_row(row, i);
      own.add(row.data());
    }
  grid.build({own.r[0].data(), own.r[1].data()}, own.size());
  own.key = order_keys(grid);
  own = own.permuted(grid.sorted());
  // The halo: each own particle to the ranks whose box reaches its cell.
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
  std::vector<std::vector<std::int32_t>> sent(outgoing.size());
  for (std::size_t i = 0; i < own.size(); ++i) {
    const auto [first, last] = plan.receivers(grid.cell_of(Vec(own.r[0][i], own.r[1][i])));
    for (const int* r = first; r != last; ++r) {
      own.add_row(outgoing[*r], i);
      sent[*r].push_back(static_cast<std::int32_t>(i));
    }
  }
  const std::vector<double> halo_rows = exchange_rows(outgoing, Fluid::row_width);
  Fluid local = own;
  std::vector<std::int32_t> local_home(own.size());
  for (std::size_t i = 0; i < own.size(); ++i)
    local_home[i] = grid.tile_of(grid.cell_of(Vec(own.r[0][i], own.r[1][i])));
  for (std::size_t k = 0; k < halo_rows.size(); k += Fluid::row_width) {
    local.add(halo_rows.data() + k);
    local_home.push_back(-1);
  }
  const std::vector<std::int32_t> order = key_order(local.key);
  local = local.permuted(order);
  std::vector<std::int32_t> ordered_home, place(order.size()); // place: old index -> new
  for (std::size_t k = 0; k < order.size(); ++k) {
    ordered_home.push_back(local_home[order[k]]);
    place[order[k]] = static_cast<std::int32_t>(k);
  }
  const std::vector<int> tiles = partition.tiles_of(rank);
  Passes p = run_passes(c, scheme, local, ordered_home, &tiles, grid, [&](FluidFields& fields) {
    // The density gradient of the halo's particles from their owners, in the order of
    // the first exchange (the same rows to the same ranks).
    std::vector<std::vector<double>> gradients(outgoing.size());
    for (std::size_t r = 0; r < sent.size(); ++r)
      for (std::int32_t i : sent[r])
        for (int a = 0; a < dim; ++a)
          gradients[r].push_back(fields.density_gradient[a][place[i]]);
    const std::vector<double> received = exchange_rows(gradients, dim);
    for (std::size_t k = 0; k < received.size() / dim; ++k)
      for (int a = 0; a < dim; ++a)
        fields.density_gradient[a][place[own.size() + k]] = received[dim * k + a];
  });
  Stage mine{
      std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), {}};
  keep(mine, p, local, ordered_home);
  mine.powers =
      stage_powers(sum_over_tiles(tiles, p.partials, fluid_rhs_slots(0), grid.tile_count()), 0,
                   StateView<double>(p.layout, p.dydt.data()));

  long computed = 0, differ = 0;
  for (std::size_t i = 0; i < local.size(); ++i) {
    if (ordered_home[i] < 0)
      continue;
    ++computed;
    const long id = local.id[i];
    differ +=
        mine.du[id] != one.du[id] || mine.dv[id] != one.dv[id] || mine.drho[id] != one.drho[id];
  }
  CHECK(sum_over_ranks(computed) == static_cast<long>(n));
  CHECK(sum_over_ranks(differ) == 0);
  CHECK(mine.powers.dEM_dt == one.powers.dEM_dt);
  CHECK(mine.powers.dEC_dt == one.powers.dEC_dt);
  CHECK(mine.powers.P_V == one.powers.P_V);
  CHECK(mine.powers.P_delta == one.powers.P_delta);
  CHECK(one.powers.P_delta != 0.0); // the disturbed densities put the delta-term to work
}
