// The resolved case.toml written next to the results: every key in schema order,
// defaults filled, units in comments, and the values derived from alternatives.
#pragma once

#include "base/case.hpp"

#include <toml++/toml.h>

#include <string>

namespace dsph::io {

std::string resolved_case_text(const toml::table& table, const Case& c, const std::string& source);

// The resolved text with the real-valued key `path` (e.g. "fluid.p_background") set to
// value, a comment line with `note` above it saying where the value came from.
std::string with_derived_value(const std::string& resolved, const std::string& path, double value,
                               const std::string& note);

} // namespace dsph::io
