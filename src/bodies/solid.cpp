// Point-in-outline by the winding number, in the body frame.
#include "solid.hpp"

#include <algorithm>
#include <limits>

namespace dsph {

double outline_area(const std::vector<Vec>& outline) {
  double twice = 0.0;
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Vec& a = outline[k];
    const Vec& b = outline[(k + 1) % outline.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

bool inside_outline(const Solid& s, const RigidState& state, const Vec& x) {
  if (s.outline.size() < 3)
    return false;
  const Vec p = rotate(-state.angle, x - s.reference_point - state.position);
  int winding = 0;
  const std::size_t n = s.outline.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec& a = s.outline[k];
    const Vec& b = s.outline[(k + 1) % n];
    const double cross = (b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1]);
    if (a[1] <= p[1]) {
      if (b[1] > p[1] && cross > 0)
        ++winding;
    } else if (b[1] <= p[1] && cross < 0) {
      --winding;
    }
  }
  return winding != 0;
}

Vec nearest_point_on_outline(const Solid& s, const RigidState& state, const Vec& x) {
  const Vec p = rotate(-state.angle, x - s.reference_point - state.position);
  double best = std::numeric_limits<double>::infinity();
  Vec nearest = p;
  const std::size_t n = s.outline.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec& a = s.outline[k];
    const Vec ab = s.outline[(k + 1) % n] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Vec q = a + t * ab;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best) {
      best = d2;
      nearest = q;
    }
  }
  return s.reference_point + state.position + rotate(state.angle, nearest);
}

double distance_to_outline(const Solid& s, const RigidState& state, const Vec& x) {
  return (x - nearest_point_on_outline(s, state, x)).norm();
}

BodyInterior::BodyInterior(const Solid& s, const RigidState& state, const Domain& domain)
    : solid_(s), state_(state), domain_(domain), centre_(s.reference_point + state.position) {
  for (const Vec& v : s.outline)
    radius2_ = std::max(radius2_, v.squaredNorm());
}

std::optional<Vec> BodyInterior::contains(const Vec& x) const {
  Vec w;
  for (int a = 0; a < dim; ++a)
    w[a] = centre_[a] + domain_.displacement(a, domain_.wrap(a, x[a]), domain_.wrap(a, centre_[a]));
  if (solid_.is_walls() || (w - centre_).squaredNorm() > radius2_ ||
      !inside_outline(solid_, state_, w))
    return std::nullopt;
  return w;
}

} // namespace dsph
