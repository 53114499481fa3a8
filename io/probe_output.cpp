// probes.csv as text, probes.h5 through the HDF5 C API.
#include "probe_output.hpp"

#include "base/atomic_file.hpp"
#include "hdf5_support.hpp"

#include <cstdio>
#include <stdexcept>

namespace dsph::io {

namespace {

using hdf5::Calls;
using hdf5::Handle;

constexpr int kProbe = 1; // the probe's index in a row

std::string csv_text(const std::vector<std::string>& names,
                     const std::vector<std::vector<double>>& rows) {
  std::string text = "t,probe,point,x,y,u,v,p,omega\n";
  char number[32];
  for (const std::vector<double>& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      if (k == kProbe) {
        text += "," + names.at(static_cast<std::size_t>(row[k]));
        continue;
      }
      std::snprintf(number, sizeof number, "%.17g", row[k]);
      text += (k ? "," : "") + std::string(number);
    }
    text += "\n";
  }
  return text;
}

void write_h5(const std::string& file_name, const std::vector<std::string>& names,
              const std::vector<std::vector<double>>& rows, const Calls& calls) {
  Handle file(calls.id(H5Fcreate(file_name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                       "creating '" + file_name + "'"),
              H5Fclose);
  const std::vector<std::string> columns = {"t", "point", "x", "y", "u", "v", "p", "omega"};
  for (std::size_t probe = 0; probe < names.size(); ++probe) {
    std::vector<double> values;
    for (const std::vector<double>& row : rows)
      if (static_cast<std::size_t>(row[kProbe]) == probe)
        for (std::size_t k = 0; k < row.size(); ++k)
          if (k != kProbe)
            values.push_back(row[k]);
    const hsize_t shape[2] = {values.size() / columns.size(), columns.size()};
    const Handle space(calls.id(H5Screate_simple(2, shape, nullptr), "creating a dataspace"),
                       H5Sclose);
    const Handle dataset(calls.id(H5Dcreate2(file.get(), names[probe].c_str(), H5T_IEEE_F64LE,
                                             space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                  "creating dataset " + names[probe]),
                         H5Dclose);
    if (!values.empty())
      calls.status(
          H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "writing dataset " + names[probe]);
    hdf5::write_columns_attribute(dataset.get(), columns, calls);
  }
  calls.status(file.close(), "closing '" + file_name + "'");
}

} // namespace

const std::vector<std::string>& probe_columns() {
  static const std::vector<std::string> columns = {"t", "probe", "point", "x",    "y",
                                                   "u", "v",     "p",     "omega"};
  return columns;
}

void write_probe_files(const std::filesystem::path& out, const std::vector<std::string>& names,
                       const std::vector<std::vector<double>>& rows) {
  if (names.empty())
    return;
  write_file_atomically((out / "probes.csv").string(), csv_text(names, rows));
  hdf5::silence_errors();
  const std::string path = (out / "probes.h5").string();
  const Calls calls("probes '" + path + "': ");
  AtomicFile atomic(path);
  write_h5(atomic.temporary_path(), names, rows, calls);
  atomic.commit();
}

} // namespace dsph::io
