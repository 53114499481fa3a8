// The simulation of a run as this process holds it. One process: the Simulation itself.
// Under mpirun with more than one rank: this rank's part of a run cut among the ranks
// (decomposition/), which steps and reads what lies in its cells (probes, pixels, body
// nodes and ghosts, its own particles' frame fields) and writes its piece of each particle
// frame; its particles are gathered to rank 0 in one process's order for the checkpoints,
// so that every file holds the one process's values. Rank 0 writes every other file and
// prints; the others step beside it.
#pragma once

#include "base/case.hpp"
#include "bodies/solid.hpp"
#include "fluid/initial_conditions.hpp"
#include "io/particle_output.hpp"
#include "stepper/simulation.hpp"

#include <memory>
#include <vector>

namespace dsph::decomposition {
class DistributedFluid;
}

namespace dsph::app {

class RunSimulation {
public:
  // all: the case's fluid particles in one process's order; restart: a one-process
  // snapshot to continue from (any rank count may have written it). Throws
  // std::invalid_argument, on every rank, for a snapshot of another particle count.
  RunSimulation(const Case& c, FluidParticles all, const std::vector<Solid>& solids,
                const SimulationSnapshot* restart);
  ~RunSimulation();

  // What steps: the run, or this rank's part of it.
  Simulation& stepper() { return *stepper_; }
  const Simulation& stepper() const { return *stepper_; }
  bool cut() const { return cut_ != nullptr; }
  // The particle frame at the current state as this process holds it (particle_frame in
  // output_frames.hpp): every particle in one process; a cut run's own fluid, then every
  // ghost (with their fields on the first rank). Collective when cut.
  io::ParticleFrame frame_part();
  // Returns once every rank has called it (what each wrote before is on disk); nothing in
  // one process.
  void wait_for_ranks() const;
  // The whole run's snapshot at the current state, one process's, on the first rank;
  // this rank's own elsewhere. Collective when cut.
  SimulationSnapshot snapshot() const;
  std::size_t fluid_count() const { return fluid_count_; } // of every rank
  // Fluid inside the bodies, over every rank (on the first; the rank's own elsewhere).
  // Collective when cut.
  Simulation::Penetration particles_inside_bodies(double grazing_depth) const;
  // The largest of the ranks' signals (0: none), the same on every rank: every rank
  // stops at the same step. Collective when cut.
  int agreed_signal(int mine) const;
  // Max over mean of the ranks' stage evaluation times so far, less their exchanges (1
  // in one process).
  // Collective when cut.
  double stage_time_imbalance() const;
  // How many times the tiles were cut again to follow the load (0 in one process).
  long repartitions() const;

private:
  std::shared_ptr<decomposition::DistributedFluid> cut_;
  std::unique_ptr<Simulation> stepper_;
  std::size_t fluid_count_ = 0;
};

} // namespace dsph::app
