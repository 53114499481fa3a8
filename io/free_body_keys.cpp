// A free body's keys: its degrees of freedom, mass or density, inertia, springs and dampers,
// gravity.
#include "free_body_keys.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dsph::io {

// A free body's keys in [body.motion] (free_motion.hpp): the degrees of freedom, its mass or
// density, its inertia, springs and dampers, its own gravity. The mass from a density, and an
// inertia not given, come from the outline (geometry/).
void read_free(CaseReader& in, const std::string& p, Case::Body& b) {
  const std::vector<std::string> names = free_dof_names();
  for (const std::string& dof : in.text_list(p + "free")) {
    const auto it = std::find(names.begin(), names.end(), dof);
    if (it == names.end())
      in.fail(p + "free", "unknown degree of freedom '" + dof + "' (known: x, y, rotation)");
    bool& free = b.free.free[static_cast<std::size_t>(it - names.begin())];
    if (free)
      in.fail(p + "free", "'" + dof + "' is given twice");
    free = true;
  }
  const Vec k = in.vec2(p + "stiffness"), c = in.vec2(p + "damping");
  b.free.stiffness = {k[0], k[1], in.real(p + "torsion_stiffness")};
  b.free.damping = {c[0], c[1], in.real(p + "torsion_damping")};
  const bool turns = b.free.free[static_cast<int>(FreeDof::rotation)];
  // The law moves a free degree of freedom only through its spring or damper (the anchor).
  for (int d = 0; d < free_dof_count; ++d) {
    const MotionLaw& m = b.motion;
    const bool moves =
        m.law == MotionLawKind::table
            ? std::any_of(m.table.begin(), m.table.end(),
                          [d](const MotionTableRow& r) {
                            return (d == 0 ? r.ux : d == 1 ? r.uy : r.omega) != 0.0;
                          })
            : m.law != MotionLawKind::fixed && (d < dim ? m.velocity[d] != 0.0 : m.omega != 0.0);
    const bool turning = d == dim && m.law == MotionLawKind::fixed && m.omega != 0.0;
    if (b.free.free[d] && (moves || turning) && b.free.stiffness[d] == 0.0 &&
        b.free.damping[d] == 0.0)
      in.fail(p + "free", "'" + names[d] + "' is free but the law '" + motion_law_name(m.law) +
                              "' prescribes it too; a free degree of freedom follows its law " +
                              "only through a spring or damper (the anchor): give one, or " +
                              "leave the law's " + (d < dim ? "velocity" : "omega") +
                              " along it zero");
  }
  if (!b.free.any()) {
    for (const char* key : {"mass", "density", "inertia", "gravity"})
      if (in.has(p + key))
        in.fail(p + key, "only a free body has one: give body.motion.free (x, y, rotation)");
    return;
  }
  if (in.has(p + "mass") && in.has(p + "density"))
    in.fail(p + "density", "give either " + p + "mass or " + p + "density, not both");
  if (!in.has(p + "mass") && !in.has(p + "density"))
    in.fail(p + "mass", "missing: a free body needs " + p + "mass or " + p + "density");
  if (in.has(p + "mass"))
    b.free.mass = in.real(p + "mass");
  else {
    b.density = in.real(p + "density");
    if (!(std::isfinite(b.density) && b.density > 0))
      in.fail(p + "density", "must be positive and finite");
  }
  b.inertia_given = in.has(p + "inertia");
  if (b.inertia_given) {
    b.free.inertia = in.real(p + "inertia");
    if (!(std::isfinite(b.free.inertia) && b.free.inertia > 0))
      in.fail(p + "inertia", "must be positive and finite");
  }
  b.gravity_given = in.has(p + "gravity");
  if (b.gravity_given)
    b.free.gravity = in.vec2(p + "gravity");
  try {
    FreeMotion f = b.free;
    if (!in.has(p + "mass"))
      f.mass = 1.0; // from the density and the outline, later
    if (turns && !b.inertia_given)
      f.inertia = 1.0;
    check_free_motion(f);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    in.fail(p + what.substr(0, what.find(':')), what.substr(what.find(':') + 2));
  }
}

} // namespace dsph::io
