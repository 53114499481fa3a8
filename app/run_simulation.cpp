// A run in one process, or cut among the job's ranks.
#include "run_simulation.hpp"

#include "output_frames.hpp"

#include "decomposition/distributed_fluid.hpp"
#include "decomposition/gathered_snapshot.hpp"
#include "decomposition/mpi_session.hpp"
#include "decomposition/row_exchange.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dsph::app {

RunSimulation::RunSimulation(const Case& c, FluidParticles all, const std::vector<Solid>& solids,
                             const SimulationSnapshot* restart) {
  // With open sides the particles come and go: the snapshot says how many there are.
  if (restart && !c.open.any() && restart->mass.size() != all.size())
    throw std::invalid_argument("the snapshot holds " + std::to_string(restart->mass.size()) +
                                " fluid particles, this case " + std::to_string(all.size()));
  fluid_count_ = all.size();
  if (decomposition::world_size() == 1) {
    stepper_ = std::make_unique<Simulation>(c, std::move(all), solids);
    if (restart)
      stepper_->restore(*restart);
    return;
  }
  // A restart is cut where its particles are now; the keys start from its order.
  const FluidParticles start = restart ? decomposition::snapshot_particles(*restart) : all;
  cut_ = std::make_shared<decomposition::DistributedFluid>(c, start);
  stepper_ = std::make_unique<Simulation>(c, cut_->own_particles(), solids, cut_);
  if (restart)
    stepper_->restore(decomposition::own_part(*restart, decomposition::snapshot_trackers(*restart),
                                              cut_->own_ids()));
}

RunSimulation::~RunSimulation() = default;

io::ParticleFrame RunSimulation::frame_part() {
  // The ghosts go with the first rank's part.
  return app::particle_frame(*stepper_, !cut_ || decomposition::first_rank());
}

void RunSimulation::wait_for_ranks() const {
  if (cut_)
    decomposition::max_over_ranks(0);
}

SimulationSnapshot RunSimulation::snapshot() const {
  if (!cut_)
    return stepper_->snapshot();
  return decomposition::gather_snapshot(stepper_->snapshot(), stepper_->tracker_count(),
                                        cut_->own_keys());
}

Simulation::Penetration RunSimulation::particles_inside_bodies(double grazing_depth) const {
  const Simulation::Penetration mine = stepper_->particles_inside_bodies(grazing_depth);
  if (!cut_)
    return mine;
  constexpr std::size_t width = 7;
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(decomposition::world_size()));
  outgoing[0] = {static_cast<double>(mine.count),
                 static_cast<double>(mine.grazing),
                 static_cast<double>(mine.entered),
                 mine.max_depth,
                 mine.deepest[0],
                 mine.deepest[1],
                 static_cast<double>(mine.solid)};
  const std::vector<double> rows = decomposition::exchange_rows(outgoing, width);
  if (!decomposition::first_rank())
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
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(decomposition::world_size()));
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

} // namespace dsph::app
