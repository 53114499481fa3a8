// Outline validation with CGAL's Polygon_2 (exact predicates, inexact constructions) and
// the body-body overlap test; CGAL stays inside this file.
#include "outline.hpp"

#include "shape.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

namespace dsph::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Segment2 = Kernel::Segment_2;

double cross(const Vec& u, const Vec& v) {
  return u.x() * v.y() - u.y() * v.x();
}

std::vector<Point2> to_points(const std::vector<Vec>& v) {
  std::vector<Point2> out;
  out.reserve(v.size());
  for (const Vec& p : v)
    out.emplace_back(p.x(), p.y());
  return out;
}

// Consecutive copies (within `tol`) removed, the closing copy of the first vertex too.
std::vector<Vec> distinct_vertices(const std::vector<Vec>& v, double tol) {
  std::vector<Vec> out;
  for (const Vec& p : v)
    if (out.empty() || (p - out.back()).norm() > tol)
      out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= tol)
    out.pop_back();
  return out;
}

// How many different points the outline visits (a path back and forth visits few).
std::size_t count_distinct(std::vector<Vec> v, double tol) {
  std::sort(v.begin(), v.end(), [](const Vec& p, const Vec& q) {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    bool seen = false;
    for (std::size_t m = k; m-- > 0 && v[k].x() - v[m].x() <= tol;)
      seen = seen || (v[k] - v[m]).norm() <= tol;
    n += seen ? 0 : 1;
  }
  return n;
}

// Vertices where the outline runs straight on (an STL cut gives one wherever the plane
// crosses a diagonal of a flat side) carry no shape; dropping them makes the polygon read
// from a file and the same polygon cut from an STL identical.
std::vector<Vec> without_straight_vertices(std::vector<Vec> v) {
  bool changed = true;
  while (changed && v.size() >= 3) {
    changed = false;
    std::vector<Vec> kept;
    kept.reserve(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec in = v[k] - v[(k + v.size() - 1) % v.size()];
      const Vec out = v[(k + 1) % v.size()] - v[k];
      const bool straight =
          std::abs(cross(in, out)) <= 1e-10 * in.norm() * out.norm() && in.dot(out) > 0;
      if (straight)
        changed = true;
      else
        kept.push_back(v[k]);
    }
    v = std::move(kept);
  }
  return v;
}

Box box_of(const std::vector<Vec>& v) {
  Box b{v.front(), v.front()};
  for (const Vec& p : v) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

} // namespace

std::vector<Vec> normalise_outline(std::vector<Vec> vertices, const std::string& where) {
  if (vertices.empty())
    throw InputError(where + ": the outline has no vertices");
  const Box box = box_of(vertices);
  const double extent = (box.hi - box.lo).maxCoeff();
  const double tol = 1e-12 * extent;
  std::vector<Vec> v = distinct_vertices(vertices, tol);
  const std::size_t distinct = count_distinct(v, tol);
  if (distinct < 3)
    throw InputError(where + ": the outline has only " + std::to_string(distinct) +
                     " distinct vertices; it needs at least 3");
  v = without_straight_vertices(std::move(v));
  if (v.size() < 3)
    throw InputError(where + ": all vertices lie on one straight line, so the outline "
                             "encloses no area");

  const std::vector<Point2> points = to_points(v);
  const CGAL::Polygon_2<Kernel> polygon(points.begin(), points.end());
  if (!polygon.is_simple())
    throw InputError(where + ": the outline is self-intersecting (not a simple polygon, e.g. "
                             "a bow-tie); its edges must not cross or touch");
  if (polygon.orientation() == CGAL::CLOCKWISE)
    std::reverse(v.begin(), v.end());

  const auto first = std::min_element(v.begin(), v.end(), [](const Vec& p, const Vec& q) {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  std::rotate(v.begin(), first, v.end());
  return v;
}

bool outlines_overlap(const std::vector<Vec>& a, const std::vector<Vec>& b) {
  const Box box_a = box_of(a), box_b = box_of(b);
  if (!box_a.overlaps(box_b))
    return false;

  // Only the edges that reach into the other outline's box can cross it.
  auto edges_near = [](const std::vector<Vec>& v, const Box& other) {
    std::vector<std::pair<Box, Segment2>> out;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec& p = v[k];
      const Vec& q = v[(k + 1) % v.size()];
      const Box e{p.cwiseMin(q), p.cwiseMax(q)};
      if (e.overlaps(other))
        out.emplace_back(e, Segment2(Point2(p.x(), p.y()), Point2(q.x(), q.y())));
    }
    return out;
  };
  const auto near_a = edges_near(a, box_b);
  const auto near_b = edges_near(b, box_a);
  for (const auto& [ea, sa] : near_a)
    for (const auto& [eb, sb] : near_b)
      if (ea.overlaps(eb) && CGAL::do_intersect(sa, sb))
        return true;

  // No edges cross: either one outline lies inside the other, or they are apart.
  const std::vector<Point2> pa = to_points(a), pb = to_points(b);
  return CGAL::bounded_side_2(pb.begin(), pb.end(), pa.front(), Kernel()) !=
             CGAL::ON_UNBOUNDED_SIDE ||
         CGAL::bounded_side_2(pa.begin(), pa.end(), pb.front(), Kernel()) !=
             CGAL::ON_UNBOUNDED_SIDE;
}

} // namespace dsph::geometry
