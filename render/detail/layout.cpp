// Layout arithmetic of particle pictures; see layout.hpp.
#include "layout.hpp"

#include <algorithm>
#include <cmath>

namespace dsph::render::detail {

Layout particle_layout(const Frame& frame, bool with_colour_bar) {
  Layout layout;
  layout.width = frame.width;
  layout.height = frame.height;
  const double w = frame.width;
  const double h = frame.height;

  layout.font_size = std::clamp(static_cast<int>(std::lround(h / 20.0)), 12, 48);
  layout.margin = std::max(4.0, std::round(0.02 * std::min(w, h)));
  const double label_strip = frame.label.empty() ? 0.0 : std::round(1.5 * layout.font_size);

  // The bar needs room for its tick labels whatever the picture's width.
  const double bar =
      with_colour_bar ? std::min(std::max(110.0, std::round(0.1 * w)), 0.4 * w) : 0.0;
  layout.scene = PixelRect{0.0, 0.0, w - bar, h};
  layout.colour_bar = with_colour_bar ? PixelRect{w - bar, 0.0, w, h} : PixelRect{w, 0.0, w, h};

  const PixelRect room{layout.margin, layout.margin, layout.scene.x1 - layout.margin,
                       h - layout.margin - label_strip};
  const double box_w = frame.hi[0] - frame.lo[0];
  const double box_h = frame.hi[1] - frame.lo[1];
  layout.pixels_per_unit = std::max(1e-300, std::min(room.width() / box_w, room.height() / box_h));
  const double cx = 0.5 * (room.x0 + room.x1);
  const double cy = 0.5 * (room.y0 + room.y1);
  const double half_w = 0.5 * box_w * layout.pixels_per_unit;
  const double half_h = 0.5 * box_h * layout.pixels_per_unit;
  layout.box = PixelRect{cx - half_w, cy - half_h, cx + half_w, cy + half_h};

  layout.label_anchor = {layout.margin, h - layout.margin};
  return layout;
}

std::array<double, 2> to_pixel(const Layout& layout, const Frame& frame, double x, double y) {
  return {layout.box.x0 + (x - frame.lo[0]) * layout.pixels_per_unit,
          layout.box.y0 + (y - frame.lo[1]) * layout.pixels_per_unit};
}

int point_size_pixels(const Layout& layout, double point_size_world) {
  if (!(point_size_world > 0.0)) {
    return 2;
  }
  // Rounded up, so particles one size apart touch instead of leaving hairline gaps.
  const double pixels = point_size_world * layout.pixels_per_unit;
  return static_cast<int>(std::clamp(std::ceil(pixels - 1e-6), 1.0, 64.0));
}

} // namespace dsph::render::detail
