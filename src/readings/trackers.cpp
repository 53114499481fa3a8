// Tracker seeding, Shepard interpolation of the velocity and projection out of bodies.
#include "trackers.hpp"

#include "fluid/shepard_average.hpp"
#include "neighbours/neighbour_loop.hpp"
#include "neighbours/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace dsph {

TrackerSeeds seed_trackers(const Case& c, const std::vector<Solid>& solids) {
  TrackerSeeds seeds;
  if (!c.trackers.enabled())
    return seeds;
  const double s = c.trackers.spacing;
  const Vec size = c.trackers.hi - c.trackers.lo;
  const long nx = std::max(1L, std::lround(std::floor(size[0] / s)));
  const long ny = std::max(1L, std::lround(std::floor(size[1] / s)));
  const std::vector<RigidState> start(solids.size()); // every solid at its t = 0 place
  std::vector<BodyInterior> bodies;
  for (std::size_t b = 0; b < solids.size(); ++b)
    bodies.emplace_back(solids[b], start[b], c.domain);
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      const Vec x = c.trackers.lo + Vec((i + 0.5) * s, (j + 0.5) * s);
      const bool in_body = std::any_of(bodies.begin(), bodies.end(),
                                       [&](const BodyInterior& b) { return b.contains(x); });
      if (in_body)
        continue;
      for (int a = 0; a < dim; ++a)
        seeds.r[a].push_back(x[a]);
      const double f = (x[1] - c.trackers.lo[1]) / size[1];
      seeds.band.push_back(
          std::clamp(static_cast<int>(f * c.trackers.bands), 0, c.trackers.bands - 1));
    }
  }
  return seeds;
}

void TrackerInterpolation::velocity(const WendlandC2& kernel, const NeighbourGrid& fluid_grid,
                                    const PerAxis<const double*>& r,
                                    const PerAxis<const double*>& u, const double* volume,
                                    const PerAxis<const double*>& x, std::size_t count,
                                    const PerAxis<double*>& velocity,
                                    const std::vector<char>* cells) {
  const Domain& domain = fluid_grid.domain();
  for (int a = 0; a < dim; ++a) {
    wrapped_[a].resize(count);
    for (std::size_t k = 0; k < count; ++k)
      wrapped_[a][k] = domain.wrap(a, x[a][k]);
  }
  const PerAxis<const double*> p{wrapped_[0].data(), wrapped_[1].data()};
  grid_.build(p, count);
  const double support2 = fluid_grid.support() * fluid_grid.support();
  parallel_for(static_cast<std::ptrdiff_t>(grid_.cell_count()), [&](std::ptrdiff_t c) {
    const auto [first, last] = grid_.cell_range(static_cast<int>(c));
    if (first == last || (cells && !(*cells)[static_cast<std::size_t>(c)]))
      return;
    thread_local CellBlock block;
    thread_local NeighbourList list;
    block.gather(fluid_grid, static_cast<int>(c), r);
    for (std::int32_t n = first; n < last; ++n) {
      const std::int32_t k = grid_.sorted()[n];
      block.neighbours_of(p[0][k], p[1][k], support2, list);
      const Vec average = shepard_velocity(kernel, list, u, volume).u;
      velocity[0][k] = average[0];
      velocity[1][k] = average[1];
    }
  });
}

std::size_t TrackerInterpolation::memory_bytes() const {
  return grid_.memory_bytes() + (wrapped_[0].capacity() + wrapped_[1].capacity()) * sizeof(double);
}

std::size_t keep_trackers_in_fluid(const Domain& domain, const std::vector<Solid>& solids,
                                   const std::vector<RigidState>& states, const PerAxis<double*>& x,
                                   std::size_t count) {
  std::vector<BodyInterior> bodies;
  for (std::size_t b = 0; b < solids.size(); ++b)
    bodies.emplace_back(solids[b], states[b], domain);
  std::size_t moved = 0;
  for (std::size_t k = 0; k < count; ++k) {
    Vec p(x[0][k], x[1][k]);
    bool changed = false;
    for (int a = 0; a < dim; ++a) {
      if (domain.periodic[a])
        continue;
      const double q = std::clamp(p[a], domain.lo[a], domain.hi[a]);
      changed = changed || q != p[a];
      p[a] = q;
    }
    for (std::size_t b = 0; b < solids.size(); ++b)
      if (const std::optional<Vec> w = bodies[b].contains(p)) {
        p += nearest_point_on_outline(solids[b], states[b], *w) - *w;
        changed = true;
      }
    if (changed) {
      ++moved;
      for (int a = 0; a < dim; ++a)
        x[a][k] = p[a];
    }
  }
  return moved;
}

} // namespace dsph
