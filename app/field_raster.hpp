// The fluid's fields interpolated to the pixels of a field picture (issue 19), so that a
// disordered particle set still reads as a continuous field: at each cell centre x of
// the raster the Shepard average over the fluid particles within the kernel support,
//   f(x) = sum_j f_j W(x - r_j) V_j / sum_j W(x - r_j) V_j   (src/readings/probes.hpp),
// NaN where no fluid particle lies within 2h (inside a body, where the body's fill covers
// it anyway).
#pragma once

#include "base/case.hpp"
#include "io/particle_output.hpp"
#include "render/particle_pictures.hpp"
#include "stepper/simulation.hpp"

#include <array>

namespace dsph::app {

struct FieldRasters {
  render::Raster vorticity; // [1/s]
  render::Raster pressure;  // p - p_b [Pa]
};

// The first `fluid` particles of the frame are the fluid; size: cells across and up.
FieldRasters field_rasters(const Case& c, const io::ParticleFrame& particles, std::size_t fluid,
                           std::array<int, 2> size);
// The same from the simulation's fluid at its last output_fields() (Simulation::
// interpolate): in a run cut among ranks each cell read by the rank that owns it, the
// rasters whole on the first rank only. Collective when cut.
FieldRasters field_rasters(Simulation& sim, std::array<int, 2> size);

} // namespace dsph::app
