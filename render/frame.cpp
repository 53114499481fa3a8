// Checks that a Frame describes a picture that can be drawn; see frame.hpp.
#include "frame.hpp"

#include <cmath>
#include <stdexcept>

namespace dsph::render {

namespace {

bool finite(const std::array<double, 2>& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]);
}

} // namespace

void validate(const Frame& frame) {
  constexpr int max_size = 16384; // OSMesa's largest buffer side
  if (frame.width <= 0 || frame.height <= 0 || frame.width > max_size || frame.height > max_size) {
    throw std::invalid_argument("render: picture size " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " is not between 1 and " +
                                std::to_string(max_size) + " pixels a side");
  }
  if (!finite(frame.lo) || !finite(frame.hi) || !(frame.hi[0] > frame.lo[0]) ||
      !(frame.hi[1] > frame.lo[1])) {
    throw std::invalid_argument("render: the tank box needs finite corners with hi > lo");
  }
  for (std::size_t b = 0; b < frame.bodies.size(); ++b) {
    const auto& vertices = frame.bodies[b].vertices;
    if (vertices.size() < 3) {
      throw std::invalid_argument("render: body " + std::to_string(b) + " has " +
                                  std::to_string(vertices.size()) +
                                  " vertices; an outline needs at least 3");
    }
    for (const auto& v : vertices) {
      if (!finite(v)) {
        throw std::invalid_argument("render: body " + std::to_string(b) +
                                    " has a non-finite vertex");
      }
    }
  }
}

} // namespace dsph::render
