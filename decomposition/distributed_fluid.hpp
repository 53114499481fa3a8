// The StageExchange of a run cut among MPI ranks (stage_exchange.hpp): each rank owns
// the fluid of its tiles through a step, sends its halo at every stage and its halo's
// density gradient between the passes, migrates at the step's start and adds the tile
// partials in one process's order, so that the run is bitwise one process's.
#pragma once

#include "base/case.hpp"
#include "fluid/initial_conditions.hpp"
#include "halo_plan.hpp"
#include "mpi_session.hpp"
#include "stepper/stage_exchange.hpp"

#include <memory>

namespace dsph::decomposition {

// The points a rank's passes see at a stage: its own particles and its halo's, in one
// process's order (by key), as a state of their own.
struct LocalFluid {
  StateLayout layout;
  std::vector<double> state, derivative, mass;
  std::vector<std::int32_t> home_tile; // own: its home tile; the halo's: -1
  std::vector<std::int32_t> own;       // where each own particle is among the points
};

// When the tiles are cut again, by the cost of where things are now (the moving body
// drags its ghosts and trackers along the tank): every `every` steps (0: never), if the
// largest rank's cost is above `threshold` times the mean and a new cut lowers it. A
// tile's cost is its fluid particles, a quarter of its trackers and 0.4 of the ghosts
// whose mirror nodes it holds: what a tracker's interpolation and a ghost's extension
// cost beside a fluid particle's two passes in callgrind's profile of the cylinder.
struct Rebalancing {
  long every = 20;
  double threshold = 1.05;
};

class DistributedFluid : public StageExchange {
public:
  // `all`: every fluid particle of the case in one process's initial order (every rank
  // builds the same scene). The tiles are cut by their particles.
  DistributedFluid(const Case& c, const FluidParticles& all, Rebalancing rebalancing = {});

  // This rank's particles, in the order of `all`: what its Simulation starts from.
  FluidParticles own_particles() const { return own_start_; }
  // The own particles' indices in `all`, in the order of the Simulation's state.
  const std::vector<long>& own_ids() const { return id_; }
  // Their keys (order_keys.hpp): their places in one process's order now.
  const std::vector<std::uint64_t>& own_keys() const { return key_; }
  const TilePartition& partition() const { return partition_; }
  // Particles that left this rank in the migrations so far, and halo rows it sent at
  // the last stage.
  long migrated() const { return migrated_; }
  long halo_sent() const { return halo_sent_; }
  // The ranks it sent halo rows to at the last stage (each stage sends them the halo,
  // then the halo's density gradient).
  int halo_neighbours() const;
  // Bytes of halo a stage it sent at the last: the rows, then their density gradients.
  double halo_bytes() const;
  // Times the tiles were cut again, and the largest rank's cost over the mean at the
  // last look (at the start: the first cut's, of the fluid alone).
  long repartitions() const { return repartitions_; }
  double cost_imbalance() const { return cost_imbalance_; }
  // Wall seconds spent in the exchanges of the stages so far (the halo, the ghosts, the
  // density gradient, the trackers, the sums: packing, sending, waiting for the other
  // ranks, unpacking): a rank's stage time less this is what its own cut costs.
  double exchange_s() const { return exchange_s_; }

  // Every rank's energies, from every particle of the case at the start.
  Energies initial_energies(const StateView<const double>&, const double*, std::size_t,
                            const SchemeParameters&) const override {
    return initial_;
  }
  bool cut() const override { return true; }
  void migrate(StateLayout& layout, std::vector<double>& y, std::vector<double>& mass) override;
  void sorted(const NeighbourGrid& grid) override;
  StagePoints gather(const StateLayout& layout, const StateView<const double>& y,
                     const StateView<double>& dydt, const double* mass,
                     const std::vector<std::int32_t>& home) override;
  void own_derivatives(const StateView<double>& dydt) override;
  const std::vector<char>* ghosts_to_extend(const GhostParticles& ghosts) override;
  ExtensionCounts share_ghosts(GhostParticles& ghosts, const ExtensionCounts& mine) override;
  void collect_ghosts(GhostParticles& ghosts) override;
  void share_halo(const std::vector<double*>& fields) override;
  void share_tracker_velocities(const PerAxis<const double*>& x, std::size_t count,
                                const PerAxis<double*>& velocity) override;
  void share_point_values(const std::vector<Vec>& points, std::size_t width,
                          std::vector<double>& values) override;
  void collect_point_values(const std::vector<Vec>& points, std::size_t width,
                            std::vector<double>& values) override;
  std::vector<double> sum(const std::vector<double>& partials, std::size_t slots) override;
  const std::vector<int>* tiles() const override { return &tiles_; }
  const std::vector<char>* own_cells() const override { return &own_cells_; }
  std::string first_divergence(const std::string& mine) override { return first_message(mine); }
  void share_buffer_ghosts(GhostParticles& ghosts, std::size_t first) override;
  std::vector<double> rows_in_one_order(const std::vector<double>& rows, std::size_t width,
                                        const std::vector<std::int32_t>& particles) override;
  void particles_replaced(const std::vector<char>& dropped,
                          const std::vector<std::uint64_t>& arrivals) override;

private:
  // The values of the points in this rank's cells to `to_all` ranks or to the first.
  void send_point_values(const std::vector<Vec>& points, std::size_t width,
                         std::vector<double>& values, bool to_all);
  // At a migration: the tiles cut again if `rebalancing_` says so (collective).
  void rebalance(const StateLayout& layout, const std::vector<double>& y);
  // tiles_ and own_cells_ of the partition.
  void take_tiles();

  Domain domain_;
  NeighbourGrid layout_; // the simulation's grid layout: cells, tiles
  TilePartition partition_;
  HaloPlan plan_;
  std::vector<int> tiles_;
  std::vector<char> own_cells_;
  Energies initial_;
  FluidParticles own_start_;
  std::vector<long> id_;           // of each own particle
  std::vector<std::uint64_t> key_; // of each own particle
  LocalFluid local_;
  std::vector<std::vector<std::int32_t>> sent_; // own particles sent to each rank
  std::vector<std::int32_t> halo_place_;        // where each halo particle is among the points
  std::vector<char> extend_;                    // the ghosts this rank extends
  long migrated_ = 0, halo_sent_ = 0;
  Rebalancing rebalancing_;
  bool shifting_; // the density gradient goes with the shift velocity
  long migrations_ = 0, repartitions_ = 0;
  double cost_imbalance_ = 1.0;
  std::vector<double> ghost_cost_; // of each tile, from the mirror nodes of the last stage
  double exchange_s_ = 0.0;
};

} // namespace dsph::decomposition
