// A solid as the core sees it: a body with a prescribed motion, or the tank walls,
// with its fixed ghost particles in the body frame (geometry/ lays them out).
#pragma once

#include "base/dimension.hpp"
#include "base/domain.hpp"
#include "body_motion.hpp"
#include "free_motion.hpp"

#include <optional>

#include <string>
#include <vector>

namespace dsph {

struct Solid {
  std::string name;                            // body name, or "walls"
  Vec reference_point = Vec::Zero();           // c(0) [m]
  MotionLaw motion;                            // walls: fixed
  FreeMotion free;                             // the degrees of freedom the flow moves
  std::vector<Vec> outline;                    // body frame, CCW (empty for walls)
  std::vector<Vec> node_position, node_normal; // body nodes in the body frame
  // Fixed ghosts in the body frame (world at t = 0 minus reference_point):
  // position r_g, nearest surface point r_s, unit normal n into the fluid, mirror r*.
  std::vector<Vec> ghost_position, surface_point, normal, mirror_node;
  // The side from which the fluid sees each ghost: fluid particle i sees ghost g when
  // (r_i - r_g) . sight_normal[g] > sight_plane[g] (body frame, so the test moves with
  // the body). Empty: the default of GhostParticles::sight_planes for every ghost.
  std::vector<Vec> sight_normal;
  std::vector<double> sight_plane;
  // 1 for a ghost at two faces (a corner, a thin tip: geometry/ splits such a lattice
  // point into one ghost per face); empty: none is.
  std::vector<char> two_faces;
  // The area each ghost stands for, in dx^2 (surface_cells.hpp; empty: 1 for every ghost).
  std::vector<double> ghost_share;
  bool is_walls() const { return outline.empty(); }
};

// The area a closed outline encloses (the shoelace sum; > 0 counter-clockwise) [m^2].
double outline_area(const std::vector<Vec>& outline);

// Whether the world point x lies inside the solid's outline at the given rigid state.
bool inside_outline(const Solid& s, const RigidState& state, const Vec& x);
// The point of the solid's outline nearest to the world point x, in world coordinates.
Vec nearest_point_on_outline(const Solid& s, const RigidState& state, const Vec& x);
// Distance from the world point x to the solid's outline at the given rigid state.
double distance_to_outline(const Solid& s, const RigidState& state, const Vec& x);

// The inside test of one solid at one rigid state for many points: the point's periodic
// image nearest to the body, then the outline's bounding circle about the reference
// point, then the winding number only for the few points within it.
class BodyInterior {
public:
  BodyInterior(const Solid& s, const RigidState& state, const Domain& domain);
  // The image of x nearest to the body, if it lies inside the outline.
  std::optional<Vec> contains(const Vec& x) const;

private:
  const Solid& solid_;
  const RigidState& state_;
  const Domain& domain_;
  Vec centre_;
  double radius2_ = 0.0;
};

} // namespace dsph
