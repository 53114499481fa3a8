// The Cartesian lattice lo + (i + 1/2) dx (the core's fill_tank uses the very same points)
// and its sorting into fluid and fixed ghosts inside bodies and beyond walls (section II-A).
#pragma once

#include "base/dimension.hpp"
#include "base/domain.hpp"
#include "shape.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace dsph::geometry {

struct Lattice {
  PerAxis<double> lo{};
  double dx = 0;
  PerAxis<long> count{}; // lattice points per axis inside the tank (the fluid candidates)

  // Written as fill_tank writes it, so that both give the same doubles.
  double coordinate(int a, long i) const { return lo[a] + (i + 0.5) * dx; }
  Vec point(long i, long j) const { return Vec(coordinate(0, i), coordinate(1, j)); }
  // Index range of the points with coordinate in [x0, x1] along axis a (up to round-off:
  // callers test each point they visit).
  long first_from(int a, double x0) const {
    return std::lround(std::ceil((x0 - lo[a]) / dx - 0.5));
  }
  long last_upto(int a, double x1) const {
    return std::lround(std::floor((x1 - lo[a]) / dx - 0.5));
  }

  std::size_t size() const { return static_cast<std::size_t>(count[0]) * count[1]; }
  // Row-major, x fastest, as fill_tank orders its particles.
  std::size_t flat(long i, long j) const { return static_cast<std::size_t>(j) * count[0] + i; }
};

// Counts points as fill_tank does (floor(L/dx) per axis). Refuses a tank or spacing that
// makes no lattice, and a periodic axis whose length is not a whole number of dx (the
// lattice would not continue across the periodic sides).
Lattice make_lattice(const Domain& domain, double dx);

// Ghost particles in world coordinates; normal: unit, at the surface point, into the fluid.
struct GhostLayer {
  std::vector<Vec> position, surface_point, normal, mirror_node;
  // Solid::sight_normal and sight_plane: fluid at r sees the ghost when
  // (r - r_g) . sight_normal > sight_plane.
  std::vector<Vec> sight_normal;
  std::vector<double> sight_plane;
  // 1 for each of the two ghosts a point within 2h of two faces is split into.
  std::vector<char> two_faces;

  std::size_t size() const { return position.size(); }
  // The mirror node of Marrone et al. (2011): the reflection of r_g through r_s, where
  // eq. (4) interpolates (p*, u*) and from which it extrapolates p_g along r* - r_s.
  // Seen, as GhostParticles::sight_planes has it by default, from wherever the fluid
  // lies less than h behind the tangent at r_s.
  void add(const Vec& ghost, const Vec& surface, const Vec& unit_normal, double h) {
    add(ghost, surface, unit_normal, unit_normal, (surface - ghost).dot(unit_normal) - h, false);
  }
  // A ghost with its own sight rule, one of a pair at two faces or not.
  void add(const Vec& ghost, const Vec& surface, const Vec& unit_normal, const Vec& sight,
           double plane, bool at_two_faces) {
    two_faces.push_back(at_two_faces ? 1 : 0);
    position.push_back(ghost);
    surface_point.push_back(surface);
    normal.push_back(unit_normal);
    mirror_node.push_back(2.0 * surface - ghost);
    sight_normal.push_back(sight);
    sight_plane.push_back(plane);
  }
  void append(const GhostLayer& o);
};

// The ghosts of one body: the lattice points inside it (or on its surface) down to `depth`
// = 2h below the surface, all its interior points when it is thinner than that. Marks in
// `not_fluid` (one flag per tank lattice point, Lattice::flat) every point inside the body
// or on its surface: the lattice is cut at the surface itself, so that fluid and ghosts
// together fill every kernel support round the body.
//
// A lattice point within 2h of two faces of the surface (at a corner, in a thin tip, at
// an end of small radius) is
// two ghosts at the same place, one mirrored through each face (Shape::second_face; at
// the corner itself the mirror goes through the corner point, Marrone et al. 2011),
// and a fluid particle sees the one whose face it lies further in front of:
// (r - r_A) . n_A > (r - r_B) . n_B, i.e. (r - r_g) . (n_A - n_B) > d_A - d_B with d the
// ghost's distance to each face. Each particle sees exactly one of the two, so the volume
// the pair stands for is counted once, never dropped.
GhostLayer body_ghosts(const Shape& shape, const Lattice& lattice, double depth,
                       std::vector<char>& not_fluid);

// The ghosts beyond the non-periodic walls: the lattice continued past lo and hi, kept
// within `depth` of the tank. Beyond one wall r_s is the foot of the perpendicular (the
// mirror is the exact reflection); beyond two, r_s is the corner and the mirror goes
// through it. Along a periodic axis the layer spans the tank's own lattice points.
GhostLayer wall_ghosts(const Lattice& lattice, const Domain& domain, double depth);

// Nodes on the non-periodic walls, one per lattice column or row, normals into the tank.
BodyNodes wall_nodes(const Lattice& lattice, const Domain& domain);

} // namespace dsph::geometry
