// The table of case-file keys (docs/case-file.md is generated from it). Keys with no default are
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
      {"fluid.p_background", T::real, "0.0", "Pa",
       "background pressure of the state equation; if not given, set from the flow's speeds "
       "to keep the fluid out of tension (deltasph check prints it and why)"},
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
      {"scheme.viscous_operator", T::text, "\"monaghan\"", "",
       "the viscous term's pair operator: monaghan (eq. 2's pi_ij, the paper's and the "
       "default) or morris (Morris, Fox & Zhu 1997, 2 (u_i - u_j) r_ij.grad W / r^2: a "
       "wall's friction right on the lattice; docs/friction.md)"},
      {"scheme.viscous_extension", T::text, "\"noslip_mirror\"", "",
       "ghost velocity of the viscous term: noslip_mirror (the tangential relative velocity "
       "mirrored, the default), u0m (the body's velocity, the paper's) or normal_kept"},
      {"scheme.shifting", T::text, "\"delta_plus\"", "",
       "particle shifting: delta_plus (Sun et al. 2017, the default) or none (the paper's "
       "scheme)"},
      {"scheme.corner_continuity", T::text, "\"body\"", "",
       "continuity's ghost velocity at ghosts within 2h of two faces (corners, thin tips): "
       "body (the body's velocity, the default) or mirror (the free-slip mirror, the paper's)"},
      {"scheme.wall_transport", T::text, "\"no_penetration\"", "",
       "transport velocity within dx/2 of a surface: no_penetration (its motion into the "
       "surface taken out, the default) or fluid (carried as elsewhere, the paper's)"},
      {"scheme.surface_cells", T::text, "\"split\"", "",
       "lattice cells a body's surface cuts: split (the fluid particle and the ghost beside "
       "the surface stand for the fluid's and the body's parts of them, the default) or whole "
       "(each stands for dx^2, the paper's)"},
      // [inflow] and [outflow]: open sides of the tank (src/open_sides/open_boundary.hpp).
      {"inflow.side", T::text, nullptr, "",
       "the open side the fluid comes in through: left, right, bottom or top (no inflow if "
       "absent)"},
      {"inflow.profile", T::text, "\"uniform\"", "",
       "uniform, or parabolic: 4 U s (1 - s), s the place across the side's extent (a "
       "channel's Poiseuille profile)"},
      {"inflow.velocity", T::real, nullptr, "m/s",
       "U, the profile's speed (its maximum U_m for parabolic), into the tank (required)"},
      {"inflow.start", T::text, "\"impulsive\"", "",
       "start law of the speed: impulsive (full from t = 0), ramp or erf (as body.motion's)"},
      {"inflow.t_ramp", T::real, "1.0", "s", "ramp: duration of the start"},
      {"inflow.sigma", T::real, nullptr, "s", "erf: width (default 0.2 L / U)"},
      {"inflow.t0", T::real, nullptr, "s", "erf: centre (default sigma sqrt(ln 1000))"},
      {"outflow.side", T::text, nullptr, "",
       "the open side the fluid leaves through: left, right, bottom or top (no outflow if "
       "absent)"},
      {"outflow.treatment", T::text, "\"characteristic\"", "",
       "fields of the outflow's buffer: characteristic (non-reflecting, the default), "
       "zero_gradient (p and u extrapolated) or pressure (p prescribed)"},
      {"outflow.pressure", T::real, nullptr, "Pa",
       "p_out, the pressure the outflow holds (default fluid.p_background)"},
      {"outflow.relaxation_time", T::real, nullptr, "s",
       "characteristic: time of the running mean of the outflow's reference velocity (default "
       "2 L / c0, L the tank's length across the side)"},
      {"time.end", T::real, nullptr, "s", "end time (required)"},
      {"time.ledger_every_steps", T::integer, "10", "steps", "ledger sample interval"},
      {"time.vtu_every", T::real, nullptr, "s",
       "interval of particles.pvd and body.pvd frames (default end / 20; 0: none)"},
      {"time.png_every", T::real, nullptr, "s", "interval of the PNG pictures (default vtu_every)"},
      {"time.checkpoint_every", T::real, nullptr, "s",
       "interval of checkpoints/checkpoint_<step>.h5 (default end / 4; 0: only at the end)"},
      {"trackers.region", T::box, nullptr, "m",
       "passive Lagrangian trackers seeded in [[x0, y0], [x1, y1]] (none if absent)"},
      {"trackers.spacing", T::real, nullptr, "m", "tracker lattice spacing (default dx)"},
      {"trackers.bands", T::integer, "10", "-", "alternating colour bands, by initial height"},
      {"render.enabled", T::boolean, "true", "", "write PNG pictures and the ledger plots"},
      {"render.size", T::vec2, "[1600, 400]", "pixels", "picture width and height"},
      {"render.fields", T::text_list, "[\"trackers\", \"vorticity\"]", "",
       "pictures drawn: trackers (if the case has any), vorticity, pressure"},
      {"output.vtu_compression", T::text, "\"zlib\"", "",
       "compression of the .vtu frames: zlib (the default; ParaView, VisIt, PyVista and "
       "meshio read it), lz4 (about 6 times faster to write, not read by meshio), lzma or "
       "none"},
      {"analysis.window", T::vec2, nullptr, "s",
       "[t0, t1]: the window of the force statistics in summary.json (default the last half "
       "of the run)"},
      {"analysis.pressure_difference", T::text_list, nullptr, "",
       "two point probes [\"a\", \"b\"]: Delta p = p_a - p_b over the window in summary.json"},
      {"analysis.recirculation", T::text, nullptr, "",
       "a line probe from a body's rear down its wake: the recirculation length, to where u "
       "along it turns positive, at the window's last sample"},
      {"initial.flow", T::text, "\"rest\"", "", "initial flow: rest, taylor_green or hydrostatic"},
      {"initial.velocity", T::vec2, "[0.0, 0.0]", "m/s", "uniform velocity added to the flow"},
      // [[probe]]: one table per probe.
      {"probe.name", T::text, nullptr, "", "probe name (required), in probes.csv and probes.h5"},
      {"probe.point", T::vec2, nullptr, "m", "a point probe at [x, y]"},
      {"probe.line", T::box, nullptr, "m", "a line probe from [x0, y0] to [x1, y1]"},
      {"probe.points", T::integer, nullptr, "-", "line: the number of equispaced points"},
      {"probe.every", T::real, "0.0", "s", "sampling interval (0: at every ledger sample)"},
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
      // [body.motion]: the prescribed rigid motion of each body.
      {"body.motion.law", T::text, "\"fixed\"", "",
       "fixed, ramp, ramp_brake, erf, table or harmonic"},
      {"body.motion.velocity", T::vec2, "[0.0, 0.0]", "m/s", "cruise velocity U"},
      {"body.motion.omega", T::real, "0.0", "rad/s", "cruise angular velocity"},
      {"body.motion.t_ramp", T::real, "1.0", "s", "ramp, ramp_brake: duration of the start"},
      {"body.motion.t_brake_start", T::real, nullptr, "s", "ramp_brake: braking starts"},
      {"body.motion.t_stop", T::real, nullptr, "s", "ramp_brake: at rest from here on"},
      {"body.motion.sigma", T::real, nullptr, "s", "erf: width (default 0.2 L / U)"},
      {"body.motion.t0", T::real, nullptr, "s", "erf: centre (default sigma sqrt(ln 1000))"},
      {"body.motion.file", T::text, nullptr, "", "table: rows t ux uy [omega]"},
      {"body.motion.period", T::real, nullptr, "s", "harmonic: period T of U sin(2 pi t / T)"},
      // A body the flow moves: the degrees of freedom in `free` obey m q'' = F + m g - k (q -
      // a) - c (q' - a'), a the law's value (the anchor); the others follow the law.
      {"body.motion.free", T::text_list, "[]", "",
       "degrees of freedom the flow moves: any of x, y, rotation (the others follow the law)"},
      {"body.motion.mass", T::real, nullptr, "kg/m", "free body: mass per unit span (or density)"},
      {"body.motion.density", T::real, nullptr, "kg/m^3",
       "free body: density of a uniform body (or mass)"},
      {"body.motion.inertia", T::real, nullptr, "kg m",
       "free body: moment of inertia about body.center per unit span (default: the uniform "
       "outline's)"},
      {"body.motion.stiffness", T::vec2, "[0.0, 0.0]", "N/m^2",
       "free body: springs along x and y to the anchor, per unit span"},
      {"body.motion.damping", T::vec2, "[0.0, 0.0]", "N s/m^2",
       "free body: dampers along x and y to the anchor, per unit span"},
      {"body.motion.torsion_stiffness", T::real, "0.0", "N/rad",
       "free body: torsion spring to the anchor's angle, per unit span"},
      {"body.motion.torsion_damping", T::real, "0.0", "N s/rad",
       "free body: torsion damper to the anchor's angle, per unit span"},
      {"body.motion.gravity", T::vec2, nullptr, "m/s^2",
       "free body: the gravity it feels (default fluid.gravity); settling in a closed tank, "
       "g (1 - rho0 / rho_s) with fluid.gravity zero gives its buoyancy exactly"},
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
  case KeyType::text_list:
    return "an array of strings";
  }
  return "?";
}

} // namespace dsph::io
