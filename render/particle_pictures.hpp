// PNG pictures of particles drawn as points in a Frame: Lagrangian trackers coloured by
// band, and any scalar field (vorticity, pressure) on a diverging colour map.
#pragma once

#include "frame.hpp"

#include <array>
#include <string>
#include <vector>

namespace dsph::render {

// Common to both pictures:
// - Particles are drawn as squares of point_size_world world units, rounded up to whole
//   pixels (at least 1, at most 64). The particle spacing tiles the fluid without gaps.
//   0 picks 2 pixels.
// - The PNG is written to a temporary name in the folder of `path` and renamed to `path`,
//   so a crash never leaves half a file and an existing picture is replaced whole. The
//   folder must exist.
// - Rendering is off-screen through OSMesa and needs no X display; the executable must
//   be set up with deltasph_enable_rendering() in CMake (see render/CMakeLists.txt).
// Throws std::invalid_argument for inputs that do not fit together (arrays of different
// lengths, see also validate(Frame)) and std::runtime_error when the picture cannot be
// made or written (no OpenGL context, folder missing or not writable, disk full); the
// message names the file. Not thread-safe: draw one picture at a time.

// Trackers at (x[i], y[i]) coloured by band_colour(band[i]): colours::band_0 for even
// bands, colours::band_1 for odd ones.
void render_trackers_png(const std::string& path, const Frame& frame, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<int>& band,
                         double point_size_world = 0.0);

// Particles at (x[i], y[i]) coloured by value[i] with the cool-to-warm map of
// diverging_colour(), over [-limit, +limit] so that 0 is always the neutral grey; values
// beyond are clamped to the end colours. A scalar bar with `title` (name and unit, e.g.
// "vorticity [1/s]") stands on the right of the picture, which narrows the view of the
// tank. limit <= 0 picks automatic_field_limit(value).
void render_field_png(const std::string& path, const Frame& frame, const std::vector<double>& x,
                      const std::vector<double>& y, const std::vector<double>& value,
                      const std::string& title, double point_size_world, double limit = 0.0);

// A field sampled on a raster of cells tiling the tank box [frame.lo, frame.hi]: nx
// across, ny up, value[j * nx + i] for cell (i, j) counted from the lower-left corner.
// A NaN cell (no fluid there) is left out, so the background shows through it.
struct Raster {
  int nx = 0, ny = 0;
  std::vector<double> value;
};

// The raster size with one cell per pixel of the tank box in a field picture of frame.
std::array<int, 2> field_raster_size(const Frame& frame);

// The raster's cells coloured like render_field_png's particles (same map, same limit
// rule, same scalar bar), bodies and tank drawn over them. Throws std::invalid_argument
// when value has not nx * ny entries or nx, ny are not positive.
void render_raster_png(const std::string& path, const Frame& frame, const Raster& raster,
                       const std::string& title, double limit = 0.0);

// The colour range a field picture uses when no limit is given: the 99.5th percentile of
// |value| over the finite values, so that a few peaks (e.g. vorticity at a body's
// surface) do not wash out the rest of the flow. 1 if that is 0 or there are no finite
// values. Pass the same limit to every frame of an animation to keep its colours
// comparable.
double automatic_field_limit(const std::vector<double>& value);

} // namespace dsph::render
