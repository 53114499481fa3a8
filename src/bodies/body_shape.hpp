// One body outline as a case file describes it: an analytic shape or a file, and
// its placement. geometry/ turns it into body nodes and ghost particles.
#pragma once

#include "base/dimension.hpp"

#include <string>

namespace dsph {

// Coordinates of polygon and STL files are in the body frame: scaled by `scale`,
// rotated by `angle_deg` about the body-frame origin, and translated so that the
// origin lands on `center`.
struct BodyShape {
  std::string name;            // body name, for messages and ledger columns
  std::string shape;           // "circle" | "ellipse" | "polygon" | "stl"
  Vec center = Vec::Zero();    // placement of the body-frame origin in the world [m]
  double radius = 0;           // circle [m]
  Vec semi_axes = Vec::Zero(); // ellipse: a along the body x axis, b along y [m]
  double angle_deg = 0;        // rotation of ellipse/polygon/stl about center [deg]
  double scale = 1;            // polygon/stl
  double slice_z = 0;          // stl: cut by the plane z = slice_z
  std::string file;            // polygon/stl: absolute, or relative to the working folder
};

} // namespace dsph
