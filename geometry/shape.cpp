// From an OutlineSpec to a Shape: the checks on the spec's numbers, the file readers, the
// outline normal form and the placement of body-frame coordinates in the world.
#include "shape.hpp"

#include "outline.hpp"

#include <algorithm>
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

// Every edge of the outline within reach is visited (the scene asks once per ghost). An
// edge is another face when part of it within reach lies more than h = reach / 2 behind
// the tangent at the nearest point, or when it faces away from that tangent (the far
// side of a thin tip, whose fluid lies further behind as it leaves the surface): fluid
// beside it would not see the ghost through the nearest face (GhostParticles::
// sight_planes). Of such edges, the one whose own nearest point is closest gives it.
std::optional<SurfacePoint> Shape::second_face(const Vec& p, const SurfacePoint& nearest,
                                               double reach) const {
  const double hidden_below = nearest.distance - 0.5 * reach;
  const std::vector<Vec>& loop = outline();
  std::optional<SurfacePoint> best;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec& a = loop[k];
    const Vec& b = loop[k + 1 == loop.size() ? 0 : k + 1];
    const Vec e = b - a, ap = a - p;
    const double e2 = e.squaredNorm();
    // The part a + t e, t in [t0, t1], of the edge within reach of p.
    const double half_b = e.dot(ap);
    const double disc = half_b * half_b - e2 * (ap.squaredNorm() - reach * reach);
    if (disc < 0.0)
      continue;
    const double root = std::sqrt(disc);
    const double t0 = std::max(0.0, (-half_b - root) / e2);
    const double t1 = std::min(1.0, (-half_b + root) / e2);
    if (t0 > t1)
      continue;
    const double behind =
        std::min((a + t0 * e - p).dot(nearest.normal), (a + t1 * e - p).dot(nearest.normal));
    const Vec edge_normal = Vec(e.y(), -e.x()) / std::sqrt(e2); // right of a CCW edge
    if (behind >= hidden_below && edge_normal.dot(nearest.normal) >= 0.0)
      continue;
    const double t = std::clamp(-half_b / e2, 0.0, 1.0);
    SurfacePoint s;
    s.point = a + t * e;
    s.distance = (s.point - p).norm();
    s.inside = true;
    if (best && s.distance >= best->distance)
      continue;
    if (t > 0.0 && t < 1.0)
      s.normal = edge_normal;
    else if (s.distance > 1e-12 * std::sqrt(e2))
      s.normal = (s.point - p) / s.distance;
    else
      continue;
    best = s;
  }
  return best;
}

} // namespace dsph::geometry
