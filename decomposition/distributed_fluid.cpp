// Migration, halo and sums of a run cut among ranks, over the row exchange.
#include "distributed_fluid.hpp"

#include "gathered_snapshot.hpp"
#include "ledger/ledger.hpp"
#include "mpi_session.hpp"
#include "order_keys.hpp"
#include "row_exchange.hpp"
#include "stepper/phase_clock.hpp"
#include "stepper/simulation.hpp"
#include "tile_reduction.hpp"

#include <algorithm>

namespace dsph::decomposition {

namespace {

// A particle between ranks: id, key, r, u, rho, m.
constexpr std::size_t row_width = 4 + 2 * dim;

std::vector<double> tile_costs(const NeighbourGrid& grid, const Domain& d,
                               const FluidParticles& p) {
  std::vector<double> cost(static_cast<std::size_t>(grid.tile_count()), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    cost[grid.tile_of(grid.cell_of(Vec(d.wrap(0, p.r[0][i]), d.wrap(1, p.r[1][i]))))] += 1.0;
  return cost;
}

// Adds the seconds of its scope to `total`.
class ScopeTimer {
public:
  explicit ScopeTimer(double& total) : total_(total) {}
  ~ScopeTimer() { total_ += clock_.total(); }
  ScopeTimer(const ScopeTimer&) = delete;
  ScopeTimer& operator=(const ScopeTimer&) = delete;

private:
  double& total_;
  PhaseClock clock_;
};

// Particle i of y as a row (row_width values) at the end of rows.
void append_row(std::vector<double>& rows, long id, std::uint64_t key,
                const StateView<const double>& y, const double* mass, std::size_t i) {
  rows.insert(rows.end(), {static_cast<double>(id), static_cast<double>(key), y.r[0][i], y.r[1][i],
                           y.u[0][i], y.u[1][i], y.rho[i], mass[i]});
}

// A row's particle into place k of y (and mass).
void read_row(const double* row, const StateView<double>& y, double* mass, std::size_t k) {
  for (int a = 0; a < dim; ++a) {
    y.r[a][k] = row[2 + a];
    y.u[a][k] = row[4 + a];
  }
  y.rho[k] = row[6];
  mass[k] = row[7];
}

Vec wrapped(const Domain& d, const StateView<const double>& y, std::size_t i) {
  return Vec(d.wrap(0, y.r[0][i]), d.wrap(1, y.r[1][i]));
}

} // namespace

DistributedFluid::DistributedFluid(const Case& c, const FluidParticles& all,
                                   Rebalancing rebalancing)
    : domain_(c.domain), layout_(c.domain, 2.0 * c.h(), grid_pad(c)),
      partition_(layout_.tiles_per_axis(), tile_costs(layout_, c.domain, all), world_size()),
      plan_(layout_, partition_, NeighbourGrid::block_radius + 1), rebalancing_(rebalancing),
      shifting_(c.scheme.shifting != Shifting::none) {
  cost_imbalance_ = partition_.imbalance(tile_costs(layout_, c.domain, all));
  take_tiles();
  const SchemeParameters scheme = make_scheme(c);
  StateLayout whole(all.size());
  std::vector<double> y(whole.size(), 0.0);
  const StateView<double> v(whole, y.data());
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (int a = 0; a < dim; ++a) {
      v.r[a][i] = all.r[a][i];
      v.u[a][i] = all.u[a][i];
    }
    v.rho[i] = all.rho[i];
  }
  initial_ = compute_energies(StateView<const double>(whole, y.data()), all.mass.data(), all.size(),
                              scheme.eos, scheme.gravity);
  const int rank = world_rank();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (plan_.owner_of(Vec(c.domain.wrap(0, all.r[0][i]), c.domain.wrap(1, all.r[1][i]))) == rank) {
      own_start_.push_back(Vec(all.r[0][i], all.r[1][i]), Vec(all.u[0][i], all.u[1][i]), all.rho[i],
                           all.mass[i]);
      id_.push_back(static_cast<long>(i));
      key_.push_back(static_cast<std::uint64_t>(i)); // one process's first sort starts from here
    }
}

void DistributedFluid::rebalance(const StateLayout& layout, const std::vector<double>& y) {
  const StateView<const double> v(layout, y.data());
  auto tile = [&](double x0, double x1) {
    return layout_.tile_of(layout_.cell_of(Vec(domain_.wrap(0, x0), domain_.wrap(1, x1))));
  };
  std::vector<double> fluid(static_cast<std::size_t>(layout_.tile_count()), 0.0);
  for (std::size_t i = 0; i < layout.fluid(); ++i)
    fluid[tile(v.r[0][i], v.r[1][i])] += 1.0;
  // Whole counts added by MPI, exactly; the trackers and ghosts are every rank's alike:
  // the cost is the same on every rank.
  std::vector<double> cost = sum_counts_over_ranks(fluid);
  for (std::size_t k = 0; k < layout.trackers(); ++k)
    cost[tile(v.tracker[0][k], v.tracker[1][k])] += 0.25;
  for (std::size_t t = 0; t < ghost_cost_.size(); ++t)
    cost[t] += ghost_cost_[t];
  cost_imbalance_ = partition_.imbalance(cost);
  if (cost_imbalance_ <= rebalancing_.threshold)
    return;
  TilePartition cut(layout_.tiles_per_axis(), cost, world_size());
  const double better = cut.imbalance(cost);
  if (better >= cost_imbalance_)
    return;
  partition_ = std::move(cut);
  plan_ = HaloPlan(layout_, partition_, NeighbourGrid::block_radius + 1);
  take_tiles();
  cost_imbalance_ = better;
  ++repartitions_;
}

void DistributedFluid::take_tiles() {
  const int rank = world_rank();
  tiles_ = partition_.tiles_of(rank);
  own_cells_.assign(static_cast<std::size_t>(layout_.cell_count()), 0);
  for (std::size_t cell = 0; cell < own_cells_.size(); ++cell)
    own_cells_[cell] = plan_.owner(static_cast<int>(cell)) == rank;
}

void DistributedFluid::migrate(StateLayout& layout, std::vector<double>& y,
                               std::vector<double>& mass) {
  // The new cut's owners take their particles in this migration.
  if (rebalancing_.every > 0 && migrations_ > 0 && migrations_ % rebalancing_.every == 0)
    rebalance(layout, y);
  ++migrations_;
  const int rank = world_rank();
  const std::size_t n = layout.fluid();
  const StateView<const double> v(layout, y.data());
  // The particles that stay keep their places (in key order: sorted by cell at the last
  // step); those that leave go as rows.
  std::vector<std::int32_t> staying;
  staying.reserve(n);
  std::vector<std::vector<double>> leaving(static_cast<std::size_t>(world_size()));
  for (std::size_t i = 0; i < n; ++i) {
    const int to = plan_.owner_of(wrapped(domain_, v, i));
    if (to == rank) {
      staying.push_back(static_cast<std::int32_t>(i));
      continue;
    }
    ++migrated_;
    append_row(leaving[static_cast<std::size_t>(to)], id_[i], key_[i], v, mass.data(), i);
  }
  const std::vector<double> rows = exchange_rows(leaving, row_width);
  const std::size_t s = staying.size(), m = s + rows.size() / row_width;
  std::vector<std::uint64_t> keys(m);
  for (std::size_t k = 0; k < s; ++k)
    keys[k] = key_[staying[k]];
  for (std::size_t k = s; k < m; ++k)
    keys[k] = static_cast<std::uint64_t>(rows[(k - s) * row_width + 1]);
  const std::vector<std::int32_t> order = key_order(keys, s);
  const StateLayout arrived(m, layout.trackers());
  std::vector<double> next(arrived.size(), 0.0);
  const StateView<double> w(arrived, next.data());
  // What follows the particle blocks (the ledger integrals) is the same on every rank.
  std::copy(y.begin() + static_cast<std::ptrdiff_t>(StateLayout::particle_blocks * n), y.end(),
            next.begin() + static_cast<std::ptrdiff_t>(StateLayout::particle_blocks * m));
  std::vector<double> next_mass(m);
  std::vector<long> ids(m);
  std::vector<std::uint64_t> next_keys(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t from = static_cast<std::size_t>(order[k]);
    next_keys[k] = keys[from];
    if (from < s) {
      const std::size_t i = static_cast<std::size_t>(staying[from]);
      ids[k] = id_[i];
      for (int a = 0; a < dim; ++a) {
        w.r[a][k] = v.r[a][i];
        w.u[a][k] = v.u[a][i];
      }
      w.rho[k] = v.rho[i];
      next_mass[k] = mass[i];
      continue;
    }
    const double* row = rows.data() + (from - s) * row_width;
    ids[k] = static_cast<long>(row[0]);
    read_row(row, w, next_mass.data(), k);
  }
  layout = arrived;
  y.swap(next);
  mass.swap(next_mass);
  id_.swap(ids);
  key_.swap(next_keys);
}

void DistributedFluid::sorted(const NeighbourGrid& grid) {
  const std::vector<std::uint64_t> keys = order_keys(grid);
  const std::vector<std::int32_t>& order = grid.sorted();
  std::vector<long> ids(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    key_[k] = keys[order[k]];
    ids[k] = id_[order[k]];
  }
  id_.swap(ids);
}

StagePoints DistributedFluid::gather(const StateLayout&, const StateView<const double>& y,
                                     const StateView<double>&, const double* mass,
                                     const std::vector<std::int32_t>& home) {
  const ScopeTimer timer(exchange_s_);
  const int rank = world_rank();
  const std::size_t n = id_.size();
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
  sent_.assign(outgoing.size(), {});
  auto send = [&](int r, std::size_t i) {
    append_row(outgoing[r], id_[i], key_[i], y, mass, i);
    sent_[r].push_back(static_cast<std::int32_t>(i));
  };
  // To every other rank whose box reaches the particle's cell now, and to the owner of
  // the cell it has moved into.
  for (std::size_t i = 0; i < n; ++i) {
    const int cell = layout_.cell_of(wrapped(domain_, y, i));
    const auto [first, last] = plan_.receivers(cell);
    for (const int* r = first; r != last; ++r)
      if (*r != rank)
        send(*r, i);
    const int owner = plan_.owner(cell);
    if (owner != rank && std::find(first, last, owner) == last)
      send(owner, i);
  }
  halo_sent_ = 0;
  for (const auto& s : sent_)
    halo_sent_ += static_cast<long>(s.size());
  const std::vector<double> halo = exchange_rows(outgoing, row_width);
  const std::size_t h = halo.size() / row_width, total = n + h;
  std::vector<std::uint64_t> keys(key_);
  for (std::size_t k = 0; k < h; ++k)
    keys.push_back(static_cast<std::uint64_t>(halo[k * row_width + 1]));
  const std::vector<std::int32_t> order = key_order(keys, n); // the own first, in key order
  local_.layout = StateLayout(total);
  // Every particle value is written below, and the passes write the own particles'
  // derivatives: neither is cleared first (at 10^6 particles that is most of a gather).
  local_.state.resize(local_.layout.size());
  local_.derivative.resize(local_.layout.size());
  std::fill(local_.state.begin() +
                static_cast<std::ptrdiff_t>(local_.layout.integral(Integral::Q_V)),
            local_.state.end(), 0.0);
  local_.mass.resize(total);
  local_.home_tile.resize(total);
  local_.own.resize(n);
  halo_place_.resize(h);
  const StateView<double> v(local_.layout, local_.state.data());
  for (std::size_t k = 0; k < total; ++k) {
    const std::size_t from = static_cast<std::size_t>(order[k]);
    if (from < n) {
      for (int a = 0; a < dim; ++a) {
        v.r[a][k] = y.r[a][from];
        v.u[a][k] = y.u[a][from];
      }
      v.rho[k] = y.rho[from];
      local_.mass[k] = mass[from];
      local_.home_tile[k] = home[from];
      local_.own[from] = static_cast<std::int32_t>(k);
    } else {
      read_row(halo.data() + (from - n) * row_width, v, local_.mass.data(), k);
      local_.home_tile[k] = -1;
      halo_place_[from - n] = static_cast<std::int32_t>(k);
    }
  }
  return StagePoints{local_.layout,
                     StateView<const double>(local_.layout, local_.state.data()),
                     StateView<double>(local_.layout, local_.derivative.data()),
                     local_.mass.data(),
                     local_.home_tile.data(),
                     local_.own.data()};
}

void DistributedFluid::own_derivatives(const StateView<double>& dydt) {
  const StateView<const double> points(local_.layout, local_.derivative.data());
  for (std::size_t k = 0; k < local_.own.size(); ++k) {
    const std::int32_t i = local_.own[k];
    for (int a = 0; a < dim; ++a) {
      dydt.r[a][k] = points.r[a][i];
      dydt.u[a][k] = points.u[a][i];
    }
    dydt.rho[k] = points.rho[i];
  }
}

const std::vector<char>* DistributedFluid::ghosts_to_extend(const GhostParticles& ghosts) {
  const int rank = world_rank();
  extend_.assign(ghosts.size(), 0);
  ghost_cost_.assign(static_cast<std::size_t>(layout_.tile_count()), 0.0);
  for (std::size_t g = 0; g < ghosts.size(); ++g) {
    const int cell = layout_.cell_of(Vec(ghosts.mirror[0][g], ghosts.mirror[1][g]));
    extend_[g] = plan_.owner(cell) == rank;
    ghost_cost_[layout_.tile_of(cell)] += 0.4;
  }
  return &extend_;
}

namespace {

// An extended ghost's row: its index, p, rho, V, u^C, u^V.
constexpr std::size_t ghost_row_width = 4 + 2 * dim;

void append_ghost_row(const GhostParticles& ghosts, std::size_t g, std::vector<double>& rows) {
  rows.insert(rows.end(),
              {static_cast<double>(g), ghosts.pressure[g], ghosts.density[g], ghosts.volume[g],
               ghosts.u_C[0][g], ghosts.u_C[1][g], ghosts.u_V[0][g], ghosts.u_V[1][g]});
}

void take_ghost_rows(const std::vector<double>& received, GhostParticles& ghosts) {
  for (std::size_t k = 0; k < received.size(); k += ghost_row_width) {
    const std::size_t g = static_cast<std::size_t>(received[k]);
    ghosts.pressure[g] = received[k + 1];
    ghosts.density[g] = received[k + 2];
    ghosts.volume[g] = received[k + 3];
    for (int a = 0; a < dim; ++a) {
      ghosts.u_C[a][g] = received[k + 4 + a];
      ghosts.u_V[a][g] = received[k + 6 + a];
    }
  }
}

} // namespace

ExtensionCounts DistributedFluid::share_ghosts(GhostParticles& ghosts,
                                               const ExtensionCounts& mine) {
  const ScopeTimer timer(exchange_s_);
  // Each extended ghost to the ranks whose points can see it: the owner of its cell and
  // the ranks whose halo holds that cell (a fluid particle within 2h of it lies within
  // two cells). The others' copies of it go stale and are never read.
  const int rank = world_rank();
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
  for (std::size_t g = 0; g < ghosts.size(); ++g) {
    if (!extend_[g])
      continue;
    const int cell = layout_.cell_of(
        Vec(domain_.wrap(0, ghosts.position[0][g]), domain_.wrap(1, ghosts.position[1][g])));
    const int owner = plan_.owner(cell);
    if (owner != rank)
      append_ghost_row(ghosts, g, outgoing[static_cast<std::size_t>(owner)]);
    const auto [first, last] = plan_.receivers(cell);
    for (const int* r = first; r != last; ++r)
      if (*r != rank)
        append_ghost_row(ghosts, g, outgoing[static_cast<std::size_t>(*r)]);
  }
  take_ghost_rows(exchange_rows(outgoing, ghost_row_width), ghosts);
  return ExtensionCounts{sum_over_ranks(static_cast<long>(mine.shepard)),
                         sum_over_ranks(static_cast<long>(mine.empty))};
}

void DistributedFluid::collect_ghosts(GhostParticles& ghosts) {
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
  if (world_rank() != 0)
    for (std::size_t g = 0; g < ghosts.size(); ++g)
      if (extend_[g])
        append_ghost_row(ghosts, g, outgoing[0]);
  take_ghost_rows(exchange_rows(outgoing, ghost_row_width), ghosts);
}

void DistributedFluid::share_buffer_ghosts(GhostParticles& ghosts, std::size_t first) {
  const ScopeTimer timer(exchange_s_);
  std::vector<double> mine;
  for (std::size_t g = first; g < ghosts.size(); ++g)
    if (extend_[g])
      append_ghost_row(ghosts, g, mine);
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()), mine);
  outgoing[static_cast<std::size_t>(world_rank())].clear();
  take_ghost_rows(exchange_rows(outgoing, ghost_row_width), ghosts);
}

std::vector<double>
DistributedFluid::rows_in_one_order(const std::vector<double>& rows, std::size_t width,
                                    const std::vector<std::int32_t>& particles) {
  const ScopeTimer timer(exchange_s_);
  std::vector<std::uint64_t> keys;
  for (const std::int32_t i : particles)
    keys.push_back(key_[static_cast<std::size_t>(i)]);
  return gather_in_key_order(rows, width, keys, true);
}

void DistributedFluid::particles_replaced(const std::vector<char>& dropped,
                                          const std::vector<std::uint64_t>& arrivals) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < key_.size(); ++i)
    if (!dropped[i]) {
      key_[kept] = key_[i];
      id_[kept] = id_[i];
      ++kept;
    }
  key_.resize(kept);
  id_.resize(kept);
  // After every key a sort by cell gives (order_keys.hpp), in the order of the arrivals.
  const std::uint64_t after = static_cast<std::uint64_t>(layout_.cell_count()) << key_cell_shift;
  for (const std::uint64_t k : arrivals) {
    key_.push_back(after + k);
    id_.push_back(-1);
  }
}

void DistributedFluid::share_halo(const std::vector<double*>& fields) {
  const ScopeTimer timer(exchange_s_);
  const std::size_t width = fields.size();
  std::vector<std::vector<double>> outgoing(sent_.size());
  for (std::size_t r = 0; r < sent_.size(); ++r)
    for (std::int32_t i : sent_[r])
      for (double* f : fields)
        outgoing[r].push_back(f[local_.own[i]]);
  // The same rows to the same ranks as the halo: they come back in its order.
  const std::vector<double> received = exchange_rows(outgoing, width);
  for (std::size_t h = 0; h < halo_place_.size(); ++h)
    for (std::size_t f = 0; f < width; ++f)
      fields[f][halo_place_[h]] = received[h * width + f];
}

void DistributedFluid::share_tracker_velocities(const PerAxis<const double*>& x, std::size_t count,
                                                const PerAxis<double*>& velocity) {
  std::vector<Vec> points(count);
  std::vector<double> values(dim * count);
  for (std::size_t k = 0; k < count; ++k) {
    points[k] = Vec(x[0][k], x[1][k]);
    for (int a = 0; a < dim; ++a)
      values[dim * k + a] = velocity[a][k];
  }
  share_point_values(points, dim, values);
  for (std::size_t k = 0; k < count; ++k)
    for (int a = 0; a < dim; ++a)
      velocity[a][k] = values[dim * k + a];
}

void DistributedFluid::share_point_values(const std::vector<Vec>& points, std::size_t width,
                                          std::vector<double>& values) {
  send_point_values(points, width, values, true);
}

void DistributedFluid::collect_point_values(const std::vector<Vec>& points, std::size_t width,
                                            std::vector<double>& values) {
  send_point_values(points, width, values, false);
}

void DistributedFluid::send_point_values(const std::vector<Vec>& points, std::size_t width,
                                         std::vector<double>& values, bool to_all) {
  const ScopeTimer timer(exchange_s_);
  const int rank = world_rank();
  std::vector<double> rows; // index, then the values, of each point in this rank's cells
  for (std::size_t k = 0; k < points.size(); ++k)
    if (plan_.owner_of(Vec(domain_.wrap(0, points[k][0]), domain_.wrap(1, points[k][1]))) == rank) {
      rows.push_back(static_cast<double>(k));
      rows.insert(rows.end(), values.begin() + static_cast<std::ptrdiff_t>(k * width),
                  values.begin() + static_cast<std::ptrdiff_t>((k + 1) * width));
    }
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
  for (int r = 0; r < world_size(); ++r)
    if (r != rank && (to_all || r == 0))
      outgoing[r] = rows;
  const std::vector<double> received = exchange_rows(outgoing, width + 1);
  for (std::size_t at = 0; at < received.size(); at += width + 1) {
    const std::size_t k = static_cast<std::size_t>(received[at]);
    std::copy(received.begin() + static_cast<std::ptrdiff_t>(at + 1),
              received.begin() + static_cast<std::ptrdiff_t>(at + 1 + width),
              values.begin() + static_cast<std::ptrdiff_t>(k * width));
  }
}

int DistributedFluid::halo_neighbours() const {
  int ranks = 0;
  for (const auto& rows : sent_)
    ranks += rows.empty() ? 0 : 1;
  return ranks;
}

double DistributedFluid::halo_bytes() const {
  const bool shift = !local_.state.empty() && shifting_;
  return static_cast<double>(halo_sent_) * (row_width + (shift ? 2 : 1) * dim) * sizeof(double);
}

std::vector<double> DistributedFluid::sum(const std::vector<double>& partials, std::size_t slots) {
  const ScopeTimer timer(exchange_s_);
  return sum_over_tiles(tiles_, partials, slots, layout_.tile_count());
}

} // namespace dsph::decomposition
