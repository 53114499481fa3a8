// Typed access to a parsed case table: every value read through here is checked
// for its type, and every refusal names the file and line (or the --set override).
#pragma once

#include "base/dimension.hpp"
#include "base/input_error.hpp"

#include <toml++/toml.h>

#include <array>
#include <set>
#include <string>
#include <vector>

namespace dsph::io {

// "body[2].motion.law" -> "body.motion.law": the schema path of a key.
std::string schema_path(const std::string& path);

toml::table parse_toml(const std::string& text, const std::string& source);

class CaseReader {
public:
  CaseReader(toml::table table, std::string source, std::set<std::string> overridden);

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string where(const std::string& key, const toml::node* node = nullptr) const;

  // Refuses keys and sections the schema does not know; [[body]] and [[probe]] are
  // arrays of tables.
  void check_known_keys() const { check_known_keys(table_, ""); }

  bool has(const std::string& key) const { return bool(table_.at_path(key)); }
  double real(const std::string& key) const;
  long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string text(const std::string& key) const;
  Vec vec2(const std::string& key) const;
  std::array<Vec, 2> box(const std::string& key) const;
  PerAxis<bool> bool_pair(const std::string& key) const;
  std::vector<std::string> text_list(const std::string& key) const;
  // Number of [[body]] and [[probe]] tables.
  std::size_t body_count() const;
  std::size_t probe_count() const;

  const toml::table& table() const { return table_; }
  toml::table& table() { return table_; }

private:
  toml::table table_;
  std::string source_;
  std::set<std::string> overridden_;

  [[noreturn]] void fail_at(const std::string& key, const toml::node& node,
                            const std::string& what) const;
  void check_known_keys(const toml::table& table, const std::string& prefix) const;
  const toml::node& node(const std::string& key) const;
  std::vector<double> numbers(const toml::node& n, const std::string& key, int kind) const;
};

} // namespace dsph::io
