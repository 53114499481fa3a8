// The open sides at a step's end (open_buffers.hpp): the inflow's particles that came in
// become fluid, the fluid beyond an open side leaves (through the outflow into its
// buffer), the outflow's buffer moves on, and what crossed is tallied with its energy.
#include "simulation.hpp"

#include "neighbours/parallel.hpp"

#include <algorithm>
#include <limits>

namespace dsph {

std::vector<std::string> Simulation::open_side_names() const {
  std::vector<std::string> names;
  for (const std::int32_t s : open_solids_)
    names.push_back(solids_[static_cast<std::size_t>(s)].name);
  return names;
}

void Simulation::resize_open_ghosts() {
  if (!open_.any())
    return;
  ghosts_.resize_open(open_.count());
  ghost_sight_planes_.resize(fixed_sight_planes_);
  ghost_sight_planes_.resize(ghosts_.size(), std::numeric_limits<double>::lowest());
}

std::vector<double> Simulation::outflow_strip_sums() const {
  const StateView<const double> y = state();
  const Vec e = open_.outward();
  const std::vector<double> partials =
      particle_partials(layout_.fluid(), home_tile_.data(), exchange_->tiles(), grid_.tile_count(),
                        open_.strip_slots(), [&](std::size_t i, double* partial) {
                          const long row = open_.strip_row(Vec(y.r[0][i], y.r[1][i]));
                          if (row < 0)
                            return;
                          partial[2 * row] += y.u[0][i] * e[0] + y.u[1][i] * e[1];
                          partial[2 * row + 1] += 1.0;
                        });
  return sum_tiles(partials, open_.strip_slots());
}

namespace {

// E_K + E_P + E_C of one particle, as energy_partials adds them.
double particle_energy(const Vec& r, const Vec& u, double rho, double m,
                       const LinearEquationOfState& eos, const Vec& g) {
  double u2 = 0.0, gr = 0.0;
  for (int a = 0; a < dim; ++a) {
    u2 += u[a] * u[a];
    gr += g[a] * r[a];
  }
  return 0.5 * m * u2 - m * gr + m * eos.elastic_energy(rho);
}

} // namespace

void Simulation::cross_open_sides() {
  const std::size_t first = ghosts_.fixed_count();
  const double t = last_stage_time_;
  exchange_->share_buffer_ghosts(ghosts_, first);
  if (open_.strip_slots() > 0)
    open_.update_reference(outflow_strip_sums(), time_step_.dt);
  // Every rank has every arrival, in one order; it keeps those in its cells.
  const FluidParticles arrivals = open_.take_arrivals(t, ghosts_, first);
  open_.advance_outflow(step_start_, t, ghosts_, first);
  const auto tally = [&](int side) -> OpenSideTally& {
    return open_tally_[side == 0 || !case_.open.inflow ? 0 : 1];
  };
  // The own fluid beyond an open side leaves: side, r, u, rho, m a row.
  constexpr std::size_t width = 3 + 2 * dim;
  const std::size_t n = layout_.fluid();
  const StateView<const double> y = state();
  std::vector<char> dropped(n, 0);
  std::vector<double> rows;
  std::vector<std::int32_t> leaving;
  for (std::size_t i = 0; i < n; ++i) {
    const int side = open_.beyond(Vec(y.r[0][i], y.r[1][i]));
    if (side < 0)
      continue;
    dropped[i] = 1;
    leaving.push_back(static_cast<std::int32_t>(i));
    rows.insert(rows.end(), {static_cast<double>(side), y.r[0][i], y.r[1][i], y.u[0][i], y.u[1][i],
                             y.rho[i], mass_[i]});
  }
  rows = exchange_->rows_in_one_order(rows, width, leaving);
  FluidParticles out; // through the outflow, into its buffer
  for (std::size_t k = 0; k < rows.size(); k += width) {
    const double* row = rows.data() + k;
    const int side = static_cast<int>(row[0]);
    const Vec r(row[1], row[2]), u(row[3], row[4]);
    OpenSideTally& t_side = tally(side);
    ++t_side.left;
    t_side.energy -= particle_energy(r, u, row[5], row[6], scheme_.eos, scheme_.gravity);
    if (side == 1)
      out.push_back(r, u, row[5], row[6]);
  }
  open_.add_to_outflow(out);
  FluidParticles mine;
  std::vector<std::uint64_t> numbers;
  for (std::size_t k = 0; k < arrivals.size(); ++k) {
    const Vec r(arrivals.r[0][k], arrivals.r[1][k]), u(arrivals.u[0][k], arrivals.u[1][k]);
    OpenSideTally& t_side = tally(0);
    ++t_side.entered;
    t_side.energy +=
        particle_energy(r, u, arrivals.rho[k], arrivals.mass[k], scheme_.eos, scheme_.gravity);
    if (reads_at(r)) {
      mine.push_back(r, u, arrivals.rho[k], arrivals.mass[k]);
      numbers.push_back(k);
    }
  }
  // Trackers beyond an open side are dropped (every rank carries all of them).
  std::vector<char> trackers_gone(layout_.trackers(), 0);
  for (std::size_t k = 0; k < layout_.trackers(); ++k)
    if (open_.beyond(Vec(y.tracker[0][k], y.tracker[1][k])) >= 0) {
      trackers_gone[k] = 1;
      ++trackers_dropped_;
    }
  rebuild_state(dropped, mine, trackers_gone);
  exchange_->particles_replaced(dropped, numbers);
  resize_open_ghosts();
}

void Simulation::rebuild_state(const std::vector<char>& dropped, const FluidParticles& added,
                               const std::vector<char>& trackers_dropped) {
  // The last evaluation's points may lie in arrays that change here: none until the next.
  points_ = StagePoints{};
  const std::size_t n = layout_.fluid(), m = layout_.trackers();
  const std::size_t gone = static_cast<std::size_t>(std::count(dropped.begin(), dropped.end(), 1));
  const std::size_t trackers_gone =
      static_cast<std::size_t>(std::count(trackers_dropped.begin(), trackers_dropped.end(), 1));
  if (gone == 0 && added.size() == 0 && trackers_gone == 0)
    return;
  const StateLayout next(n - gone + added.size(), m - trackers_gone);
  std::vector<double> z(next.size(), 0.0);
  std::vector<double> next_mass(next.fluid());
  const StateView<const double> y = state();
  const StateView<double> w(next, z.data());
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (dropped[i])
      continue;
    for (int a = 0; a < dim; ++a) {
      w.r[a][k] = y.r[a][i];
      w.u[a][k] = y.u[a][i];
    }
    w.rho[k] = y.rho[i];
    next_mass[k] = mass_[i];
    ++k;
  }
  for (std::size_t i = 0; i < added.size(); ++i, ++k) {
    for (int a = 0; a < dim; ++a) {
      w.r[a][k] = added.r[a][i];
      w.u[a][k] = added.u[a][i];
    }
    w.rho[k] = added.rho[i];
    next_mass[k] = added.mass[i];
  }
  for (int q = 0; q < integral_count; ++q)
    w.integral[q] = y.integral[q];
  std::vector<int> bands;
  for (std::size_t j = 0, kept = 0; j < m; ++j) {
    if (trackers_dropped[j])
      continue;
    for (int a = 0; a < dim; ++a)
      w.tracker[a][kept] = y.tracker[a][j];
    bands.push_back(tracker_bands_[j]);
    ++kept;
  }
  tracker_bands_.swap(bands);
  layout_ = next;
  y_.swap(z);
  mass_.swap(next_mass);
  fields_.resize(next.fluid());
}

} // namespace dsph
