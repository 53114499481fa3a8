// A CSV file (ledger.csv, forces.csv): one row per sample. Rows are kept and the whole file is
// rewritten atomically (at most every few seconds, and at the end), so a reader
// never sees half a row.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace dsph::io {

class CsvTable {
public:
  CsvTable(std::filesystem::path path, std::vector<std::string> columns,
           double flush_interval_s = 5.0);
  void append(const std::vector<double>& values);
  void flush();
  std::size_t rows() const { return rows_; }

private:
  std::filesystem::path path_;
  std::size_t columns_;
  std::string text_;
  std::size_t rows_ = 0;
  double flush_interval_s_;
  std::chrono::steady_clock::time_point last_flush_;
};

// The columns and rows of a CSV file as CsvTable writes it (a header line, then numbers);
// std::runtime_error naming the file and line for anything else.
struct CsvRows {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
CsvRows read_csv(const std::filesystem::path& path);

} // namespace dsph::io
