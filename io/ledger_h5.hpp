// ledger.h5: the ledger's samples in HDF5, flushed at every append so that h5py or h5dump
// can read the run's history while it goes on.
//
// Layout: the same columns as ledger.csv, one extensible, chunked (256 rows) 1-D float64
// dataset per column, in the root group, named as the column (e.g. "t", "Ps_V",
// "cylinder:Ps_V"), plus a root attribute `columns` (1-D fixed-length strings, NUL-padded)
// listing the column names in order. The writer takes no HDF5 file lock and uses the
// oldest file format, so a reader in another process may open the file while it is held.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace dsph::io {

class LedgerH5 {
public:
  // Creates the file (replacing an old one whole: it is built under a temporary name with
  // AtomicFile, with the initial rows, then renamed and reopened for appending); a
  // restarted run passes the rows it kept. Column names must be unique, non-empty, without
  // '/' or NUL and not "." (std::invalid_argument, as for an initial row of the wrong
  // length); std::runtime_error naming the file when HDF5 fails.
  LedgerH5(std::filesystem::path path, std::vector<std::string> columns,
           const std::vector<std::vector<double>>& initial_rows = {});
  ~LedgerH5(); // closes the file
  LedgerH5(const LedgerH5&) = delete;
  LedgerH5& operator=(const LedgerH5&) = delete;

  // Adds one row and flushes it to the file. The row's size must equal the column count
  // (std::invalid_argument otherwise); std::runtime_error naming the file when HDF5 fails
  // (a later append rewrites the same row).
  void append(const std::vector<double>& row);
  std::size_t rows() const { return rows_; }

private:
  struct Open; // the HDF5 file and datasets
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::size_t rows_ = 0;
  std::unique_ptr<Open> open_;
};

// Reads a ledger.h5 back: the column names in order and the rows. For tests and tools.
// std::runtime_error naming the file if it cannot be read as a ledger.
struct LedgerTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
LedgerTable read_ledger_h5(const std::filesystem::path& path);

} // namespace dsph::io
