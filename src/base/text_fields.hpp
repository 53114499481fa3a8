// Small helpers for the line-by-line text readers of polygon outlines and motion
// tables: trimming a line, and reading one whole field as a number.
#pragma once

#include <cstdlib>
#include <string>

namespace dsph {

// The line without leading and trailing blanks.
inline std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// The whole field must be a number: "1.5" yes, "1.5m" or "abc" no. Infinity and NaN
// parse; callers refuse them with their own message.
inline bool parse_number(const std::string& field, double& value) {
  const char* begin = field.c_str();
  char* end = nullptr;
  value = std::strtod(begin, &end);
  return end != begin && *end == '\0';
}

} // namespace dsph
