// Polygon bodies: corners found by turning angle, nodes spread evenly between corners, and
// nearest-point queries through CGAL's AABB tree (3D in CGAL 5.5: segments lie in z = 0).
#include "shape.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>

namespace dsph::geometry {

namespace {

using TreeKernel = CGAL::Simple_cartesian<double>;
using Point3 = TreeKernel::Point_3;
using Segment3 = TreeKernel::Segment_3;
using SegmentIterator = std::vector<Segment3>::const_iterator;
using Primitive = CGAL::AABB_segment_primitive<TreeKernel, SegmentIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<TreeKernel, Primitive>>;

double cross(const Vec& u, const Vec& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// Parameter in [0, 1] of the point of segment (a, b) nearest to p.
double nearest_parameter(const Vec& a, const Vec& b, const Vec& p) {
  const Vec e = b - a;
  return std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
}

} // namespace

struct PolygonShape::SegmentTree {
  std::vector<Segment3> segments;
  Tree tree;
};

PolygonShape::PolygonShape(std::vector<Vec> loop) : loop_(std::move(loop)) {
  const std::size_t n = size();
  edge_normal_.resize(n);
  edge_length_.resize(n);
  vertex_normal_.resize(n);
  corner_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec e = loop_[next(k)] - loop_[k];
    edge_length_[k] = e.norm();
    edge_normal_[k] = Vec(e.y(), -e.x()) / edge_length_[k]; // right of a CCW edge: outward
  }
  const double corner_angle = kCornerAngleDeg * M_PI / 180.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec& before = edge_normal_[prev(k)];
    const Vec& after = edge_normal_[k];
    vertex_normal_[k] = (before + after).normalized();
    corner_[k] = std::abs(std::atan2(cross(before, after), before.dot(after))) > corner_angle;
  }

  tree_ = std::make_unique<SegmentTree>();
  tree_->segments.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec& a = loop_[k];
    const Vec& b = loop_[next(k)];
    tree_->segments.emplace_back(Point3(a.x(), a.y(), 0.0), Point3(b.x(), b.y(), 0.0));
  }
  tree_->tree.insert(tree_->segments.cbegin(), tree_->segments.cend());
  // Built now, and queried only with explicit hints, so that const queries from several
  // threads never trigger CGAL's lazy construction.
  tree_->tree.build();
  tree_->tree.do_not_accelerate_distance_queries();
}

PolygonShape::~PolygonShape() = default;

Box PolygonShape::bounds() const {
  Box b{loop_.front(), loop_.front()};
  for (const Vec& v : loop_) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

Vec PolygonShape::edge_normal_at(std::size_t k, double t) const {
  const Vec& start = corner_[k] ? edge_normal_[k] : vertex_normal_[k];
  const Vec& end = corner_[next(k)] ? edge_normal_[k] : vertex_normal_[next(k)];
  return ((1.0 - t) * start + t * end).normalized();
}

// Section II-A: body nodes equispaced along the outline. Between two consecutive corners
// (arc length L) the nodes sit at L/n intervals with n = round(L/dx), so each corner keeps
// a node and the spacing is dx within a factor 1 +- 1/(2n).
BodyNodes PolygonShape::nodes(double dx) const {
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < size(); ++k)
    if (corner_[k])
      starts.push_back(k);
  if (starts.empty())
    starts.push_back(0); // a smooth loop: start anywhere, at its first vertex

  BodyNodes out;
  for (std::size_t m = 0; m < starts.size(); ++m) {
    const std::size_t first = starts[m];
    const std::size_t last = starts[(m + 1) % starts.size()];
    double length = 0;
    std::size_t k = first;
    do {
      length += edge_length_[k];
      k = next(k);
    } while (k != last);

    const long count = std::max(1L, std::lround(length / dx));
    const double step = length / static_cast<double>(count);
    out.position.push_back(loop_[first]);
    out.normal.push_back(vertex_normal_[first]);
    double walked = 0; // arc length from `first` to the start of edge k
    k = first;
    for (long j = 1; j < count; ++j) {
      const double s = j * step;
      while (walked + edge_length_[k] < s) {
        walked += edge_length_[k];
        k = next(k);
      }
      const double t = std::clamp((s - walked) / edge_length_[k], 0.0, 1.0);
      out.position.push_back(loop_[k] + t * (loop_[next(k)] - loop_[k]));
      out.normal.push_back(edge_normal_at(k, t));
    }
  }
  return out;
}

SurfacePoint PolygonShape::nearest(const Vec& p, std::size_t& hint) const {
  const std::size_t guess_edge = hint < size() ? hint : 0;
  const Vec& ga = loop_[guess_edge];
  const Vec& gb = loop_[next(guess_edge)];
  const Vec g = ga + nearest_parameter(ga, gb, p) * (gb - ga);
  const Tree::Point_and_primitive_id guess(Point3(g.x(), g.y(), 0.0),
                                           tree_->segments.cbegin() + guess_edge);
  const auto best = tree_->tree.closest_point_and_primitive(Point3(p.x(), p.y(), 0.0), guess);
  const std::size_t k = static_cast<std::size_t>(best.second - tree_->segments.cbegin());
  hint = k;

  // The point itself is recomputed here in plain doubles, to know whether it is a vertex.
  const Vec& a = loop_[k];
  const Vec& b = loop_[next(k)];
  const double t = nearest_parameter(a, b, p);
  SurfacePoint s;
  s.point = a + t * (b - a);
  s.distance = (p - s.point).norm();
  if (t > 0.0 && t < 1.0) {
    s.normal = edge_normal_[k];
    s.inside = (p - a).dot(s.normal) < 0.0;
  } else {
    // Nearest to a vertex: the sum of the two edge normals decides the side (the
    // pseudo-normal of Baerentzen and Aanaes), and the normal of the surface seen from p
    // is the direction from the vertex to p (towards the fluid).
    const Vec& pseudo = vertex_normal_[t <= 0.0 ? k : next(k)];
    s.inside = (p - s.point).dot(pseudo) < 0.0;
    const double tiny = 1e-12 * edge_length_[k];
    if (s.distance > tiny)
      s.normal = (s.inside ? Vec(s.point - p) : Vec(p - s.point)) / s.distance;
    else
      s.normal = pseudo;
  }
  return s;
}

} // namespace dsph::geometry
