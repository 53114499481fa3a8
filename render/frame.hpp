// What one particle picture shows besides the particles: the tank, the bodies, a label
// and the picture size. Plain data in world coordinates; the renderer knows no simulation.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace dsph::render {

// A closed outline: the last vertex joins the first (do not repeat it). Needs at least
// three vertices; may be concave, must not cross itself. Either orientation.
struct Polygon {
  std::vector<std::array<double, 2>> vertices;
};

// The view is fitted to the tank box [lo, hi] with a small margin, keeping the aspect
// ratio (one world unit is as many pixels across as up), and centred in the picture.
// Layers, back to front: particles, bodies filled with colours::body_fill, then the tank
// rectangle and the body outlines (colours in render/colours.hpp). The label is written in
// the top-left corner, above the box. Particles outside the box are drawn if they fall in
// the picture; the margin is part of the picture.
struct Frame {
  std::array<double, 2> lo{0.0, 0.0}; // tank box, lower-left corner
  std::array<double, 2> hi{1.0, 1.0}; // tank box, upper-right corner (hi > lo)
  std::vector<Polygon> bodies;
  std::string label; // e.g. "tU/D = 3.50"; empty: no label
  int width = 1600;  // picture size in pixels
  int height = 400;
};

// Throws std::invalid_argument naming the problem: an empty or inverted box, a
// non-positive or oversized (> 16384) picture, a body with fewer than three vertices, a
// non-finite coordinate.
void validate(const Frame& frame);

} // namespace dsph::render
