// The StageExchange of one process (stage_exchange.hpp): a one-rank exchange with no
// other ranks to meet. Nothing moves; a stage's points are the particles themselves, in
// place; every ghost, cell and tile is its own; the tile partials add up in tile order.
#pragma once

#include "stage_exchange.hpp"

namespace dsph {

class SerialExchange : public StageExchange {
public:
  Energies initial_energies(const StateView<const double>& y, const double* mass, std::size_t n,
                            const SchemeParameters& scheme) const override;
  bool cut() const override { return false; }
  void migrate(StateLayout&, std::vector<double>&, std::vector<double>&) override {}
  void sorted(const NeighbourGrid&) override {}
  StagePoints gather(const StateLayout& layout, const StateView<const double>& y,
                     const StateView<double>& dydt, const double* mass,
                     const std::vector<std::int32_t>& home) override;
  void own_derivatives(const StateView<double>&) override {}
  const std::vector<char>* ghosts_to_extend(const GhostParticles&) override { return nullptr; }
  ExtensionCounts share_ghosts(GhostParticles&, const ExtensionCounts& mine) override {
    return mine;
  }
  void collect_ghosts(GhostParticles&) override {}
  void share_halo(const std::vector<double*>&) override {}
  const std::vector<char>* own_cells() const override { return nullptr; }
  void share_tracker_velocities(const PerAxis<const double*>&, std::size_t,
                                const PerAxis<double*>&) override {}
  void share_point_values(const std::vector<Vec>&, std::size_t, std::vector<double>&) override {}
  void collect_point_values(const std::vector<Vec>&, std::size_t, std::vector<double>&) override {}
  std::vector<double> sum(const std::vector<double>& partials, std::size_t slots) override;
  const std::vector<int>* tiles() const override { return nullptr; }
  std::string first_divergence(const std::string& mine) override { return mine; }
  void share_buffer_ghosts(GhostParticles&, std::size_t) override {}
  std::vector<double> rows_in_one_order(const std::vector<double>& rows, std::size_t,
                                        const std::vector<std::int32_t>&) override {
    return rows;
  }
  void particles_replaced(const std::vector<char>&, const std::vector<std::uint64_t>&) override {}
};

} // namespace dsph
