// The case-file reference in Markdown, section by section in schema order.
#include "case_reference.hpp"

#include "case_schema.hpp"

#include <sstream>

namespace dsph::io {

namespace {

// The section a key lives in, as a case file writes its header.
std::string section_of(const std::string& path) {
  if (path.rfind("body.motion.", 0) == 0)
    return "[body.motion]";
  if (path.rfind("body.", 0) == 0)
    return "[[body]]";
  if (path.rfind("probe.", 0) == 0)
    return "[[probe]]";
  return "[" + path.substr(0, path.find('.')) + "]";
}

// A table cell: the pipes of the text escaped.
std::string cell(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '|')
      out += '\\';
    out += ch;
  }
  return out;
}

} // namespace

std::string case_file_reference() {
  std::ostringstream out;
  out << "# The case-file keys\n\n"
         "Generated from the schema (`io/case_schema.cpp`) by `deltasph keys`; do not edit it by\n"
         "hand (the test suite checks that it is current). A case file is TOML; every key below\n"
         "is optional unless its meaning says it is required or gives alternatives (give one of\n"
         "the pair). Any other key is refused, naming it. `deltasph run` writes the resolved "
         "case,\n"
         "every key with its value, to `case.toml` next to the results.\n";
  std::string section;
  for (const KeySpec& k : case_schema()) {
    const std::string path = k.path, here = section_of(path);
    if (here != section) {
      section = here;
      out << "\n## `" << section
          << "`\n\n| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";
    }
    const std::string key = path.substr(path.rfind('.') + 1);
    out << "| `" << key << "` | " << type_name(k.type) << " | "
        << (k.default_value ? "`" + cell(k.default_value) + "`" : std::string("—")) << " | "
        << (*k.unit && std::string(k.unit) != "-" ? k.unit : "") << " | " << cell(k.meaning)
        << " |\n";
  }
  return out.str();
}

} // namespace dsph::io
