// From an OutlineSpec to a Shape: the checks on the spec's numbers, the file readers, the
// outline normal form and the placement of body-frame coordinates in the world.
#include "shape.hpp"

#include "outline.hpp"

#include <cmath>
#include <sstream>

namespace dsph::geometry {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void require_positive(double v, const std::string& what, const std::string& who) {
  if (!std::isfinite(v) || v <= 0)
    throw InputError(who + ": " + what + " must be a positive finite number (got " + fmt(v) + ")");
}

void require_finite(double v, const std::string& what, const std::string& who) {
  if (!std::isfinite(v))
    throw InputError(who + ": " + what + " must be a finite number (got " + fmt(v) + ")");
}

} // namespace

Vec Placement::rotate(const Vec& v) const {
  const double t = angle_deg * M_PI / 180.0, c = std::cos(t), s = std::sin(t);
  return Vec(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

Vec Placement::rotate_back(const Vec& v) const {
  const double t = angle_deg * M_PI / 180.0, c = std::cos(t), s = std::sin(t);
  return Vec(c * v.x() + s * v.y(), -s * v.x() + c * v.y());
}

Vec Placement::apply(const Vec& body) const {
  return center + rotate(scale * body);
}

std::string describe(const OutlineSpec& spec) {
  const std::string body = "body '" + spec.name + "'";
  if (spec.shape == "polygon")
    return "polygon file '" + spec.file + "' (" + body + ")";
  if (spec.shape == "stl")
    return "STL file '" + spec.file + "' (" + body + ")";
  return body;
}

std::unique_ptr<Shape> make_shape(const OutlineSpec& spec) {
  const std::string who = describe(spec);
  require_finite(spec.center.x(), "center x", who);
  require_finite(spec.center.y(), "center y", who);
  require_finite(spec.angle_deg, "angle_deg", who);

  if (spec.shape == "circle") {
    require_positive(spec.radius, "the circle's radius", who);
    return std::make_unique<CircleShape>(spec.center, spec.radius);
  }
  if (spec.shape == "ellipse") {
    require_positive(spec.semi_axes.x(), "the ellipse's semi-axis a", who);
    require_positive(spec.semi_axes.y(), "the ellipse's semi-axis b", who);
    return std::make_unique<EllipseShape>(spec.center, spec.semi_axes, spec.angle_deg);
  }
  if (spec.shape == "polygon" || spec.shape == "stl") {
    if (spec.file.empty())
      throw InputError(who + ": shape '" + spec.shape + "' needs a file");
    require_positive(spec.scale, "scale", who);
    std::vector<Vec> body_frame;
    if (spec.shape == "polygon") {
      body_frame = read_polygon_file(spec.file, spec.name);
    } else {
      require_finite(spec.slice_z, "slice_z", who);
      body_frame = read_stl_section(spec.file, spec.slice_z, spec.name);
    }
    // The normal form is taken in the body frame, where an STL cut and a polygon file of
    // the same outline hold the very same numbers; placing keeps CCW (scale > 0).
    std::vector<Vec> loop = normalise_outline(std::move(body_frame), who);
    const Placement place{spec.center, spec.angle_deg, spec.scale};
    for (Vec& v : loop)
      v = place.apply(v);
    return std::make_unique<PolygonShape>(std::move(loop));
  }
  throw InputError(who + ": unknown shape '" + spec.shape +
                   "'; known shapes are circle, ellipse, polygon, stl");
}

} // namespace dsph::geometry
