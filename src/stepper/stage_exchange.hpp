// What a Simulation's process does where its particles meet other processes': the
// migration at a step's start, the halo of each stage, the ghosts' extended fields, the
// halo's density gradient between the passes and the sums of the tile partials. The core
// sees only this interface. One process is a one-rank exchange that does nothing
// (serial_exchange.hpp); decomposition/ implements a run cut among ranks with MPI. Where
// an answer is a pointer, null means every ghost, cell or tile: one process's.
#pragma once

#include "bodies/ghost_extension.hpp"
#include "bodies/ghost_particles.hpp"
#include "fluid/fluid_fields.hpp"
#include "fluid/scheme.hpp"
#include "ledger/ledger.hpp"
#include "neighbours/neighbour_grid.hpp"
#include "state.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace dsph {

// The points a process's passes see at a stage, as views: one process's are its own
// particles' state, derivative and masses themselves; a rank's are its own particles and
// its halo's, in one process's order (by key), in arrays the exchange holds. Valid until
// the next gather, or until the own state they view changes.
struct StagePoints {
  StateLayout layout; // of the points: their count (no trackers when cut)
  StateView<const double> state;
  StateView<double> derivative;
  const double* mass = nullptr;
  const std::int32_t* home_tile = nullptr; // own: its home tile; the halo's: -1
  const std::int32_t* own = nullptr;       // where own particle i is among the points; null: i
};

class StageExchange {
public:
  virtual ~StageExchange() = default;
  // The energies of every rank's particles at the start, as one process adds them
  // (y, mass: this process's n particles).
  virtual Energies initial_energies(const StateView<const double>& y, const double* mass,
                                    std::size_t n, const SchemeParameters& scheme) const = 0;
  // Whether the particles are cut among ranks: a reading of one process's whole fluid
  // (Simulation::pair_count) is refused, and a message names a particle of its rank.
  virtual bool cut() const = 0;
  // At a step's start: the own particles that left this rank's tiles to their owners,
  // and those that came, in key order. Rewrites the particle blocks of y (and mass) and
  // the layout; keeps what follows them (the ledger integrals) as it is.
  virtual void migrate(StateLayout& layout, std::vector<double>& y, std::vector<double>& mass) = 0;
  // The own particles have been sorted by cell: `grid` is built over them as they were
  // before, y and mass are now in grid.sorted() order.
  virtual void sorted(const NeighbourGrid& grid) = 0;
  // The points of a stage at the own particles' state y (layout), whose derivative goes
  // to dydt (home: their home tiles).
  virtual StagePoints gather(const StateLayout& layout, const StateView<const double>& y,
                             const StateView<double>& dydt, const double* mass,
                             const std::vector<std::int32_t>& home) = 0;
  // After the passes: the own particles' derivatives from the points' of the last gather
  // into its dydt (one process's are there already).
  virtual void own_derivatives(const StateView<double>& dydt) = 0;
  // Before the ghost extension: which ghosts this rank extends (those whose mirror node
  // lies in its cells, where it holds all the fluid the node's interpolation reads).
  virtual const std::vector<char>* ghosts_to_extend(const GhostParticles& ghosts) = 0;
  // After it: the extended fields of the ghosts this rank's points can see, from the
  // ranks that extended them (the others' go stale, unread), and the fallback counts
  // summed over the ranks.
  virtual ExtensionCounts share_ghosts(GhostParticles& ghosts, const ExtensionCounts& mine) = 0;
  // For the frames: every ghost's extended fields of the last extension on the first
  // rank, from the ranks that extended them. Collective.
  virtual void collect_ghosts(GhostParticles& ghosts) = 0;
  // After a pass over the points: the halo points' values of these arrays (one value a
  // point of the last gather), from their owners, whose sums saw all their neighbours
  // (the density gradient and shift velocity between the passes, the vorticity).
  virtual void share_halo(const std::vector<double*>& fields) = 0;
  // One flag a cell of the simulation's grid: this rank owns it (it reads the velocities
  // of the trackers in it).
  virtual const std::vector<char>* own_cells() const = 0;
  // The velocities of the trackers (every rank carries all of them, at x): each from
  // the rank that owns the cell it is in, which read it from its fluid.
  virtual void share_tracker_velocities(const PerAxis<const double*>& x, std::size_t count,
                                        const PerAxis<double*>& velocity) = 0;
  // Values at points (every rank has them all; `width` values a point, one after the
  // other), each from the rank that owns the point's cell (own_cells()), which computed
  // it; the others' are replaced.
  virtual void share_point_values(const std::vector<Vec>& points, std::size_t width,
                                  std::vector<double>& values) = 0;
  // The same to the first rank only (the others' values stay as they are).
  virtual void collect_point_values(const std::vector<Vec>& points, std::size_t width,
                                    std::vector<double>& values) = 0;
  // The partials of this rank's tiles (in the order of tiles()) summed with every
  // rank's in tile order.
  virtual std::vector<double> sum(const std::vector<double>& partials, std::size_t slots) = 0;
  virtual const std::vector<int>* tiles() const = 0;
  // At a step's end: the message of the lowest rank whose particles diverged (`mine`
  // empty where none did), the same on every rank; empty if none did.
  virtual std::string first_divergence(const std::string& mine) = 0;

  // Open sides (open_buffers.hpp), at a step's end. The extended fields of the ghosts from
  // `first` on (the buffer particles) that this rank extended, to every rank.
  virtual void share_buffer_ghosts(GhostParticles& ghosts, std::size_t first) = 0;
  // Rows of `width` values of own particles (particles[k]: the own index of row k), every
  // rank's to every rank in one process's order (by key).
  virtual std::vector<double> rows_in_one_order(const std::vector<double>& rows, std::size_t width,
                                                const std::vector<std::int32_t>& particles) = 0;
  // The own particles flagged in `dropped` are gone, and new ones follow those kept:
  // arrivals[k] the k-th's place among the step's arrivals, which every rank sees in one
  // order (their keys come after every other particle's, in that order).
  virtual void particles_replaced(const std::vector<char>& dropped,
                                  const std::vector<std::uint64_t>& arrivals) = 0;
};

} // namespace dsph
