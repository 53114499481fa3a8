// The fixed ghost particles of every solid as one structure of arrays: their body-
// frame layout, and at each stage their world positions and extended fields.
#pragma once

#include "base/dimension.hpp"
#include "base/domain.hpp"
#include "body_motion.hpp"
#include "open_sides/open_boundary.hpp"
#include "solid.hpp"

#include <cstdint>
#include <vector>

namespace dsph {

// What a ghost stands for: a solid's fixed ghost, or a buffer particle of an open side.
enum class OpenGhost : char { none = 0, inflow = 1, outflow = 2 };

struct GhostParticles {
  // The first fixed_count() ghosts are the solids' fixed ghosts (layout, place); the rest
  // are the buffer particles of the open sides (open_buffers.hpp), which place their own
  // at each stage and whose count changes between steps (resize_open).
  // Fixed: the solid of each ghost, and the body-frame layout.
  std::vector<std::int32_t> solid;
  PerAxis<std::vector<double>> body_position, body_normal, body_mirror, body_surface;
  std::vector<double> mirror_distance; // (r* - r_g) . n = twice the depth below the surface
  // The solids' own sight rule (Solid::sight_normal, sight_plane), NaN planes where a
  // solid gives none and sight_planes() puts the default.
  PerAxis<std::vector<double>> body_sight;
  std::vector<double> given_plane;
  std::vector<char> two_faces; // Solid::two_faces, 0 where the solid gives none
  std::vector<double> share;   // Solid::ghost_share, 1 where the solid gives none
  double mass = 0.0;           // rho0 dx^2, as a fluid particle of the lattice: m_g = share mass

  // At the current stage, in the world (positions wrapped into periodic axes).
  PerAxis<std::vector<double>> position, mirror, normal;
  PerAxis<std::vector<double>> sight;       // the sight normal in the world (OtherPoints::normal)
  PerAxis<std::vector<double>> u_B;         // rigid-body velocity at the ghost, u_Bj
  PerAxis<std::vector<double>> offset;      // r_g - c, from the solid's reference point
  std::vector<double> surface_acceleration; // a_B . n at the surface point (eq. 3)
  // Extended fields (section II-A): p_g (eq. 4), rho_g from the state equation,
  // V_g = share m / rho_g, u_g^C for continuity and u_g^V for the viscous term.
  std::vector<double> pressure, density, volume;
  PerAxis<std::vector<double>> u_C, u_V;

  // Of every ghost: OpenGhost::none for the fixed ones. For the outflow's: how their fields
  // follow from the fluid at their mirror nodes (open_boundary.hpp) and p_out [Pa].
  std::vector<OpenGhost> open;
  OutflowTreatment outflow_treatment = OutflowTreatment::characteristic;
  double outflow_pressure = 0.0;

  std::size_t size() const { return solid.size(); }
  std::size_t fixed_count() const { return fixed_; }
  void layout(const std::vector<Solid>& solids, double ghost_mass);
  // Keeps the fixed ghosts and makes room for `count` buffer particles after them (their
  // stage arrays to be written by their placement).
  void resize_open(std::size_t count);
  // The side of each ghost from which the fluid sees it (OtherPoints::plane, with the
  // sight normals as OtherPoints::normal): the solid's own rule where it gives one
  // (geometry/ splits ghosts at corners and thin tips into one per face, each seen
  // from its face's side), else by default fluid
  // particle i sees ghost g when (r_i - r_g) . n_g > d_g - h, d_g the ghost's depth,
  // i.e. when r_i lies less than h behind the tangent at g's surface point. In a body
  // thinner than two kernel supports (the inclined ellipse at D/dx = 16 is 6.4 dx
  // thick), the ghosts that mirror the far side's fluid are then not taken for this
  // side's, which let pressure-side particles into the body; near a flat wall, or a
  // surface whose radius of curvature is not small against h, no pair is dropped.
  // Every fluid particle sees a buffer particle (its plane is the lowest double).
  std::vector<double> sight_planes(double h) const;
  // Carries every fixed ghost rigidly with its solid's state at the stage time.
  void place(const std::vector<Solid>& solids, const std::vector<RigidState>& states,
             const Domain& domain);

private:
  std::size_t fixed_ = 0;
};

} // namespace dsph
