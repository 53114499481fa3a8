// The penetration counters of a run and the warning that opens an entry episode.
#include "penetration_record.hpp"

#include <algorithm>
#include <cstdio>

namespace dsph::app {

void note_penetration(const Simulation::Penetration& inside, const Simulation& sim, double t,
                      RunRecord& record) {
  const double dx = sim.case_data().resolution.dx;
  const double depth = inside.max_depth / dx;
  record.particles_inside_bodies = std::max(record.particles_inside_bodies, inside.count);
  record.max_penetration_dx = std::max(record.max_penetration_dx, depth);
  record.largest_grazing = std::max(record.largest_grazing, inside.grazing);
  record.largest_entry = std::max(record.largest_entry, inside.entered);
  record.grazing_samples += inside.grazing > 0 ? 1 : 0;
  if (inside.entered == 0) {
    record.in_entry_episode = false;
    return;
  }
  ++record.entry_samples;
  if (record.in_entry_episode)
    return;
  record.in_entry_episode = true;
  ++record.entry_episodes;
  std::fprintf(stderr,
               "\ndeltasph: warning: %zu fluid particles entered body '%s' by t = %.6g s, the "
               "deepest %.3g dx below its surface at (%.6g, %.6g) m; further samples of this "
               "entry are only counted (summary.json, particles_inside_bodies)\n",
               inside.entered, sim.solids()[inside.solid].name.c_str(), t, depth,
               inside.deepest.x(), inside.deepest.y());
}

} // namespace dsph::app
