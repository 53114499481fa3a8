// Transport at the walls: the velocity that carries a fluid particle near a solid.
//
// A particle is carried by its transport velocity v_i = u_i + s_i (s_i the shift,
// shifting.hpp; v_i = u_i without shifting) and keeps its fields (u, rho) where it is
// carried to. The continuum's no-penetration condition (u - u_B) . n = 0 at the surface
// holds in the scheme only through the ghosts' pressure and continuity, which act over a
// kernel support: at a tip whose radius is below about 1.5 dx (the paper's ellipse at
// D/dx = 16, a NACA 0012's nose at chord/dx = 40) the resolved flow turns round the tip
// over 2h, and a particle of the first layer was carried straight across the tip's end
// (measured: 0.3-0.6 U into it, 0.5 dx behind the apex, against a shift of 0.2 U out).
//
//   no_penetration: within the layer of depth dx/2 above the surface (where the lattice
//     puts no fluid particle: its first row lies dx/2 above a flat wall), the part of
//     v_i - u_B that goes into the surface is taken out of the transport in proportion
//     to how far the particle is into the layer:
//       v_i <- v_i - (1 - w) min(0, (v_i - u_B) . n) n,   w = clamp(z / (dx/2), 0, 1),
//     with z the particle's height above the surface along its normal n and u_B the
//     body's velocity there. At z >= dx/2, or moving away from the surface, nothing
//     changes; at the surface itself the particle no longer moves into it. The surface
//     is sampled by the ghosts the particle sees: their surface points r_s = r_g + d n_g
//     (d the ghost's depth), the nearest one giving z = (r_i - r_s) . n_g, n_g and u_B.
//     It is not a position correction after the fact: the particle's velocity u, density
//     and every pair force are unchanged; only where it is carried to.
//   fluid: v_i as it is (the paper's scheme).
//
// Energy: like the shift, the correction c_i = v_i - u_i - s_i changes only E_P (the
// particle keeps u and rho), by -m_i g . c_i; it is counted in P_shift with the shift
// (ledger.hpp), so the identity and eq. (21) hold as they did. Zero without gravity.
#pragma once

#include "base/dimension.hpp"
#include "base/named_value.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace dsph {

enum class WallTransport { no_penetration, fluid };

using WallTransportName = NamedValue<WallTransport>;

inline const std::vector<WallTransportName>& wall_transport_laws() {
  static const std::vector<WallTransportName> table = {
      {WallTransport::no_penetration, "no_penetration"},
      {WallTransport::fluid, "fluid"},
  };
  return table;
}

inline const char* wall_transport_name(WallTransport w) {
  return name_of(wall_transport_laws(), w);
}

// The surface point nearest to a fluid particle among those of the ghosts it sees.
struct NearestSurface {
  double distance2 = std::numeric_limits<double>::infinity(); // |r_i - r_s|^2
  double height = 0.0;                                        // (r_i - r_s) . n
  Vec normal = Vec::Zero(), u_B = Vec::Zero();

  // A ghost at r_ig = r_i - r_g below the surface by depth along its unit normal n.
  void consider(const Vec& r_ig, double depth, const Vec& n, const Vec& ghost_u_B) {
    const Vec above = r_ig - depth * n; // r_i - r_s
    const double d2 = above.squaredNorm();
    if (d2 < distance2) {
      distance2 = d2;
      height = above.dot(n);
      normal = n;
      u_B = ghost_u_B;
    }
  }
  bool found() const { return distance2 < std::numeric_limits<double>::infinity(); }
};

// c_i of the no_penetration law for the transport velocity v (above); zero where the
// particle sees no ghost, is above the layer, or is not moving into the surface.
inline Vec no_penetration_correction(const Vec& v, const NearestSurface& s, double layer) {
  if (!s.found() || s.height >= layer)
    return Vec::Zero();
  const double into = (v - s.u_B).dot(s.normal);
  if (into >= 0.0)
    return Vec::Zero();
  const double w = std::clamp(s.height / layer, 0.0, 1.0);
  return (-(1.0 - w) * into) * s.normal;
}

} // namespace dsph
