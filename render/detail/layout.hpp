// Where things land in a particle picture: the view region, the scalar bar, the tank box
// and the label, in pixels. Pure arithmetic, shared by the renderer and the tests.
#pragma once

#include "render/frame.hpp"

#include <array>

namespace dsph::render::detail {

// Pixel coordinates as VTK uses them: origin at the lower-left corner of the picture,
// y up, pixel (i, j) covering [i, i+1) x [j, j+1). (PNG rows count from the top.)
struct PixelRect {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

struct Layout {
  int width = 0;
  int height = 0;
  PixelRect scene;                      // the particle view (one renderer's viewport)
  PixelRect colour_bar;                 // the scalar bar's renderer; empty without a bar
  PixelRect box;                        // where the tank box [lo, hi] lands inside the scene
  double pixels_per_unit = 0;           // same across and up
  double margin = 0;                    // pixels kept free around the box
  int font_size = 0;                    // label text height in pixels
  std::array<double, 2> label_anchor{}; // top-left corner of the label text
};

// The layout of a particle picture of `frame` (assumed valid), with or without a scalar
// bar on the right.
Layout particle_layout(const Frame& frame, bool with_colour_bar);

// Picture pixel position of the world point (x, y).
std::array<double, 2> to_pixel(const Layout& layout, const Frame& frame, double x, double y);

// Side of a particle's square in whole pixels for a size in world units (0: 2 pixels).
int point_size_pixels(const Layout& layout, double point_size_world);

} // namespace dsph::render::detail
