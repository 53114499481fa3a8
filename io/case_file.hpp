// Reading a case file (TOML): every key checked against the schema, --set
// overrides applied, defaults filled, values checked, and the resolved case kept
// as TOML text to be written next to the results.
#pragma once

#include "base/case.hpp"
#include "base/input_error.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dsph::io {

struct LoadedCase {
  Case data;
  std::string source;              // the file name, or "built-in default case"
  std::filesystem::path directory; // relative paths in the case are relative to it
  std::string resolved_toml;       // every key, defaults filled, units stated
  // Whether the case (or an override) names fluid.p_background; if not, the command sets
  // the flow's default (dsph::default_background_pressure) with the call below.
  bool background_pressure_given = true;
  std::string background_pressure_why; // the default's rule and figures, when it is one
};

// Sets the background pressure of a case that names none, in the case and in its resolved
// text (with a comment line saying it is the default and why).
void set_default_background_pressure(LoadedCase& loaded, double value, const std::string& why);

// overrides are "dotted.key=VALUE" strings, VALUE in TOML syntax (bare words are
// taken as strings). Throws InputError naming the file, key or override.
// D_over_dx, when given: the resolution as a command computed it (convergence, the
// benchmark), set as resolution.D_over_dx after the overrides, not parsed from a string.
LoadedCase load_case(const std::filesystem::path& path,
                     const std::vector<std::string>& overrides = {},
                     std::optional<double> D_over_dx = std::nullopt);
LoadedCase load_case_text(const std::string& text, const std::string& source,
                          const std::filesystem::path& directory,
                          const std::vector<std::string>& overrides = {});
// The built-in default case of `deltasph run` with no CASE.
LoadedCase load_default_case(const std::vector<std::string>& overrides = {});

} // namespace dsph::io
