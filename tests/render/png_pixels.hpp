// Test helpers: read a PNG back into plain pixels, count pixels of a colour, and a
// scratch folder per test with DISPLAY unset, as the renderer must work without X.
#pragma once

#include "render/colours.hpp"
#include "render/detail/layout.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace dsph::render::testing {

// Pixels with VTK's convention (row 0 at the bottom), as the layout uses.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<Rgb> pixels;
  Rgb at(int i, int j) const { return pixels[static_cast<std::size_t>(j) * width + i]; }
};

Image read_png(const std::string& path);

// Whether each channel of a is within `tolerance` of b's.
bool near(Rgb a, Rgb b, int tolerance);

// Pixels within `tolerance` of `colour` in the half-open pixel rectangle (clipped to the
// image); the whole image by default.
std::size_t count_near(const Image& image, Rgb colour, int tolerance,
                       const detail::PixelRect& region = {0, 0, 1e9, 1e9});

// Image columns holding at least one pixel within `tolerance` of `colour`.
std::size_t columns_with(const Image& image, Rgb colour, int tolerance);

// The pixel under the world point (x, y) of a particle picture's layout.
Rgb pixel_at_world(const Image& image, const detail::Layout& layout, const Frame& frame, double x,
                   double y);

// A fresh folder under the system's temporary folder, removed with its files on
// destruction (unless DSPH_KEEP_TEST_PNG is set). Unsets DISPLAY on construction.
class ScratchFolder {
public:
  ScratchFolder();
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }
  std::vector<std::string> entries() const; // names of the files inside

private:
  std::string path_;
};

// A circle as a polygon of n vertices.
Polygon circle(double cx, double cy, double r, int n = 96);

} // namespace dsph::render::testing
