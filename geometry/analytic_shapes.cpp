// Circle and ellipse: arc-length parametrisation for equispaced body nodes, and the exact
// nearest point of an ellipse by bisection on its Lagrange multiplier (no polygon error).
#include "shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace dsph::geometry {

namespace {

// Vertices of the fine polygon handed out as the outline of an analytic shape: its chords
// sag by at most 1.2e-6 of the radius, far below any dx a run can afford.
constexpr std::size_t kOutlineVertices = 4096;
// Intervals of the ellipse's arc-length table; each is integrated by 5-point Gauss-Legendre.
constexpr std::size_t kArcIntervals = 8192;

constexpr std::array<double, 5> kGaussNode = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                              0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeight = {0.2369268850561891, 0.4786286704993665,
                                                0.5688888888888889, 0.4786286704993665,
                                                0.2369268850561891};

std::size_t node_count(double perimeter, double dx) {
  return std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(perimeter / dx)));
}

} // namespace

// ---------------------------------------------------------------------------- circle

CircleShape::CircleShape(const Vec& center, double radius) : center_(center), radius_(radius) {
  outline_.reserve(kOutlineVertices);
  for (std::size_t k = 0; k < kOutlineVertices; ++k) {
    const double t = 2.0 * M_PI * static_cast<double>(k) / kOutlineVertices;
    outline_.push_back(center_ + radius_ * Vec(std::cos(t), std::sin(t)));
  }
}

Box CircleShape::bounds() const {
  return {center_ - Vec::Constant(radius_), center_ + Vec::Constant(radius_)};
}

BodyNodes CircleShape::nodes(double dx) const {
  const std::size_t n = node_count(2.0 * M_PI * radius_, dx);
  BodyNodes out;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(n);
    const Vec normal(std::cos(t), std::sin(t));
    out.position.push_back(center_ + radius_ * normal);
    out.normal.push_back(normal);
  }
  return out;
}

SurfacePoint CircleShape::nearest(const Vec& p, std::size_t& /*hint*/) const {
  const Vec v = p - center_;
  const double r = v.norm();
  SurfacePoint s;
  s.normal = r > 0 ? Vec(v / r) : Vec(1.0, 0.0); // the centre: any radius is nearest
  s.point = center_ + radius_ * s.normal;
  s.distance = std::abs(r - radius_);
  s.inside = r < radius_;
  return s;
}

// --------------------------------------------------------------------------- ellipse

EllipseShape::EllipseShape(const Vec& center, const Vec& semi_axes, double angle_deg)
    : place_{center, angle_deg, 1.0}, a_(semi_axes.x()), b_(semi_axes.y()) {
  arc_.resize(kArcIntervals + 1, 0.0);
  const double step = 2.0 * M_PI / kArcIntervals;
  for (std::size_t k = 0; k < kArcIntervals; ++k)
    arc_[k + 1] = arc_[k] + arc_between(k * step, (k + 1) * step);
  outline_ = sample(kOutlineVertices);
}

double EllipseShape::speed(double theta) const {
  return std::hypot(a_ * std::sin(theta), b_ * std::cos(theta));
}

double EllipseShape::arc_between(double t0, double t1) const {
  const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
  double sum = 0;
  for (std::size_t g = 0; g < kGaussNode.size(); ++g)
    sum += kGaussWeight[g] * speed(mid + half * kGaussNode[g]);
  return half * sum;
}

double EllipseShape::theta_at(double s) const {
  const double step = 2.0 * M_PI / kArcIntervals;
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const std::size_t k =
      std::min<std::size_t>(kArcIntervals - 1, std::max<std::ptrdiff_t>(1, it - arc_.begin()) - 1);
  const double t0 = k * step;
  double t = t0 + (s - arc_[k]) / speed(t0);
  // Newton on S(t) - s, S' = speed > 0: converges in a few steps inside one small interval.
  for (int iter = 0; iter < 8; ++iter) {
    const double f = arc_[k] + arc_between(t0, t) - s;
    t -= f / speed(t);
    if (std::abs(f) < 1e-15 * arc_.back())
      break;
  }
  return t;
}

Vec EllipseShape::body_point(double theta) const {
  return Vec(a_ * std::cos(theta), b_ * std::sin(theta));
}

Vec EllipseShape::body_normal(double theta) const {
  // gradient of x^2/a^2 + y^2/b^2 at the point, up to a positive factor
  return Vec(b_ * std::cos(theta), a_ * std::sin(theta)).normalized();
}

std::vector<Vec> EllipseShape::sample(std::size_t n) const {
  std::vector<Vec> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(place_.apply(body_point(theta_at(perimeter() * k / static_cast<double>(n)))));
  return out;
}

Box EllipseShape::bounds() const {
  const double t = place_.angle_deg * M_PI / 180.0;
  const Vec half(std::hypot(a_ * std::cos(t), b_ * std::sin(t)),
                 std::hypot(a_ * std::sin(t), b_ * std::cos(t)));
  return {place_.center - half, place_.center + half};
}

BodyNodes EllipseShape::nodes(double dx) const {
  const std::size_t n = node_count(perimeter(), dx);
  BodyNodes out;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = theta_at(perimeter() * k / static_cast<double>(n));
    out.position.push_back(place_.apply(body_point(t)));
    out.normal.push_back(place_.rotate(body_normal(t)));
  }
  return out;
}

// The nearest point x of the ellipse to y satisfies y - x = lambda grad(x), i.e.
// x_i = e_i^2 y_i / (lambda + e_i^2). With e0 >= e1, y in the first quadrant and
// s = lambda / e1^2, the constraint G(s) = (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 - 1 = 0
// (r0 = e0^2/e1^2, z_i = y_i/e_i) has one root, bracketed by [z1 - 1, |(r0 z0, z1)| - 1]
// (by [z1 - 1, 0] inside the ellipse), and G decreases there: bisection is safe and exact
// to round-off. On the major axis (y1 = 0) the root is explicit.
Vec EllipseShape::nearest_body_point(const Vec& q) const {
  const bool swap = a_ < b_;
  const double e0 = swap ? b_ : a_, e1 = swap ? a_ : b_;
  const double q0 = swap ? q.y() : q.x(), q1 = swap ? q.x() : q.y();
  const double y0 = std::abs(q0), y1 = std::abs(q1);
  double x0 = e0, x1 = 0;
  if (y1 > 0) {
    if (y0 > 0) {
      const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1;
      if (g != 0) {
        const double r0 = (e0 / e1) * (e0 / e1), n0 = r0 * z0;
        double lo = z1 - 1, hi = g < 0 ? 0.0 : std::hypot(n0, z1) - 1, s = lo;
        for (int iter = 0; iter < 200; ++iter) {
          s = 0.5 * (lo + hi);
          if (s == lo || s == hi)
            break;
          const double u = n0 / (s + r0), v = z1 / (s + 1), gs = u * u + v * v - 1;
          if (gs > 0)
            lo = s;
          else if (gs < 0)
            hi = s;
          else
            break;
        }
        x0 = r0 * y0 / (s + r0);
        x1 = y1 / (s + 1);
      } else {
        x0 = y0;
        x1 = y1;
      }
    } else {
      x0 = 0;
      x1 = e1;
    }
  } else {
    const double numer = e0 * y0, denom = e0 * e0 - e1 * e1;
    if (numer < denom) {
      const double xe = numer / denom;
      x0 = e0 * xe;
      x1 = e1 * std::sqrt(std::max(0.0, 1 - xe * xe));
    }
  }
  x0 = std::copysign(x0, q0);
  x1 = std::copysign(x1, q1);
  return swap ? Vec(x1, x0) : Vec(x0, x1);
}

SurfacePoint EllipseShape::nearest(const Vec& p, std::size_t& /*hint*/) const {
  const Vec q = place_.rotate_back(p - place_.center);
  const Vec x = nearest_body_point(q);
  SurfacePoint s;
  s.point = place_.apply(x);
  s.normal = place_.rotate(Vec(x.x() / (a_ * a_), x.y() / (b_ * b_)).normalized());
  s.distance = (q - x).norm();
  s.inside = (q.x() / a_) * (q.x() / a_) + (q.y() / b_) * (q.y() / b_) < 1.0;
  return s;
}

} // namespace dsph::geometry
