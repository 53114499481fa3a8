// The ghost velocity of the viscous term, u_g^V (section II-A and III-C), chosen by
// name in a case file from the one table below.
#pragma once

#include "base/dimension.hpp"
#include "base/named_value.hpp"

#include <string>
#include <vector>

namespace dsph {

enum class ViscousExtension {
  u0m,           // u_g^V = u_B, the body's velocity at the ghost (section III-C)
  noslip_mirror, // tangential relative velocity reversed, normal kept
  normal_kept,   // normal component of u* unaltered, tangential set to the body's (II-A)
};

using ViscousExtensionName = NamedValue<ViscousExtension>;

inline const std::vector<ViscousExtensionName>& viscous_extensions() {
  static const std::vector<ViscousExtensionName> table = {
      {ViscousExtension::u0m, "u0m"},
      {ViscousExtension::noslip_mirror, "noslip_mirror"},
      {ViscousExtension::normal_kept, "normal_kept"},
  };
  return table;
}

// u_g^V from the interpolated velocity u* at the mirror node, the body velocity u_B at
// the ghost and the unit normal n (into the fluid).
inline Vec viscous_ghost_velocity(ViscousExtension e, const Vec& u_star, const Vec& u_B,
                                  const Vec& n) {
  const Vec relative = u_star - u_B;
  const Vec normal = relative.dot(n) * n;
  switch (e) {
  case ViscousExtension::u0m:
    return u_B;
  case ViscousExtension::noslip_mirror:
    return u_B + normal - (relative - normal);
  case ViscousExtension::normal_kept:
    return u_B + normal;
  }
  return u_B;
}

// u_g^C for the continuity equation: the normal component of u* - u_B mirrored, the
// tangential one unaltered (De Leffe et al. 2011).
inline Vec continuity_ghost_velocity(const Vec& u_star, const Vec& u_B, const Vec& n) {
  const Vec relative = u_star - u_B;
  return u_B + relative - 2.0 * relative.dot(n) * n;
}

// u_g^C at a ghost within 2h of two faces (a corner, a thin tip, an end of small radius:
// geometry/ splits such a point into one ghost per face, each seen from its face's side).
//   body:   u_g^C = u_B, the body's own velocity (the dummy particles of the paper's
//           refs. [12], [13]): the mirror through one face is not the flow's image where
//           the fluid turns round the tip within a kernel support, and with it the fluid
//           crossing a tip between its ghosts saw them move along with itself (no
//           compression, no pressure to stop it). u_B is also the same for both ghosts of
//           a pair, so continuity does not jump where a particle's sight passes from one
//           to the other.
//           The viscous term's u_g^V is u_B there too: mirrored through one face
//           (noslip_mirror) the tangential velocity of a fluid turning round a corner or
//           into a notch is no image of the flow either, and a five-pointed star at
//           D/dx = 20 let a particle 1.96 dx into a notch with its friction drag at 0.011
//           (0.149 with u_B there, none inside; the square's Cd_v 0.080 and 0.104).
//   mirror: the free-slip mirror through the ghost's own face, and u_g^V by the
//           extension, as everywhere else (the paper's scheme, which has no split
//           ghosts of its own).
enum class CornerContinuity { body, mirror };

using CornerContinuityName = NamedValue<CornerContinuity>;

inline const std::vector<CornerContinuityName>& corner_continuity_laws() {
  static const std::vector<CornerContinuityName> table = {
      {CornerContinuity::body, "body"},
      {CornerContinuity::mirror, "mirror"},
  };
  return table;
}

inline const char* corner_continuity_name(CornerContinuity c) {
  return name_of(corner_continuity_laws(), c);
}

} // namespace dsph
