// PNG pictures of a run, drawn off-screen every time.png_every: the pictures listed in
// render.fields, over the tank with the bodies filled.
#pragma once

#include "base/case.hpp"
#include "field_raster.hpp"
#include "io/particle_output.hpp"
#include "render/frame.hpp"

#include <filesystem>

namespace dsph::app {

// What the pictures of a frame show besides the particles: the tank, the bodies and tU/D.
render::Frame picture_frame(const Case& c, const io::ParticleFrame& particles,
                            const io::OutlineFrame& bodies);

render::Frame picture_frame(const Case& c, double time, const io::OutlineFrame& bodies);

// Whether c.render.fields asks for a field picture (vorticity, pressure), which reads
// the fluid's fields at the pixels (field_raster.hpp).
bool draws_fields(const Case& c);

// Writes png/<field>_NNNNNN.png for each field of c.render.fields at `time` from the
// rasters (field_raster.hpp; read only when draws_fields); trackers_NNNNNN.png only when
// there are trackers.
void draw_pictures(const Case& c, double time, const io::OutlineFrame& bodies,
                   const FieldRasters* rasters, const io::TrackerFrame* trackers,
                   const std::filesystem::path& png_dir, long index);
// The same with the rasters from the first `fluid` particles of the frame.
void draw_pictures(const Case& c, const io::ParticleFrame& particles,
                   const io::OutlineFrame& bodies, std::size_t fluid,
                   const io::TrackerFrame* trackers, const std::filesystem::path& png_dir,
                   long index);

} // namespace dsph::app
