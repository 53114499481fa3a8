// Body shapes: what the scene builder asks of one (outline, bounds, body nodes, nearest
// surface points) and its three kinds, analytic circle and ellipse, and polygon.
#pragma once

#include "scene.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dsph::geometry {

struct Box {
  Vec lo = Vec::Zero();
  Vec hi = Vec::Zero();
  bool overlaps(const Box& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
};

// The nearest point r_s of the surface to a query point p.
struct SurfacePoint {
  Vec point = Vec::Zero();  // r_s, world
  Vec normal = Vec::Zero(); // unit normal at r_s, out of the body (into the fluid)
  double distance = 0;      // |p - r_s|
  bool inside = false;      // p strictly inside the body
};

struct BodyNodes {
  std::vector<Vec> position; // world
  std::vector<Vec> normal;   // unit, out of the body
};

// Body-frame to world: scale, then rotate by angle_deg, then translate to center.
struct Placement {
  Vec center = Vec::Zero();
  double angle_deg = 0;
  double scale = 1;
  Vec apply(const Vec& body) const;
  Vec rotate(const Vec& v) const;      // the rotation alone
  Vec rotate_back(const Vec& v) const; // its inverse
};

class Shape {
public:
  virtual ~Shape() = default;

  // Closed CCW polygon, world; analytic shapes give a fine polygon on the true curve.
  virtual const std::vector<Vec>& outline() const = 0;
  // Bounding box of the true surface (not only of the outline's vertices).
  virtual Box bounds() const = 0;
  // Body nodes equispaced at about dx along the true surface (section II-A).
  virtual BodyNodes nodes(double dx) const = 0;
  // Nearest surface point of p. Safe to call from several threads at once; `hint` is the
  // caller's own cache (start it at 0) that speeds up queries of neighbouring points.
  virtual SurfacePoint nearest(const Vec& p, std::size_t& hint) const = 0;
  // For a point p inside the body whose nearest surface point is `nearest`: the nearest
  // point of another face within `reach` (= 2h) of p, a face part of which lies more
  // than h behind the tangent at `nearest` or which faces away from it, so that the
  // fluid beside it would not see a ghost at p mirrored through `nearest` (the other
  // side of a corner, of a thin tip, or of an end whose radius is small against h, as
  // the paper's ellipse's). None on a curve whose radius is not small against h. Found
  // on the outline polygon; distance and normal as in nearest(), and where that point is
  // a vertex, the normal is the direction from p to it.
  std::optional<SurfacePoint> second_face(const Vec& p, const SurfacePoint& nearest,
                                          double reach) const;
};

// "body 'wing'" or "polygon file 'wing.poly' (body 'wing')": how messages name a body.
std::string describe(const OutlineSpec& spec);

// Reads and checks the outline the spec describes and places it in the world.
// Throws InputError naming the file or the body.
std::unique_ptr<Shape> make_shape(const OutlineSpec& spec);

// ------------------------------------------------------------------------ the kinds

// Circles and ellipses are handled analytically: nodes equispaced in true arc length, exact
// inside tests and exact nearest points (so ghost normals are the curve's own normals).
class CircleShape final : public Shape {
public:
  CircleShape(const Vec& center, double radius);
  const std::vector<Vec>& outline() const override { return outline_; }
  Box bounds() const override;
  BodyNodes nodes(double dx) const override;
  SurfacePoint nearest(const Vec& p, std::size_t& hint) const override;

private:
  Vec center_;
  double radius_;
  std::vector<Vec> outline_;
};

// x^2/a^2 + y^2/b^2 = 1 in the body frame, placed by center and angle.
class EllipseShape final : public Shape {
public:
  EllipseShape(const Vec& center, const Vec& semi_axes, double angle_deg);
  const std::vector<Vec>& outline() const override { return outline_; }
  Box bounds() const override;
  BodyNodes nodes(double dx) const override;
  SurfacePoint nearest(const Vec& p, std::size_t& hint) const override;

  double perimeter() const { return arc_.back(); }

private:
  // Parameter theta of the point at arc length s from theta = 0 (the +a end).
  double theta_at(double s) const;
  double arc_between(double t0, double t1) const; // arc length, Gauss-Legendre
  double speed(double theta) const;               // |d(x, y)/d theta|
  Vec body_point(double theta) const;             // on the curve, body frame
  Vec body_normal(double theta) const;            // unit outward, body frame
  // Nearest curve point of q (body frame) in the quadrant of q.
  Vec nearest_body_point(const Vec& q) const;
  std::vector<Vec> sample(std::size_t n) const; // n points equispaced in arc length

  Placement place_;
  double a_, b_;
  std::vector<double> arc_; // cumulative arc length at theta_k = 2 pi k / M
  std::vector<Vec> outline_;
};

// Vertices where a polygon outline turns by more than this are corners: they keep a body
// node. Smaller turns are taken as the sampling of a smooth curve (a NACA section, an STL
// cut of a cylinder) and normals are blended across them.
inline constexpr double kCornerAngleDeg = 20.0;

// A body bounded by a polygon (a polygon file or an STL cut): body nodes with a node on
// every corner, and nearest surface points through an AABB tree over its segments.
class PolygonShape final : public Shape {
public:
  // `loop`: closed, simple, CCW, world coordinates (as normalise_outline makes it).
  explicit PolygonShape(std::vector<Vec> loop);
  ~PolygonShape() override;

  const std::vector<Vec>& outline() const override { return loop_; }
  Box bounds() const override;
  BodyNodes nodes(double dx) const override;
  SurfacePoint nearest(const Vec& p, std::size_t& hint) const override;

private:
  std::size_t size() const { return loop_.size(); }
  std::size_t next(std::size_t k) const { return k + 1 == size() ? 0 : k + 1; }
  std::size_t prev(std::size_t k) const { return k == 0 ? size() - 1 : k - 1; }
  // Normal blended along edge k at parameter t, kept to the edge's own normal at corners.
  Vec edge_normal_at(std::size_t k, double t) const;

  std::vector<Vec> loop_;
  std::vector<Vec> edge_normal_;   // unit, outward, of edge k = (v_k, v_k+1)
  std::vector<Vec> vertex_normal_; // unit sum of the two edge normals (pseudo-normal)
  std::vector<double> edge_length_;
  std::vector<bool> corner_;

  struct SegmentTree; // CGAL's AABB tree, kept out of this header
  std::unique_ptr<SegmentTree> tree_;
};

} // namespace dsph::geometry
