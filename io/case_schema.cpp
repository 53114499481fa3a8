// The table of case-file keys (DESIGN.md, "Case files"). Keys with no default are
// either required or one of a pair of alternatives (nu or Re, c0 or mach, dx or
// D_over_dx), checked by the loader.
#include "case_schema.hpp"

namespace dsph::io {

const std::vector<KeySpec>& case_schema() {
  using T = KeyType;
  static const std::vector<KeySpec> schema = {
      {"case.name", T::text, "\"case\"", "", "name of the run"},
      {"case.description", T::text, "\"\"", "", "free text"},
      {"fluid.rho0", T::real, "1.0", "kg/m^3", "reference density"},
      {"fluid.nu", T::real, nullptr, "m^2/s", "kinematic viscosity (or give fluid.Re)"},
      {"fluid.Re", T::real, nullptr, "-", "Reynolds number U L / nu (or give fluid.nu)"},
      {"fluid.c0", T::real, nullptr, "m/s", "numerical speed of sound (or give fluid.mach)"},
      {"fluid.mach", T::real, nullptr, "-", "U / c0 (or give fluid.c0)"},
      {"fluid.p_background", T::real, "0.0", "Pa", "background pressure of the state equation"},
      {"fluid.gravity", T::vec2, "[0.0, 0.0]", "m/s^2", "body force per unit mass"},
      {"reference.U", T::real, "1.0", "m/s", "reference speed for Re, Cd, Cl and tU/L"},
      {"reference.L", T::real, "1.0", "m", "reference length (body diameter D)"},
      {"domain.box", T::box, nullptr, "m", "tank [[x0, y0], [x1, y1]] (required)"},
      {"domain.periodic", T::bool_pair, "[false, false]", "", "periodicity along x and y"},
      {"resolution.dx", T::real, nullptr, "m", "particle spacing (or give D_over_dx)"},
      {"resolution.D_over_dx", T::real, nullptr, "-", "reference.L / dx (or give dx)"},
      {"resolution.h_over_dx", T::real, "2.0", "-", "smoothing length over spacing"},
      {"scheme.delta", T::real, "0.1", "-", "coefficient of the delta-term"},
      {"scheme.cfl", T::real, "1.0", "-", "acoustic Courant number, dt = cfl h / (c0 + U)"},
      {"scheme.delta_renormalised", T::boolean, "true", "",
       "psi_ji with the renormalised density gradients (false: rho_j - rho_i)"},
      {"time.end", T::real, nullptr, "s", "end time (required)"},
      {"time.ledger_every_steps", T::integer, "10", "steps", "ledger sample interval"},
      {"initial.flow", T::text, "\"rest\"", "", "initial flow: rest or taylor_green"},
      // [[body]]: one table per solid body.
      {"body.name", T::text, nullptr, "", "body name (default body<k>), used in ledger columns"},
      {"body.shape", T::text, nullptr, "", "circle, ellipse, polygon or stl (required)"},
      {"body.center", T::vec2, nullptr, "m", "placement of the body-frame origin (required)"},
      {"body.radius", T::real, nullptr, "m", "circle radius"},
      {"body.semi_axes", T::vec2, nullptr, "m", "ellipse semi-axes [a, b]"},
      {"body.file", T::text, nullptr, "", "polygon or STL file, relative to the case file"},
      {"body.angle_deg", T::real, "0.0", "deg", "rotation about center"},
      {"body.scale", T::real, "1.0", "-", "scale of polygon and STL coordinates"},
      {"body.slice_z", T::real, "0.0", "m", "STL: the cutting plane z = slice_z"},
  };
  return schema;
}

const KeySpec* find_key(const std::string& path) {
  for (const KeySpec& k : case_schema())
    if (path == k.path)
      return &k;
  return nullptr;
}

std::string type_name(KeyType type) {
  switch (type) {
  case KeyType::real:
    return "a number";
  case KeyType::integer:
    return "an integer";
  case KeyType::boolean:
    return "true or false";
  case KeyType::text:
    return "a string";
  case KeyType::vec2:
    return "an array of 2 numbers";
  case KeyType::box:
    return "[[x0, y0], [x1, y1]]";
  case KeyType::bool_pair:
    return "an array of 2 booleans";
  }
  return "?";
}

} // namespace dsph::io
