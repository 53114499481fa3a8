// Passive Lagrangian trackers (the paper's Fig. 2 and 9): points seeded on a lattice and
// carried by the SPH velocity, coloured by the band they started in, so that the wake's
// roll-up and mixing show. Their positions are part of the Runge-Kutta state.
#pragma once

#include "base/case.hpp"
#include "base/domain.hpp"
#include "bodies/solid.hpp"
#include "fluid/kernel.hpp"
#include "neighbours/neighbour_grid.hpp"

#include <cstddef>
#include <vector>

namespace dsph {

struct TrackerSeeds {
  PerAxis<std::vector<double>> r; // [m]
  std::vector<int> band;          // 0 .. bands - 1, by initial height
  std::size_t size() const { return band.size(); }
};

// Lattice points lo + (i + 1/2) spacing of trackers.region that lie outside every body
// at t = 0. Band k holds the trackers whose initial y lies in the k-th of trackers.bands
// equal slices of the region's height. None if the case has no trackers.
TrackerSeeds seed_trackers(const Case& c, const std::vector<Solid>& solids);

// The velocity at each tracker: the Shepard interpolation of the fluid velocity,
// u(x) = sum_j u_j W(x - r_j) V_j / sum_j W(x - r_j) V_j over the fluid particles of
// fluid_grid (wrapped positions r, volumes V); zero where no fluid particle is within
// reach. Trackers are visited cell by cell through a grid of their own with the fluid
// grid's cell layout, so that each cell's block of fluid particles is gathered once.
class TrackerInterpolation {
public:
  // The same domain, support and padding as the fluid grid.
  TrackerInterpolation(const Domain& domain, double support, double pad)
      : grid_(domain, support, pad) {}

  // Tracker positions x may be unwrapped; they are wrapped here. With `cells` (one flag
  // a cell of the fluid grid's layout: a rank's own), only the trackers in flagged cells;
  // the others' velocities are left as they are.
  void velocity(const WendlandC2& kernel, const NeighbourGrid& fluid_grid,
                const PerAxis<const double*>& r, const PerAxis<const double*>& u,
                const double* volume, const PerAxis<const double*>& x, std::size_t count,
                const PerAxis<double*>& velocity, const std::vector<char>* cells = nullptr);
  std::size_t memory_bytes() const;

private:
  NeighbourGrid grid_;
  PerAxis<std::vector<double>> wrapped_;
};

// Moves every tracker that has entered a body back to the nearest point of its surface,
// and every tracker beyond a non-periodic side of the tank back onto it. Returns how many
// were moved.
std::size_t keep_trackers_in_fluid(const Domain& domain, const std::vector<Solid>& solids,
                                   const std::vector<RigidState>& states, const PerAxis<double*>& x,
                                   std::size_t count);

} // namespace dsph
