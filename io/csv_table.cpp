// CSV rows at full double precision (17 significant digits), so the ledger's
// identities can be checked from the file to round-off.
#include "csv_table.hpp"

#include "base/atomic_file.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dsph::io {

CsvTable::CsvTable(std::filesystem::path path, std::vector<std::string> columns,
                   double flush_interval_s)
    : path_(std::move(path)), columns_(columns.size()), flush_interval_s_(flush_interval_s),
      last_flush_(std::chrono::steady_clock::now()) {
  for (std::size_t k = 0; k < columns.size(); ++k)
    text_ += (k ? "," : "") + columns[k];
  text_ += "\n";
  flush();
}

void CsvTable::append(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw std::logic_error("CSV row has the wrong number of values for " + path_.string());
  char buffer[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.17g", values[k]);
    if (k)
      text_ += ',';
    text_ += buffer;
  }
  text_ += '\n';
  ++rows_;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() >= flush_interval_s_)
    flush();
}

void CsvTable::flush() {
  write_file_atomically(path_.string(), text_);
  last_flush_ = std::chrono::steady_clock::now();
}

CsvRows read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read " + path.string());
  CsvRows table;
  std::string line, field;
  if (!std::getline(in, line))
    throw std::runtime_error(path.string() + " is empty");
  for (std::istringstream header(line); std::getline(header, field, ',');)
    table.columns.push_back(field);
  for (long number = 2; std::getline(in, line); ++number) {
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    std::vector<double> row;
    for (std::istringstream fields(line); std::getline(fields, field, ',');) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (field.empty() || *end != '\0')
        throw std::runtime_error(where + "'" + field + "' is not a number");
      row.push_back(v);
    }
    if (row.size() != table.columns.size())
      throw std::runtime_error(where + std::to_string(row.size()) + " values for " +
                               std::to_string(table.columns.size()) + " columns");
    table.rows.push_back(std::move(row));
  }
  return table;
}

} // namespace dsph::io
