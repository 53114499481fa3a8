// The reference of the case-file keys, generated from the schema (case_schema.hpp):
// what `deltasph keys` prints and docs/case-file.md holds.
#pragma once

#include <string>

namespace dsph::io {

// Markdown: one table a section, each key with its type, default, unit and meaning, in
// schema order.
std::string case_file_reference();

} // namespace dsph::io
