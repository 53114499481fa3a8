// The resolved case.toml written next to the results: every key in schema order,
// defaults filled, units in comments, and the values derived from alternatives.
#pragma once

#include "case.hpp"

#include <toml++/toml.h>

#include <string>

namespace dsph::io {

std::string resolved_case_text(const toml::table& table, const Case& c, const std::string& source);

} // namespace dsph::io
