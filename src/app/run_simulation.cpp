// A run in one process, or cut among MPI ranks with one process's copy on the first.
#include "run_simulation.hpp"

#if DELTASPH_MPI
#include "decomposition/distributed_fluid.hpp"
#include "decomposition/gathered_snapshot.hpp"
#include "decomposition/mpi_session.hpp"
#include "decomposition/row_exchange.hpp"
#endif

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

namespace dsph::app {

#if DELTASPH_MPI

namespace {
std::optional<decomposition::MpiSession> session;
}

Ranks::Ranks(int& argc, char**& argv) {
  if (std::getenv("OMPI_COMM_WORLD_SIZE"))
    session.emplace(argc, argv);
}

Ranks::~Ranks() {
  session.reset();
}

int rank_count() {
  return session ? decomposition::world_size() : 1;
}

bool first_rank() {
  return !session || decomposition::world_rank() == 0;
}

void abort_ranks(int status) {
  if (session && decomposition::world_size() > 1)
    decomposition::abort_all(status);
  std::exit(status);
}

namespace {

// The counters of a snapshot that evaluations move, as doubles (all below 2^53).
std::vector<double> counters(const SimulationSnapshot& s) {
  return {static_cast<double>(s.extension_counts.shepard),
          static_cast<double>(s.extension_counts.empty), s.max_identity_residual,
          s.max_eq17_residual, static_cast<double>(s.stages_evaluated)};
}

void set_counters(SimulationSnapshot& s, const std::vector<double>& v) {
  s.extension_counts.shepard = static_cast<long>(v[0]);
  s.extension_counts.empty = static_cast<long>(v[1]);
  s.max_identity_residual = v[2];
  s.max_eq17_residual = v[3];
  s.stages_evaluated = static_cast<long>(v[4]);
}

} // namespace

RunSimulation::RunSimulation(const Case& c, FluidParticles all, const std::vector<Solid>& solids,
                             const SimulationSnapshot* restart) {
  if (restart && restart->mass.size() != all.size())
    throw std::invalid_argument("the snapshot holds " + std::to_string(restart->mass.size()) +
                                " fluid particles, this case " + std::to_string(all.size()));
  fluid_count_ = all.size();
  if (rank_count() == 1) {
    stepper_ = std::make_unique<Simulation>(c, std::move(all), solids);
    if (restart)
      stepper_->restore(*restart);
    whole_ = stepper_.get();
    return;
  }
  // A restart is cut where its particles are now; the keys start from its order.
  const FluidParticles start = restart ? decomposition::snapshot_particles(*restart) : all;
  cut_ = std::make_shared<decomposition::DistributedFluid>(c, start);
  stepper_ = std::make_unique<Simulation>(c, cut_->own_particles(), solids, cut_);
  if (restart)
    stepper_->restore(
        decomposition::own_part(*restart, stepper_->tracker_count(), cut_->own_ids()));
  if (first_rank()) {
    copy_ = std::make_unique<Simulation>(c, start, solids);
    if (restart)
      copy_->restore(*restart);
    whole_ = copy_.get();
  }
}

RunSimulation::~RunSimulation() = default;

void RunSimulation::gather() {
  if (!cut_)
    return;
  const SimulationSnapshot whole = decomposition::gather_snapshot(
      stepper_->snapshot(), stepper_->tracker_count(), cut_->own_keys());
  if (copy_)
    copy_->restore(whole);
}

void RunSimulation::settle() {
  if (!cut_)
    return;
  std::vector<double> values;
  if (copy_)
    values = counters(copy_->snapshot());
  decomposition::broadcast_from_first(values);
  SimulationSnapshot own = stepper_->snapshot();
  set_counters(own, values);
  stepper_->restore(own);
}

Simulation::Penetration RunSimulation::particles_inside_bodies(double grazing_depth) const {
  const Simulation::Penetration mine = stepper_->particles_inside_bodies(grazing_depth);
  if (!cut_)
    return mine;
  constexpr std::size_t width = 7;
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(rank_count()));
  outgoing[0] = {static_cast<double>(mine.count),
                 static_cast<double>(mine.grazing),
                 static_cast<double>(mine.entered),
                 mine.max_depth,
                 mine.deepest[0],
                 mine.deepest[1],
                 static_cast<double>(mine.solid)};
  const std::vector<double> rows = decomposition::exchange_rows(outgoing, width);
  if (!first_rank())
    return mine;
  Simulation::Penetration all; // the deepest of the lowest rank where depths tie
  for (std::size_t k = 0; k < rows.size(); k += width) {
    all.count += static_cast<std::size_t>(rows[k]);
    all.grazing += static_cast<std::size_t>(rows[k + 1]);
    all.entered += static_cast<std::size_t>(rows[k + 2]);
    if (rows[k + 3] > all.max_depth) {
      all.max_depth = rows[k + 3];
      all.deepest = Vec(rows[k + 4], rows[k + 5]);
      all.solid = static_cast<std::size_t>(rows[k + 6]);
    }
  }
  return all;
}

int RunSimulation::agreed_signal(int mine) const {
  return cut_ ? static_cast<int>(decomposition::max_over_ranks(mine)) : mine;
}

double RunSimulation::stage_time_imbalance() const {
  if (!cut_)
    return 1.0;
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(rank_count()));
  // What the rank's own cut cost: its stages less their exchanges, where it waits for the
  // slowest.
  outgoing[0] = {stepper_->phase_times().evaluate - cut_->exchange_s()};
  const std::vector<double> times = decomposition::exchange_rows(outgoing, 1);
  if (times.empty())
    return 1.0; // the other ranks: only the first reports it
  double total = 0.0, largest = 0.0;
  for (const double t : times) {
    total += t;
    largest = std::max(largest, t);
  }
  return total > 0.0 ? largest * static_cast<double>(times.size()) / total : 1.0;
}

long RunSimulation::repartitions() const {
  return cut_ ? cut_->repartitions() : 0;
}

#else // one process only

Ranks::Ranks(int&, char**&) {}
Ranks::~Ranks() = default;
int rank_count() {
  return 1;
}
bool first_rank() {
  return true;
}
void abort_ranks(int status) {
  std::exit(status);
}

RunSimulation::RunSimulation(const Case& c, FluidParticles all, const std::vector<Solid>& solids,
                             const SimulationSnapshot* restart)
    : fluid_count_(all.size()) {
  stepper_ = std::make_unique<Simulation>(c, std::move(all), solids);
  whole_ = stepper_.get();
  if (restart)
    stepper_->restore(*restart);
}
RunSimulation::~RunSimulation() = default;
void RunSimulation::gather() {}
void RunSimulation::settle() {}
Simulation::Penetration RunSimulation::particles_inside_bodies(double grazing_depth) const {
  return stepper_->particles_inside_bodies(grazing_depth);
}
int RunSimulation::agreed_signal(int mine) const {
  return mine;
}
double RunSimulation::stage_time_imbalance() const {
  return 1.0;
}
long RunSimulation::repartitions() const {
  return 0;
}

#endif

} // namespace dsph::app
