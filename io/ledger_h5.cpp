// ledger.h5 with the HDF5 C API (layout in ledger_h5.hpp). Each append extends every
// column by one row and flushes, so the file on disk is whole after every append.
#include "ledger_h5.hpp"

#include "base/atomic_file.hpp"
#include "hdf5_support.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

namespace dsph::io {

namespace {

constexpr hsize_t chunk_rows = 256;

using hdf5::Calls;
using hdf5::Handle;
using hdf5::string_type;
using hdf5::write_columns_attribute;

// No file lock, so that a reader in another process (which takes a shared lock) is not
// shut out for the whole run; the HDF5 library default is an exclusive lock while open.
// A failed H5Fclose rather than a lingering file when an object is still open.
Handle file_access(const Calls& calls) {
  Handle access(calls.id(H5Pcreate(H5P_FILE_ACCESS), "creating a property list"), H5Pclose);
  calls.status(H5Pset_file_locking(access.get(), false, true), "turning file locking off");
  calls.status(H5Pset_fclose_degree(access.get(), H5F_CLOSE_SEMI), "setting the close degree");
  return access;
}

void check_columns(const std::vector<std::string>& columns, const std::string& prefix) {
  if (columns.empty())
    throw std::invalid_argument(prefix + "a ledger needs at least one column");
  std::set<std::string> seen;
  for (const std::string& name : columns) {
    if (name.empty() || name == "." || name.find('/') != std::string::npos ||
        name.find('\0') != std::string::npos)
      throw std::invalid_argument(prefix + "column name '" + name +
                                  "' is not allowed (empty, \".\", or with '/' or NUL)");
    if (!seen.insert(name).second)
      throw std::invalid_argument(prefix + "column '" + name + "' appears twice");
  }
}

// The file with its columns and the initial rows, written at `file_name`.
void write_new_ledger(const std::string& file_name, const std::vector<std::string>& columns,
                      const std::vector<std::vector<double>>& rows, const Calls& calls) {
  const Handle access = file_access(calls);
  Handle file(calls.id(H5Fcreate(file_name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()),
                       "creating '" + file_name + "'"),
              H5Fclose);
  write_columns_attribute(file.get(), columns, calls);
  {
    const Handle properties(calls.id(H5Pcreate(H5P_DATASET_CREATE), "creating a property list"),
                            H5Pclose);
    calls.status(H5Pset_chunk(properties.get(), 1, &chunk_rows), "setting the chunk size");
    const hsize_t size = rows.size();
    const hsize_t max_size = H5S_UNLIMITED;
    const Handle space(calls.id(H5Screate_simple(1, &size, &max_size), "creating a dataspace"),
                       H5Sclose);
    std::vector<double> column(rows.size());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const Handle dataset(
          calls.id(H5Dcreate2(file.get(), columns[c].c_str(), H5T_IEEE_F64LE, space.get(),
                              H5P_DEFAULT, properties.get(), H5P_DEFAULT),
                   "creating dataset " + columns[c]),
          H5Dclose);
      if (rows.empty())
        continue;
      for (std::size_t r = 0; r < rows.size(); ++r)
        column[r] = rows[r][c];
      calls.status(
          H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, column.data()),
          "writing dataset " + columns[c]);
    }
  }
  calls.status(file.close(), "closing '" + file_name + "'");
}

std::vector<std::string> read_columns_attribute(hid_t file, const Calls& calls) {
  const Handle attribute(
      calls.id(H5Aopen(file, "columns", H5P_DEFAULT), "opening attribute columns (not a ledger?)"),
      H5Aclose);
  const Handle type(calls.id(H5Aget_type(attribute.get()), "reading the type of columns"),
                    H5Tclose);
  const Handle space(calls.id(H5Aget_space(attribute.get()), "reading the dataspace of columns"),
                     H5Sclose);
  const std::size_t width = H5Tget_size(type.get());
  const htri_t variable = H5Tis_variable_str(type.get());
  hsize_t count = 0;
  if (H5Tget_class(type.get()) != H5T_STRING || variable != 0 || width == 0 ||
      H5Sget_simple_extent_ndims(space.get()) != 1 ||
      H5Sget_simple_extent_dims(space.get(), &count, nullptr) != 1)
    calls.refuse("attribute columns is not a list of fixed-length strings");
  const Handle memory_type = string_type(width, calls);
  std::string names(width * count, '\0');
  calls.status(H5Aread(attribute.get(), memory_type.get(), names.data()),
               "reading attribute columns");
  std::vector<std::string> columns;
  for (std::size_t k = 0; k < count; ++k) {
    std::string name = names.substr(k * width, width);
    name.erase(name.find_last_not_of('\0') + 1);
    columns.push_back(std::move(name));
  }
  return columns;
}

} // namespace

struct LedgerH5::Open {
  explicit Open(Handle opened) : file(std::move(opened)) {}
  Handle file;
  std::vector<Handle> datasets; // in column order; destroyed (closed) before the file
};

LedgerH5::LedgerH5(std::filesystem::path path, std::vector<std::string> columns,
                   const std::vector<std::vector<double>>& initial_rows)
    : path_(std::move(path)), columns_(std::move(columns)), rows_(initial_rows.size()) {
  const std::string prefix = "ledger '" + path_.string() + "': ";
  check_columns(columns_, prefix);
  for (const auto& row : initial_rows)
    if (row.size() != columns_.size())
      throw std::invalid_argument(prefix + "an initial row has " + std::to_string(row.size()) +
                                  " values for " + std::to_string(columns_.size()) + " columns");
  hdf5::silence_errors();
  const Calls calls(prefix);
  {
    AtomicFile atomic(path_.string());
    write_new_ledger(atomic.temporary_path(), columns_, initial_rows, calls);
    atomic.commit();
  }
  const Handle access = file_access(calls);
  auto open =
      std::make_unique<Open>(Handle(calls.id(H5Fopen(path_.c_str(), H5F_ACC_RDWR, access.get()),
                                             "reopening the file for appending"),
                                    H5Fclose));
  for (const std::string& name : columns_)
    open->datasets.emplace_back(
        calls.id(H5Dopen2(open->file.get(), name.c_str(), H5P_DEFAULT), "opening dataset " + name),
        H5Dclose);
  open_ = std::move(open);
}

LedgerH5::~LedgerH5() = default;

void LedgerH5::append(const std::vector<double>& row) {
  const std::string prefix = "ledger '" + path_.string() + "': ";
  if (row.size() != columns_.size())
    throw std::invalid_argument(prefix + "a row has " + std::to_string(row.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  hdf5::silence_errors();
  const Calls calls(prefix);
  const hsize_t index = rows_;
  const hsize_t new_size = rows_ + 1;
  const hsize_t one = 1;
  const Handle memory_space(calls.id(H5Screate_simple(1, &one, nullptr), "creating a dataspace"),
                            H5Sclose);
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const hid_t dataset = open_->datasets[c].get();
    const std::string& name = columns_[c];
    calls.status(H5Dset_extent(dataset, &new_size), "extending dataset " + name);
    const Handle file_space(calls.id(H5Dget_space(dataset), "reading the dataspace of " + name),
                            H5Sclose);
    calls.status(
        H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &index, nullptr, &one, nullptr),
        "selecting a row of " + name);
    calls.status(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                          H5P_DEFAULT, &row[c]),
                 "writing a row of " + name);
  }
  calls.status(H5Fflush(open_->file.get(), H5F_SCOPE_LOCAL), "flushing the file");
  ++rows_;
}

LedgerTable read_ledger_h5(const std::filesystem::path& path) {
  hdf5::silence_errors();
  const Calls calls("cannot read ledger '" + path.string() + "': ");
  // The same access properties as the writer: HDF5 refuses to open a file twice in one
  // process with different file-locking settings.
  const Handle access = file_access(calls);
  const Handle file(
      calls.id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get()), "opening the file"), H5Fclose);
  LedgerTable table;
  table.columns = read_columns_attribute(file.get(), calls);
  std::vector<std::vector<double>> columns;
  for (const std::string& name : table.columns) {
    const Handle dataset(
        calls.id(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), "opening dataset " + name),
        H5Dclose);
    const Handle space(calls.id(H5Dget_space(dataset.get()), "reading the dataspace of " + name),
                       H5Sclose);
    hsize_t size = 0;
    if (H5Sget_simple_extent_ndims(space.get()) != 1 ||
        H5Sget_simple_extent_dims(space.get(), &size, nullptr) != 1)
      calls.refuse("dataset " + name + " is not a 1-D array");
    if (!columns.empty() && size != columns.front().size())
      calls.refuse("dataset " + name + " has " + std::to_string(size) + " rows, " +
                   table.columns.front() + " has " + std::to_string(columns.front().size()));
    std::vector<double> values(size);
    if (size > 0)
      calls.status(
          H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "reading dataset " + name);
    columns.push_back(std::move(values));
  }
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  table.rows.assign(rows, std::vector<double>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (std::size_t r = 0; r < rows; ++r)
      table.rows[r][c] = columns[c][r];
  return table;
}

} // namespace dsph::io
