// Every key a case file may hold: its type, default, unit and meaning. The loader
// refuses any other key, and the resolved case.toml is written in this order.
#pragma once

#include <string>
#include <vector>

namespace dsph::io {

enum class KeyType { real, integer, boolean, text, vec2, box, bool_pair, text_list };

struct KeySpec {
  const char* path; // dotted, e.g. "fluid.nu"
  KeyType type;
  const char* default_value; // TOML literal, or nullptr when the key has no default
  const char* unit;          // shown in the resolved case file
  const char* meaning;
};

const std::vector<KeySpec>& case_schema();
const KeySpec* find_key(const std::string& path);
std::string type_name(KeyType type);

} // namespace dsph::io
