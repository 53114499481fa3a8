// Snapshots between one process's order and the ranks' parts, over the row exchange.
#include "gathered_snapshot.hpp"

#include "mpi_session.hpp"
#include "order_keys.hpp"
#include "row_exchange.hpp"

#include <stdexcept>

namespace dsph::decomposition {

namespace {

// A particle's row: the state's particle blocks, its mass.
constexpr std::size_t blocks = StateLayout::particle_blocks;
constexpr std::size_t row_width = blocks + 1;

std::size_t fluid_of(const SimulationSnapshot& s, std::size_t trackers) {
  const std::size_t n = s.mass.size();
  if (StateLayout(n, trackers).size() != s.state.size())
    throw std::invalid_argument("a snapshot of " + std::to_string(n) + " particles and " +
                                std::to_string(trackers) + " trackers holds " +
                                std::to_string(s.state.size()) + " state values");
  return n;
}

// `from` with n particles: value_of(b, k) the k-th one's value in block b, mass_of(k) its mass.
template <class Value, class Mass>
SimulationSnapshot with_particles(const SimulationSnapshot& from, std::size_t trackers,
                                  std::size_t n, const Value& value_of, const Mass& mass_of) {
  const std::size_t m = fluid_of(from, trackers);
  SimulationSnapshot s = from;
  s.state.assign(StateLayout(n, trackers).size(), 0.0);
  s.mass.resize(n);
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t k = 0; k < n; ++k)
      s.state[b * n + k] = value_of(b, k);
  std::copy(from.state.begin() + static_cast<std::ptrdiff_t>(blocks * m), from.state.end(),
            s.state.begin() + static_cast<std::ptrdiff_t>(blocks * n));
  for (std::size_t k = 0; k < n; ++k)
    s.mass[k] = mass_of(k);
  return s;
}

} // namespace

std::vector<double> gather_in_key_order(const std::vector<double>& rows, std::size_t width,
                                        const std::vector<std::uint64_t>& keys, bool to_all) {
  if (rows.size() != keys.size() * width)
    throw std::invalid_argument("gather_in_key_order: " + std::to_string(rows.size()) +
                                " values for " + std::to_string(keys.size()) + " rows of " +
                                std::to_string(width));
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(world_size()));
  std::vector<double>& keyed = outgoing[0];
  keyed.reserve(keys.size() * (width + 1));
  for (std::size_t k = 0; k < keys.size(); ++k) {
    keyed.push_back(static_cast<double>(keys[k]));
    keyed.insert(keyed.end(), rows.begin() + static_cast<std::ptrdiff_t>(k * width),
                 rows.begin() + static_cast<std::ptrdiff_t>((k + 1) * width));
  }
  if (to_all)
    for (std::size_t r = 1; r < outgoing.size(); ++r)
      outgoing[r] = keyed;
  const std::vector<double> received = exchange_rows(outgoing, width + 1);
  if (!to_all && world_rank() != 0)
    return {};
  const std::size_t total = received.size() / (width + 1);
  std::vector<std::uint64_t> all_keys(total);
  for (std::size_t k = 0; k < total; ++k)
    all_keys[k] = static_cast<std::uint64_t>(received[k * (width + 1)]);
  const std::vector<std::int32_t> order = key_order(all_keys);
  std::vector<double> ordered;
  ordered.reserve(total * width);
  for (std::size_t k = 0; k < total; ++k) {
    const double* row = received.data() + static_cast<std::size_t>(order[k]) * (width + 1) + 1;
    ordered.insert(ordered.end(), row, row + width);
  }
  return ordered;
}

SimulationSnapshot gather_snapshot(const SimulationSnapshot& own, std::size_t trackers,
                                   const std::vector<std::uint64_t>& keys) {
  const std::size_t n = fluid_of(own, trackers);
  if (keys.size() != n)
    throw std::invalid_argument("gather_snapshot: " + std::to_string(keys.size()) + " keys for " +
                                std::to_string(n) + " particles");
  std::vector<double> rows;
  rows.reserve(n * row_width);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t b = 0; b < blocks; ++b)
      rows.push_back(own.state[b * n + k]);
    rows.push_back(own.mass[k]);
  }
  const std::vector<double> ordered = gather_in_key_order(rows, row_width, keys);
  if (world_rank() != 0)
    return own;
  return with_particles(
      own, trackers, ordered.size() / row_width,
      [&](std::size_t b, std::size_t k) { return ordered[k * row_width + b]; },
      [&](std::size_t k) { return ordered[k * row_width + blocks]; });
}

SimulationSnapshot own_part(const SimulationSnapshot& whole, std::size_t trackers,
                            const std::vector<long>& ids) {
  const std::size_t m = fluid_of(whole, trackers);
  for (const long id : ids)
    if (id < 0 || static_cast<std::size_t>(id) >= m)
      throw std::invalid_argument("own_part: particle " + std::to_string(id) + " of " +
                                  std::to_string(m));
  return with_particles(
      whole, trackers, ids.size(),
      [&](std::size_t b, std::size_t k) { return whole.state[b * m + ids[k]]; },
      [&](std::size_t k) { return whole.mass[ids[k]]; });
}

std::size_t snapshot_trackers(const SimulationSnapshot& s) {
  const std::size_t particles = blocks * s.mass.size() + integral_count;
  if (s.state.size() < particles || (s.state.size() - particles) % dim != 0)
    throw std::invalid_argument("a snapshot of " + std::to_string(s.mass.size()) +
                                " particles holds " + std::to_string(s.state.size()) +
                                " state values");
  return (s.state.size() - particles) / dim;
}

FluidParticles snapshot_particles(const SimulationSnapshot& s) {
  const std::size_t trackers = snapshot_trackers(s);
  const std::size_t n = fluid_of(s, trackers);
  const StateLayout layout(n, trackers);
  const StateView<const double> y(layout, s.state.data());
  FluidParticles p;
  for (std::size_t i = 0; i < n; ++i)
    p.push_back(Vec(y.r[0][i], y.r[1][i]), Vec(y.u[0][i], y.u[1][i]), y.rho[i], s.mass[i]);
  return p;
}

} // namespace dsph::decomposition
