// The StageExchange of a run cut among MPI ranks (stage_exchange.hpp): each rank owns
// the fluid of its tiles through a step, sends its halo at every stage and its halo's
// density gradient between the passes, migrates at the step's start and adds the tile
// partials in one process's order, so that the run is bitwise one process's.
// Not yet: the frames' fields, probes and surfaces (refused by Simulation).
#pragma once

#include "case.hpp"
#include "decomposition/halo_plan.hpp"
#include "decomposition/mpi_session.hpp"
#include "initial_conditions.hpp"
#include "stage_exchange.hpp"

#include <memory>

namespace dsph::decomposition {

class DistributedFluid : public StageExchange {
public:
  // `all`: every fluid particle of the case in one process's initial order (every rank
  // builds the same scene). The tiles are cut by their particles.
  DistributedFluid(const Case& c, const FluidParticles& all);

  // This rank's particles, in the order of `all`: what its Simulation starts from.
  FluidParticles own_particles() const { return own_start_; }
  // The own particles' indices in `all`, in the order of the Simulation's state.
  const std::vector<long>& own_ids() const { return id_; }
  const TilePartition& partition() const { return partition_; }
  // Particles that left this rank in the migrations so far, and halo rows it sent at
  // the last stage.
  long migrated() const { return migrated_; }
  long halo_sent() const { return halo_sent_; }

  Energies initial_energies() const override { return initial_; }
  void migrate(StateLayout& layout, std::vector<double>& y, std::vector<double>& mass) override;
  void sorted(const NeighbourGrid& grid) override;
  LocalFluid& gather(const StateView<const double>& y, const double* mass,
                     const std::vector<std::int32_t>& home) override;
  const std::vector<char>& ghosts_to_extend(const GhostParticles& ghosts) override;
  ExtensionCounts share_ghosts(GhostParticles& ghosts, const ExtensionCounts& mine) override;
  void share_density_gradient(FluidFields& fields) override;
  void share_tracker_velocities(const PerAxis<const double*>& x, std::size_t count,
                                const PerAxis<double*>& velocity) override;
  std::vector<double> sum(const std::vector<double>& partials, std::size_t slots) override;
  const std::vector<int>& tiles() const override { return tiles_; }
  std::string first_divergence(const std::string& mine) override { return first_message(mine); }

private:
  Domain domain_;
  NeighbourGrid layout_; // the simulation's grid layout: cells, tiles
  TilePartition partition_;
  HaloPlan plan_;
  std::vector<int> tiles_;
  Energies initial_;
  FluidParticles own_start_;
  std::vector<long> id_;           // of each own particle
  std::vector<std::uint64_t> key_; // of each own particle
  LocalFluid local_;
  std::vector<std::vector<std::int32_t>> sent_; // own particles sent to each rank
  std::vector<std::int32_t> halo_place_;        // where each halo particle is among the points
  std::vector<char> extend_;                    // the ghosts this rank extends
  long migrated_ = 0, halo_sent_ = 0;
};

} // namespace dsph::decomposition
