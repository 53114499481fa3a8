// Type checks and locations of case-file values (toml++).
#include "case_reader.hpp"

#include "case_schema.hpp"

#include <cmath>
#include <regex>
#include <sstream>

namespace dsph::io {

std::string schema_path(const std::string& path) {
  static const std::regex index(R"(\[[0-9]+\])");
  return std::regex_replace(path, index, "");
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(msg.str());
  }
}

CaseReader::CaseReader(toml::table table, std::string source, std::set<std::string> overridden)
    : table_(std::move(table)), source_(std::move(source)), overridden_(std::move(overridden)) {}

void CaseReader::fail(const std::string& key, const std::string& what) const {
  throw InputError(where(key) + ": " + what);
}

void CaseReader::fail_at(const std::string& key, const toml::node& node,
                         const std::string& what) const {
  throw InputError(where(key, &node) + ": " + what);
}

std::string CaseReader::where(const std::string& key, const toml::node* node) const {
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

void CaseReader::check_known_keys(const toml::table& table, const std::string& prefix) const {
  for (const auto& [name, node] : table) {
    const std::string path =
        prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    const std::string schema = schema_path(path);
    if (schema == "body" || schema == "probe") {
      const toml::array* bodies = node.as_array();
      if (!bodies || !bodies->is_array_of_tables())
        fail_at(path, node, schema + "s are given as [[" + schema + "]] tables");
      for (std::size_t k = 0; k < bodies->size(); ++k)
        check_known_keys(*(*bodies)[k].as_table(), path + "[" + std::to_string(k) + "]");
    } else if (const toml::table* sub = node.as_table()) {
      bool section = false;
      for (const KeySpec& k : case_schema())
        section = section || std::string(k.path).rfind(schema + ".", 0) == 0;
      if (!section)
        fail_at(path, node, "unknown section [" + path + "]");
      check_known_keys(*sub, path);
    } else if (!find_key(schema)) {
      fail_at(path, node, "unknown key");
    }
  }
}

const toml::node& CaseReader::node(const std::string& key) const {
  const toml::node* n = table_.at_path(key).node();
  if (!n)
    fail(key, "missing required key");
  return *n;
}

double CaseReader::real(const std::string& key) const {
  const toml::node& n = node(key);
  if (!(n.is_floating_point() || n.is_integer()))
    fail(key, "must be " + type_name(KeyType::real));
  const double v = *n.value<double>();
  if (!std::isfinite(v))
    fail(key, "must be a finite number");
  return v;
}

long CaseReader::integer(const std::string& key) const {
  const toml::node& n = node(key);
  if (!n.is_integer())
    fail(key, "must be " + type_name(KeyType::integer));
  return static_cast<long>(*n.value<int64_t>());
}

bool CaseReader::boolean(const std::string& key) const {
  const toml::node& n = node(key);
  if (!n.is_boolean())
    fail(key, "must be " + type_name(KeyType::boolean));
  return *n.value<bool>();
}

std::string CaseReader::text(const std::string& key) const {
  const toml::node& n = node(key);
  if (!n.is_string())
    fail(key, "must be " + type_name(KeyType::text));
  return *n.value<std::string>();
}

std::vector<double> CaseReader::numbers(const toml::node& n, const std::string& key,
                                        int kind) const {
  const KeyType type = static_cast<KeyType>(kind);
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

Vec CaseReader::vec2(const std::string& key) const {
  const auto v = numbers(node(key), key, static_cast<int>(KeyType::vec2));
  return Vec(v[0], v[1]);
}

std::array<Vec, 2> CaseReader::box(const std::string& key) const {
  const toml::array* a = node(key).as_array();
  if (!a || a->size() != 2)
    fail(key, "must be " + type_name(KeyType::box));
  const auto lo = numbers((*a)[0], key, static_cast<int>(KeyType::box));
  const auto hi = numbers((*a)[1], key, static_cast<int>(KeyType::box));
  return {Vec(lo[0], lo[1]), Vec(hi[0], hi[1])};
}

PerAxis<bool> CaseReader::bool_pair(const std::string& key) const {
  const toml::array* a = node(key).as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_boolean() || !(*a)[1].is_boolean())
    fail(key, "must be " + type_name(KeyType::bool_pair));
  return {*(*a)[0].value<bool>(), *(*a)[1].value<bool>()};
}

std::vector<std::string> CaseReader::text_list(const std::string& key) const {
  const toml::array* a = node(key).as_array();
  if (!a)
    fail(key, "must be " + type_name(KeyType::text_list));
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string())
      fail(key, "must be " + type_name(KeyType::text_list));
    out.push_back(*e.value<std::string>());
  }
  return out;
}

std::size_t CaseReader::body_count() const {
  const toml::array* bodies = table_["body"].as_array();
  return bodies ? bodies->size() : 0;
}

std::size_t CaseReader::probe_count() const {
  const toml::array* probes = table_["probe"].as_array();
  return probes ? probes->size() : 0;
}

} // namespace dsph::io
