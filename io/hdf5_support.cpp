#include "hdf5_support.hpp"

#include <algorithm>
#include <stdexcept>

namespace dsph::io::hdf5 {

namespace {

// The most specific message on this thread's HDF5 error stack, or "".
std::string reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* error, void* out) -> herr_t {
        if (n == 0 && error->desc)
          *static_cast<std::string*>(out) = error->desc;
        return 0;
      },
      &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason;
}

} // namespace

void silence_errors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

void raise_runtime_error(const std::string& message) {
  throw std::runtime_error(message);
}

void Calls::fail(const std::string& what) const {
  const std::string why = reason();
  refuse(what + (why.empty() ? "" : " (HDF5: " + why + ")"));
}

void Calls::refuse(const std::string& why) const {
  raise_(prefix_ + why);
  raise_runtime_error(prefix_ + why); // for a `raise` that returned
}

Handle string_type(std::size_t size, const Calls& calls) {
  Handle type(calls.id(H5Tcopy(H5T_C_S1), "copying the string type"), H5Tclose);
  calls.status(H5Tset_size(type.get(), std::max<std::size_t>(size, 1)), "sizing a string type");
  calls.status(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "setting a string type's padding");
  return type;
}

void write_columns_attribute(hid_t object, const std::vector<std::string>& columns,
                             const Calls& calls) {
  std::size_t width = 1;
  for (const std::string& name : columns)
    width = std::max(width, name.size());
  std::string names(width * columns.size(), '\0');
  for (std::size_t k = 0; k < columns.size(); ++k)
    names.replace(k * width, columns[k].size(), columns[k]);
  const Handle type = string_type(width, calls);
  const hsize_t count = columns.size();
  const Handle space(calls.id(H5Screate_simple(1, &count, nullptr), "creating a dataspace"),
                     H5Sclose);
  const Handle attribute(
      calls.id(H5Acreate2(object, "columns", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
               "creating attribute columns"),
      H5Aclose);
  calls.status(H5Awrite(attribute.get(), type.get(), names.data()), "writing attribute columns");
}

} // namespace dsph::io::hdf5
