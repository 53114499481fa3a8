// One source of defaults: every default the schema (io/case_schema.cpp) gives a key is
// the default of the struct member the key fills (Case, its bodies, probes and open
// sides), so that a case built in code and one read from a file agree. A key with a
// schema default and no member to compare with fails the test.
#include "base/case.hpp"
#include "io/case_schema.hpp"

#include <catch2/catch.hpp>

#include <toml++/toml.h>

#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <string>

using namespace dsph;
using namespace dsph::io;

namespace {

std::string real(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}
std::string text(const std::string& s) {
  return "\"" + s + "\"";
}
std::string pair(double a, double b) {
  return "[" + real(a) + ", " + real(b) + "]";
}
std::string vec(const Vec& v) {
  return pair(v[0], v[1]);
}
std::string boolean(bool b) {
  return b ? "true" : "false";
}

std::string initial_flow_name(InitialFlow f) {
  return f == InitialFlow::rest           ? "rest"
         : f == InitialFlow::taylor_green ? "taylor_green"
                                          : "hydrostatic";
}

// The struct defaults as TOML literals, by key.
std::map<std::string, std::function<std::string()>> struct_defaults() {
  const Case c;
  const Case::Body b;
  const Case::Probe p;
  const Inflow in;
  const Outflow out;
  return {
      {"case.name", [=] { return text(c.name); }},
      {"case.description", [=] { return text(c.description); }},
      {"fluid.rho0", [=] { return real(c.fluid.rho0); }},
      {"fluid.p_background", [=] { return real(c.fluid.p_background); }},
      {"fluid.gravity", [=] { return vec(c.fluid.gravity); }},
      {"reference.U", [=] { return real(c.reference.U); }},
      {"reference.L", [=] { return real(c.reference.L); }},
      {"domain.periodic",
       [=] {
         return "[" + boolean(c.domain.periodic[0]) + ", " + boolean(c.domain.periodic[1]) + "]";
       }},
      {"resolution.h_over_dx", [=] { return real(c.resolution.h_over_dx); }},
      {"scheme.delta", [=] { return real(c.scheme.delta); }},
      {"scheme.cfl", [=] { return real(c.scheme.cfl); }},
      {"scheme.delta_renormalised", [=] { return boolean(c.scheme.delta_renormalised); }},
      {"scheme.viscous_operator",
       [=] { return text(name_of(viscous_operators(), c.scheme.viscous_operator)); }},
      {"scheme.viscous_extension",
       [=] { return text(name_of(viscous_extensions(), c.scheme.viscous_extension)); }},
      {"scheme.shifting", [=] { return text(name_of(shifting_laws(), c.scheme.shifting)); }},
      {"scheme.corner_continuity",
       [=] { return text(name_of(corner_continuity_laws(), c.scheme.corner_continuity)); }},
      {"scheme.wall_transport",
       [=] { return text(name_of(wall_transport_laws(), c.scheme.wall_transport)); }},
      {"scheme.surface_cells",
       [=] { return text(name_of(surface_cells_laws(), c.scheme.surface_cells)); }},
      {"inflow.profile", [=] { return text(name_of(inflow_profiles(), in.profile)); }},
      {"inflow.start", [=] { return text(name_of(inflow_starts(), in.start)); }},
      {"inflow.t_ramp", [=] { return real(in.start_law.t_ramp); }},
      {"outflow.treatment", [=] { return text(name_of(outflow_treatments(), out.treatment)); }},
      {"time.ledger_every_steps", [=] { return std::to_string(c.time.ledger_every_steps); }},
      {"trackers.bands", [=] { return std::to_string(c.trackers.bands); }},
      {"render.enabled", [=] { return boolean(c.render.enabled); }},
      {"output.vtu_compression",
       [=] { return text(name_of(vtu_compressions(), c.output.vtu_compression)); }},
      {"render.size", [=] { return pair(c.render.width, c.render.height); }},
      {"render.fields",
       [=] {
         std::string s = "[";
         for (std::size_t k = 0; k < c.render.fields.size(); ++k)
           s += (k ? ", " : "") + text(c.render.fields[k]);
         return s + "]";
       }},
      {"initial.flow", [=] { return text(initial_flow_name(c.initial.flow)); }},
      {"initial.velocity", [=] { return vec(c.initial.velocity); }},
      {"probe.every", [=] { return real(p.every); }},
      {"body.angle_deg", [=] { return real(b.shape.angle_deg); }},
      {"body.scale", [=] { return real(b.shape.scale); }},
      {"body.slice_z", [=] { return real(b.shape.slice_z); }},
      {"body.motion.law", [=] { return text(motion_law_name(b.motion.law)); }},
      {"body.motion.velocity", [=] { return vec(b.motion.velocity); }},
      {"body.motion.omega", [=] { return real(b.motion.omega); }},
      {"body.motion.t_ramp", [=] { return real(b.motion.t_ramp); }},
      {"body.motion.free",
       [=] {
         std::string s = "[";
         for (int d = 0; d < free_dof_count; ++d)
           if (b.free.free[d])
             s += (s.size() > 1 ? ", " : "") + text(free_dof_names()[d]);
         return s + "]";
       }},
      {"body.motion.stiffness", [=] { return vec(Vec(b.free.stiffness[0], b.free.stiffness[1])); }},
      {"body.motion.damping", [=] { return vec(Vec(b.free.damping[0], b.free.damping[1])); }},
      {"body.motion.torsion_stiffness", [=] { return real(b.free.stiffness[2]); }},
      {"body.motion.torsion_damping", [=] { return real(b.free.damping[2]); }},
  };
}

// A TOML literal's value, numbers as doubles, for comparing 1 with 1.0.
std::string normalised(const std::string& literal) {
  const toml::table t = toml::parse("v = " + literal);
  std::ostringstream out;
  const std::function<void(const toml::node&)> put = [&](const toml::node& n) {
    if (const toml::array* a = n.as_array()) {
      out << "[";
      for (const toml::node& e : *a) {
        put(e);
        out << ",";
      }
      out << "]";
    } else if (n.is_number()) {
      out << real(n.value<double>().value());
    } else if (n.is_boolean()) {
      out << (n.value<bool>().value() ? "true" : "false");
    } else {
      out << "'" << n.value<std::string>().value() << "'";
    }
  };
  put(*t.get("v"));
  return out.str();
}

} // namespace

TEST_CASE("Every default the schema gives a key is its struct member's default") {
  const auto defaults = struct_defaults();
  int compared = 0;
  for (const KeySpec& k : case_schema()) {
    if (!k.default_value)
      continue;
    INFO("key " << k.path << ": schema default " << k.default_value);
    const auto found = defaults.find(k.path);
    REQUIRE(found != defaults.end()); // a new key with a default: compare it here
    const std::string member = found->second();
    INFO("struct default " << member);
    CHECK(normalised(member) == normalised(k.default_value));
    ++compared;
  }
  CHECK(compared == static_cast<int>(defaults.size())); // none compared that has no default
}
