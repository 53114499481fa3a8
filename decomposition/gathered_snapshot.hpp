// A run cut among ranks as one process's snapshot, and back: the particles of every
// rank gathered to rank 0 in one process's order (by their keys, order_keys.hpp), so
// that outputs and checkpoints are those of one process; and a rank's own part of a
// one-process snapshot, so that a checkpoint restarts on any number of ranks.
#pragma once

#include "stepper/simulation.hpp"

#include <cstdint>
#include <vector>

namespace dsph::decomposition {

// rows: `width` values for each of this rank's particles, keys[k] the key of the k-th.
// Returns on rank 0 (on every rank with to_all) every rank's rows in key order, one
// process's particle order; elsewhere nothing. Collective.
std::vector<double> gather_in_key_order(const std::vector<double>& rows, std::size_t width,
                                        const std::vector<std::uint64_t>& keys,
                                        bool to_all = false);

// own: this rank's snapshot (its particles, keys[k] the key of its k-th). Returns on
// rank 0 the snapshot of the whole run, particles in key order (what follows them, the
// ledger integrals and the trackers, is the same on every rank); elsewhere `own`.
// Collective.
SimulationSnapshot gather_snapshot(const SimulationSnapshot& own, std::size_t trackers,
                                   const std::vector<std::uint64_t>& keys);

// The part of one process's snapshot that holds the particles `ids` (indices in it),
// in that order.
SimulationSnapshot own_part(const SimulationSnapshot& whole, std::size_t trackers,
                            const std::vector<long>& ids);

// The snapshot's particles (positions, velocities, densities, masses) in its order: what a
// DistributedFluid cuts when a run restarts.
FluidParticles snapshot_particles(const SimulationSnapshot& s);
// How many trackers the snapshot's state holds beside its particles.
std::size_t snapshot_trackers(const SimulationSnapshot& s);

} // namespace dsph::decomposition
