// Case-file loading with toml++: schema check, overrides, defaults, validation.
#include "case_file.hpp"

#include "case_schema.hpp"
#include "default_case.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace dsph::io {

namespace {

class Reader {
public:
  Reader(toml::table table, std::string source, std::set<std::string> overridden)
      : table_(std::move(table)), source_(std::move(source)), overridden_(std::move(overridden)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    std::ostringstream msg;
    msg << where(key) << ": " << what;
    throw InputError(msg.str());
  }

  std::string where(const std::string& key, const toml::node* node = nullptr) const {
    if (overridden_.count(key))
      return "--set " + key;
    std::ostringstream out;
    out << source_;
    if (!node)
      node = table_.at_path(key).node();
    if (node && node->source().begin)
      out << ":" << node->source().begin.line;
    out << ": key '" << key << "'";
    return out.str();
  }

  [[noreturn]] void fail_at(const std::string& key, const toml::node& node,
                            const std::string& what) const {
    throw InputError(where(key, &node) + ": " + what);
  }

  // Refuses keys and sections the schema does not know.
  void check_known_keys(const toml::table& table, const std::string& prefix) const {
    for (const auto& [name, node] : table) {
      const std::string path =
          prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
      if (const toml::table* sub = node.as_table()) {
        bool section = false;
        for (const KeySpec& k : case_schema())
          section = section || std::string(k.path).rfind(path + ".", 0) == 0;
        if (!section)
          fail_at(path, node, "unknown section [" + path + "]");
        check_known_keys(*sub, path);
      } else if (!find_key(path)) {
        fail_at(path, node, "unknown key");
      }
    }
  }

  bool has(const std::string& key) const { return bool(table_.at_path(key)); }

  const toml::node& node(const std::string& key) const {
    const toml::node* n = table_.at_path(key).node();
    if (!n)
      fail(key, "missing required key");
    return *n;
  }

  double real(const std::string& key) const {
    const toml::node& n = node(key);
    if (auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer())) {
      if (!std::isfinite(*v))
        fail(key, "must be a finite number");
      return *v;
    }
    fail(key, "must be " + type_name(KeyType::real));
  }

  long integer(const std::string& key) const {
    const toml::node& n = node(key);
    if (!n.is_integer())
      fail(key, "must be " + type_name(KeyType::integer));
    return static_cast<long>(*n.value<int64_t>());
  }

  bool boolean(const std::string& key) const {
    const toml::node& n = node(key);
    if (!n.is_boolean())
      fail(key, "must be " + type_name(KeyType::boolean));
    return *n.value<bool>();
  }

  std::string text(const std::string& key) const {
    const toml::node& n = node(key);
    if (!n.is_string())
      fail(key, "must be " + type_name(KeyType::text));
    return *n.value<std::string>();
  }

  std::vector<double> numbers(const toml::node& n, const std::string& key, KeyType type) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 2)
      fail(key, "must be " + type_name(type));
    std::vector<double> out;
    for (const toml::node& e : *a) {
      if (!(e.is_floating_point() || e.is_integer()))
        fail(key, "must be " + type_name(type));
      out.push_back(*e.value<double>());
      if (!std::isfinite(out.back()))
        fail(key, "must hold finite numbers");
    }
    return out;
  }

  Vec vec2(const std::string& key) const {
    const auto v = numbers(node(key), key, KeyType::vec2);
    return Vec(v[0], v[1]);
  }

  std::array<Vec, 2> box(const std::string& key) const {
    const toml::array* a = node(key).as_array();
    if (!a || a->size() != 2)
      fail(key, "must be " + type_name(KeyType::box));
    const auto lo = numbers((*a)[0], key, KeyType::box);
    const auto hi = numbers((*a)[1], key, KeyType::box);
    return {Vec(lo[0], lo[1]), Vec(hi[0], hi[1])};
  }

  PerAxis<bool> bool_pair(const std::string& key) const {
    const toml::array* a = node(key).as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_boolean() || !(*a)[1].is_boolean())
      fail(key, "must be " + type_name(KeyType::bool_pair));
    return {*(*a)[0].value<bool>(), *(*a)[1].value<bool>()};
  }

  const toml::table& table() const { return table_; }
  toml::table& table() { return table_; }

private:
  toml::table table_;
  std::string source_;
  std::set<std::string> overridden_;
};

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(msg.str());
  }
}

// Inserts "a.b.c=VALUE" into the table, creating the sections on the way.
std::string apply_override(toml::table& table, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected KEY=VALUE");
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  if (!find_key(key))
    throw InputError("--set " + key + ": unknown key");
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}}; // a bare word is a string
  }
  toml::table* section = &table;
  std::string rest = key;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const std::string name = rest.substr(0, dot);
    if (!section->contains(name))
      section->insert(name, toml::table{});
    section = (*section)[name].as_table();
    if (!section)
      throw InputError("--set " + key + ": '" + name + "' is not a section");
    rest = rest.substr(dot + 1);
  }
  section->insert_or_assign(rest, *parsed.get("v"));
  return key;
}

void fill_defaults(toml::table& table) {
  for (const KeySpec& k : case_schema()) {
    if (!k.default_value || table.at_path(k.path))
      continue;
    const std::string path = k.path;
    const auto dot = path.find('.');
    const std::string section = path.substr(0, dot);
    if (!table.contains(section))
      table.insert(section, toml::table{});
    const toml::table value = toml::parse(std::string("v = ") + k.default_value);
    table[section].as_table()->insert(path.substr(dot + 1), *value.get("v"));
  }
}

InitialFlow initial_flow(const Reader& in) {
  const std::string name = in.text("initial.flow");
  if (name == "rest")
    return InitialFlow::rest;
  if (name == "taylor_green")
    return InitialFlow::taylor_green;
  in.fail("initial.flow", "unknown initial flow '" + name + "' (known: rest, taylor_green)");
}

double alternative(const Reader& in, const std::string& a, const std::string& b) {
  if (in.has(a) && in.has(b))
    in.fail(b, "give either " + a + " or " + b + ", not both");
  if (!in.has(a) && !in.has(b))
    in.fail(a, "missing: give " + a + " or " + b);
  return in.has(a) ? in.real(a) : in.real(b);
}

void require_positive(const Reader& in, const std::string& key, double v) {
  if (!(v > 0.0))
    in.fail(key, "must be positive (got " + std::to_string(v) + ")");
}

Case read_case(const Reader& in) {
  Case c;
  c.name = in.text("case.name");
  c.description = in.text("case.description");
  c.reference.U = in.real("reference.U");
  c.reference.L = in.real("reference.L");
  require_positive(in, "reference.U", c.reference.U);
  require_positive(in, "reference.L", c.reference.L);

  c.fluid.rho0 = in.real("fluid.rho0");
  require_positive(in, "fluid.rho0", c.fluid.rho0);
  const double nu_or_re = alternative(in, "fluid.nu", "fluid.Re");
  if (in.has("fluid.nu")) {
    if (nu_or_re < 0.0)
      in.fail("fluid.nu", "must not be negative");
    c.fluid.nu = nu_or_re;
  } else {
    require_positive(in, "fluid.Re", nu_or_re);
    c.fluid.nu = c.reference.U * c.reference.L / nu_or_re;
  }
  const double c0_or_mach = alternative(in, "fluid.c0", "fluid.mach");
  require_positive(in, in.has("fluid.c0") ? "fluid.c0" : "fluid.mach", c0_or_mach);
  c.fluid.c0 = in.has("fluid.c0") ? c0_or_mach : c.reference.U / c0_or_mach;
  c.fluid.p_background = in.real("fluid.p_background");
  c.fluid.gravity = in.vec2("fluid.gravity");

  const auto box = in.box("domain.box");
  for (int a = 0; a < dim; ++a) {
    c.domain.lo[a] = box[0][a];
    c.domain.hi[a] = box[1][a];
    if (!(box[1][a] > box[0][a]))
      in.fail("domain.box", "upper corner must lie above and right of the lower corner");
  }
  c.domain.periodic = in.bool_pair("domain.periodic");

  const double dx_or_ratio = alternative(in, "resolution.dx", "resolution.D_over_dx");
  const std::string dx_key = in.has("resolution.dx") ? "resolution.dx" : "resolution.D_over_dx";
  require_positive(in, dx_key, dx_or_ratio);
  c.resolution.dx = in.has("resolution.dx") ? dx_or_ratio : c.reference.L / dx_or_ratio;
  c.resolution.h_over_dx = in.real("resolution.h_over_dx");
  if (!(c.resolution.h_over_dx >= 1.0 && c.resolution.h_over_dx <= 4.0))
    in.fail("resolution.h_over_dx", "must lie in [1, 4]");

  c.scheme.delta = in.real("scheme.delta");
  if (!(c.scheme.delta >= 0.0))
    in.fail("scheme.delta", "must not be negative");
  c.scheme.cfl = in.real("scheme.cfl");
  if (!(c.scheme.cfl > 0.0 && c.scheme.cfl <= 3.0))
    in.fail("scheme.cfl", "must lie in (0, 3]: the scheme is unstable beyond (measured)");
  c.scheme.delta_renormalised = in.boolean("scheme.delta_renormalised");

  c.time.end = in.real("time.end");
  require_positive(in, "time.end", c.time.end);
  const long every = in.integer("time.ledger_every_steps");
  if (every < 1)
    in.fail("time.ledger_every_steps", "must be at least 1");
  c.time.ledger_every_steps = static_cast<int>(every);
  c.initial.flow = initial_flow(in);

  for (int a = 0; a < dim; ++a) {
    if (!c.domain.periodic[a]) {
      in.fail("domain.periodic",
              "solid tank walls are not available yet: make every axis periodic");
    }
    const double cells = c.domain.length(a) / c.resolution.dx;
    if (std::abs(cells - std::round(cells)) > 1e-6 * cells)
      in.fail(dx_key, "the periodic box length along " + std::string(a ? "y" : "x") +
                          " must be a whole number of dx (it is " + std::to_string(cells) + ")");
    if (c.domain.length(a) < 3.0 * 2.0 * c.h())
      in.fail("domain.box", "a periodic side must be at least three kernel supports (6h) long");
  }
  return c;
}

std::string format_value(const toml::node& n) {
  std::ostringstream out;
  if (const toml::array* a = n.as_array()) {
    out << "[";
    for (std::size_t k = 0; k < a->size(); ++k)
      out << (k ? ", " : "") << format_value((*a)[k]);
    out << "]";
  } else if (n.is_floating_point() || n.is_integer()) {
    char buffer[32];
    if (n.is_integer())
      std::snprintf(buffer, sizeof buffer, "%lld", static_cast<long long>(*n.value<int64_t>()));
    else
      std::snprintf(buffer, sizeof buffer, "%.17g", *n.value<double>());
    std::string s = buffer;
    if (n.is_floating_point() && s.find_first_of(".eEni") == std::string::npos)
      s += ".0";
    out << s;
  } else if (n.is_boolean()) {
    out << (*n.value<bool>() ? "true" : "false");
  } else {
    out << toml::value<std::string>(*n.value<std::string>());
  }
  return out.str();
}

// The resolved case in schema order, with units and the values derived from
// alternatives (Re, mach, D_over_dx) given as comments.
std::string resolved_text(const toml::table& table, const Case& c, const std::string& source) {
  std::ostringstream out;
  out << "# Resolved case: every key of " << source << " with defaults filled in.\n";
  out << "# Derived: Re = " << (c.fluid.nu > 0 ? c.reference.U * c.reference.L / c.fluid.nu : 0)
      << ", mach = " << c.reference.U / c.fluid.c0
      << ", D_over_dx = " << c.reference.L / c.resolution.dx << ", h = " << c.h() << " m\n";
  std::string section;
  for (const KeySpec& k : case_schema()) {
    std::string path = k.path;
    if (path == "fluid.Re" || path == "fluid.mach" || path == "resolution.D_over_dx")
      continue;
    const auto dot = path.find('.');
    if (path.substr(0, dot) != section) {
      section = path.substr(0, dot);
      out << "\n[" << section << "]\n";
    }
    std::string value;
    if (path == "fluid.nu")
      value = format_value(toml::value<double>(c.fluid.nu));
    else if (path == "fluid.c0")
      value = format_value(toml::value<double>(c.fluid.c0));
    else if (path == "resolution.dx")
      value = format_value(toml::value<double>(c.resolution.dx));
    else
      value = format_value(*table.at_path(path).node());
    out << path.substr(dot + 1) << " = " << value;
    out << "  # " << k.meaning;
    if (*k.unit)
      out << " [" << k.unit << "]";
    out << "\n";
  }
  return out.str();
}

} // namespace

LoadedCase load_case_text(const std::string& text, const std::string& source,
                          const std::filesystem::path& directory,
                          const std::vector<std::string>& overrides) {
  toml::table table = parse_toml(text, source);
  Reader(table, source, {}).check_known_keys(table, "");
  std::set<std::string> overridden;
  for (const std::string& o : overrides)
    overridden.insert(apply_override(table, o));
  Reader checked(std::move(table), source, overridden);
  checked.check_known_keys(checked.table(), "");
  fill_defaults(checked.table());
  LoadedCase loaded;
  loaded.data = read_case(checked);
  loaded.source = source;
  loaded.directory = directory;
  loaded.resolved_toml = resolved_text(checked.table(), loaded.data, source);
  return loaded;
}

LoadedCase load_case(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string() + ": cannot open the case file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return load_case_text(buffer.str(), path.string(), path.parent_path(), overrides);
}

LoadedCase load_default_case(const std::vector<std::string>& overrides) {
  return load_case_text(default_case_toml, "built-in default case (cases/taylor_green.toml)", ".",
                        overrides);
}

} // namespace dsph::io
