// The public face of geometry/: body outlines and the tank in, plain arrays out (fluid
// lattice, body nodes, fixed ghost particles with mirror nodes). No CGAL type appears here.
#pragma once

#include "base/case.hpp"
#include "base/dimension.hpp"
#include "base/domain.hpp"
#include "base/input_error.hpp"
#include "bodies/body_shape.hpp"
#include "bodies/surface_cells.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace dsph::geometry {

// A refused input: the core's InputError. The message names the file (and the line,
// for polygon text files) or the body it is about, so that the command can print it as
// it is and exit 1.
using dsph::InputError;

// One body outline as a case file describes it (src/bodies/body_shape.hpp).
using OutlineSpec = dsph::BodyShape;

struct SceneSpec {
  Domain domain; // the tank; a non-periodic axis has walls at lo and hi
  double dx = 0; // lattice spacing
  double h = 0;  // smoothing length; ghost layers reach the support 2h
  std::vector<OutlineSpec> bodies;
  // The cells the surfaces cut: the case file's default (build_scene(Case) takes the
  // case's scheme.surface_cells).
  SurfaceCells surface_cells = Case::Scheme{}.surface_cells;
};

// One body, or the tank walls (name "walls", always last, present when any axis is not
// periodic).
//
// Frames: `outline` is in world coordinates at t = 0. Everything else that moves with the
// solid (node_position, ghost_position, surface_point, mirror_node) is in the BODY FRAME,
// i.e. world coordinates at t = 0 minus `reference_point`, so that a moving body carries it
// rigidly: r(t) = c(t) + R(theta(t)) r_body. Normals are directions (unchanged by the shift)
// and rotate with R(theta(t)). For the walls reference_point = (0, 0): body frame = world.
struct Solid {
  std::string name;
  Vec reference_point = Vec::Zero(); // body: its center; walls: (0, 0)
  std::vector<Vec> outline;          // closed CCW polygon, world, t = 0 (empty for walls)

  // Body nodes (section II-A): equispaced at about dx along the outline, a node on every
  // polygon corner; node_normal is unit and points INTO the fluid (out of the body).
  // For the walls: one node per lattice column along each non-periodic wall.
  std::vector<Vec> node_position, node_normal;

  // Fixed ghost particles (section II-A, Marrone et al. 2011): the fluid lattice continued
  // inside the solid down to depth 2h. For each ghost g: surface_point r_s is the nearest
  // point of the surface, normal the unit normal there pointing into the fluid, and
  // mirror_node r* = 2 r_s - r_g the interpolation node in the fluid (eq. 4 uses r* - r_s).
  std::vector<Vec> ghost_position, surface_point, normal, mirror_node;
  // Where the fluid sees each ghost from (dsph::Solid::sight_normal; see body_ghosts).
  std::vector<Vec> sight_normal;
  std::vector<double> sight_plane;
  std::vector<char> two_faces;     // see GhostLayer::two_faces
  std::vector<double> ghost_share; // the area each ghost stands for, in dx^2

  std::size_t ghost_count() const { return ghost_position.size(); }
};

struct Scene {
  std::vector<Vec> fluid;           // lattice points lo + (i + 1/2) dx in the fluid, row by row
  std::vector<double> fluid_volume; // the area each stands for (SurfaceCells), in order
  std::vector<Solid> solids;        // the bodies in the order given, then "walls" if any
};

// Reads, places and checks one outline: at least 3 distinct vertices, simple, made
// counter-clockwise, world coordinates. Circles and ellipses come back as fine polygons
// (vertices on the true curve). Throws InputError.
std::vector<Vec> load_outline(const OutlineSpec& spec);

// Builds the whole initial particle set. Checks that every body lies inside the tank and
// that no two bodies overlap. Throws InputError.
Scene build_scene(const SceneSpec& spec);

} // namespace dsph::geometry
