// The motion table reader: line by line, so that every refusal names the line, and strict
// about separators, so that a missing value never shifts the columns silently.
#include "motion_table.hpp"

#include "base/input_error.hpp"
#include "base/text_fields.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dsph::io {

namespace {

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// The fields of a line: split at commas, then at blanks. A comma with nothing before it,
// after it, or between it and the next is a missing value ("0,1,,0"), refused rather than
// read as a shorter row. Returns false for such a line.
bool split_fields(const std::string& text, std::vector<std::string>& fields) {
  std::istringstream pieces(text);
  const bool has_comma = text.find(',') != std::string::npos;
  for (std::string piece; std::getline(pieces, piece, ',');) {
    std::istringstream words(piece);
    std::size_t found = 0;
    for (std::string w; words >> w; ++found)
      fields.push_back(w);
    if (has_comma && found == 0)
      return false;
  }
  // getline drops an empty piece after a trailing comma.
  return !(has_comma && text.back() == ',');
}

} // namespace

std::vector<MotionTableRow> read_motion_table(const std::string& path) {
  const std::string file = "motion table '" + path + "'";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(file + ": is a folder, not a file");
  std::ifstream in(path);
  if (!in)
    throw InputError(file + ": cannot open it (" + std::strerror(errno) + ")");

  static const char* const columns[] = {"t", "ux", "uy", "omega"};
  std::vector<MotionTableRow> rows;
  std::string raw;
  long line = 0;
  long previous_line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string text = trimmed(raw.substr(0, raw.find('#')));
    if (text.empty())
      continue;
    const std::string at = file + ", line " + std::to_string(line) + ": ";
    std::vector<std::string> fields;
    if (!split_fields(text, fields))
      throw InputError(at + "an empty field between commas in '" + text + "'");
    if (fields.size() < 3 || fields.size() > 4)
      throw InputError(at + "expected 3 or 4 numbers 't ux uy [omega]' but found " +
                       std::to_string(fields.size()) + " fields in '" + text + "'");
    double value[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (!parse_number(fields[k], value[k]))
        throw InputError(at + columns[k] + ": '" + fields[k] + "' is not a number" +
                         (rows.empty() ? " (a header line must start with '#')" : ""));
      if (!std::isfinite(value[k]))
        throw InputError(at + columns[k] + ": '" + fields[k] + "' is not a finite number");
    }
    const MotionTableRow row{value[0], value[1], value[2], value[3]};
    if (!rows.empty()) {
      const double before = rows.back().t;
      const std::string previous = " (line " + std::to_string(previous_line) + ")";
      if (row.t == before)
        throw InputError(at + "t = " + number(row.t) + " repeats the previous row's t" + previous +
                         "; t must be strictly increasing");
      if (row.t < before)
        throw InputError(at + "t = " + number(row.t) + " is less than the previous row's t = " +
                         number(before) + previous + "; t must be strictly increasing");
    }
    rows.push_back(row);
    previous_line = line;
  }
  if (in.bad())
    throw InputError(file + ": reading failed after line " + std::to_string(line));
  if (rows.empty())
    throw InputError(file + ": the file holds no rows 't ux uy [omega]' (it is empty, or all " +
                     "blank and comment lines)");
  return rows;
}

} // namespace dsph::io
