// Writing and reading checkpoint.h5 with the HDF5 C API (layout in checkpoint_file.hpp).
// Every HDF5 call is checked, and every value checksummed, so that a damaged file is an
// exception naming the file and the reason, never a crash or a silently different restart.
#include "checkpoint_file.hpp"

#include "base/atomic_file.hpp"
#include "hdf5_support.hpp"

#include <algorithm>
#include <cstring>
#include <system_error>
#include <type_traits>
#include <utility>

namespace dsph::io {

namespace {

constexpr const char* format_name = "deltasph checkpoint";
constexpr int current_format_version = 1;
constexpr const char* checksum_attribute = "fnv1a64";

// 64-bit FNV-1a over bytes fed in order.
class Fnv1a64 {
public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k)
      hash_ = (hash_ ^ bytes[k]) * 0x100000001b3ULL;
  }
  void add_little_endian(std::uint64_t bits) {
    for (int k = 0; k < 8; ++k) {
      const auto byte = static_cast<unsigned char>(bits >> (8 * k));
      add(&byte, 1);
    }
  }
  std::uint64_t value() const { return hash_; }

private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

// The hash of 8-byte numbers as stored in the file, whatever the machine's byte order.
template <class T> std::uint64_t checksum(const T* values, std::size_t count) {
  static_assert(sizeof(T) == 8);
  Fnv1a64 hash;
  for (std::size_t k = 0; k < count; ++k) {
    std::uint64_t bits;
    std::memcpy(&bits, &values[k], sizeof bits);
    hash.add_little_endian(bits);
  }
  return hash.value();
}

std::uint64_t checksum(const std::string& text) {
  Fnv1a64 hash;
  hash.add(text.data(), text.size());
  return hash.value();
}

void add_to_contents(Fnv1a64& contents, const std::string& path, std::uint64_t sum) {
  contents.add(path.data(), path.size() + 1); // with the terminating NUL
  contents.add_little_endian(sum);
}

using hdf5::Calls;
using hdf5::Handle;
using hdf5::string_type;

// Reading refuses with a CheckpointError, writing with a std::runtime_error.
[[noreturn]] void raise_checkpoint_error(const std::string& message) {
  throw CheckpointError(message);
}

Handle scalar_space(const Calls& calls) {
  return Handle(calls.id(H5Screate(H5S_SCALAR), "creating a scalar dataspace"), H5Sclose);
}

// ---- writing ----------------------------------------------------------------------------

void write_attribute(hid_t object, const char* name, hid_t file_type, hid_t memory_type,
                     const void* value, const std::string& where, const Calls& calls) {
  const Handle space = scalar_space(calls);
  const std::string what = std::string("attribute ") + name + " of " + where;
  const Handle attribute(
      calls.id(H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
               "creating " + what),
      H5Aclose);
  calls.status(H5Awrite(attribute.get(), memory_type, value), "writing " + what);
}

void write_string_attribute(hid_t object, const char* name, const std::string& text,
                            const std::string& where, const Calls& calls) {
  const Handle type = string_type(text.size(), calls);
  write_attribute(object, name, type.get(), type.get(), text.c_str(), where, calls);
}

// One dataset with its checksum attribute, entered in the table of contents. `data` may be
// null for an empty array.
void write_dataset(hid_t group, const std::string& name, const std::string& path, hid_t file_type,
                   hid_t memory_type, hid_t space, const void* data, std::uint64_t sum,
                   Fnv1a64& contents, const Calls& calls) {
  const Handle dataset(calls.id(H5Dcreate2(group, name.c_str(), file_type, space, H5P_DEFAULT,
                                           H5P_DEFAULT, H5P_DEFAULT),
                                "creating dataset " + path),
                       H5Dclose);
  if (data)
    calls.status(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                 "writing dataset " + path);
  write_attribute(dataset.get(), checksum_attribute, H5T_STD_U64LE, H5T_NATIVE_UINT64, &sum,
                  "dataset " + path, calls);
  add_to_contents(contents, path, sum);
}

void write_text(hid_t group, const std::string& name, const std::string& path,
                const std::string& text, Fnv1a64& contents, const Calls& calls) {
  const Handle type = string_type(text.size(), calls);
  const Handle space = scalar_space(calls);
  // An empty text is stored as one NUL byte: HDF5 has no zero-length fixed string.
  write_dataset(group, name, path, type.get(), type.get(), space.get(), text.c_str(),
                checksum(text), contents, calls);
}

template <class T>
void write_arrays(hid_t file, const std::string& group_name,
                  const std::map<std::string, std::vector<T>>& arrays, hid_t file_type,
                  hid_t memory_type, Fnv1a64& contents, const Calls& calls) {
  const Handle group(
      calls.id(H5Gcreate2(file, group_name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               "creating group " + group_name),
      H5Gclose);
  for (const auto& [name, values] : arrays) {
    const std::string path = group_name + "/" + name;
    const hsize_t size = values.size();
    const Handle space(
        calls.id(H5Screate_simple(1, &size, nullptr), "creating the dataspace of " + path),
        H5Sclose);
    write_dataset(group.get(), name, path, file_type, memory_type, space.get(),
                  values.empty() ? nullptr : values.data(), checksum(values.data(), values.size()),
                  contents, calls);
  }
}

template <class T>
void write_scalars(hid_t file, const std::string& group_name,
                   const std::map<std::string, T>& values, hid_t file_type, hid_t memory_type,
                   Fnv1a64& contents, const Calls& calls) {
  const Handle group(
      calls.id(H5Gcreate2(file, group_name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               "creating group " + group_name),
      H5Gclose);
  const Handle space = scalar_space(calls);
  for (const auto& [name, value] : values)
    write_dataset(group.get(), name, group_name + "/" + name, file_type, memory_type, space.get(),
                  &value, checksum(&value, 1), contents, calls);
}

void write_contents(hid_t file, const CheckpointRecord& record, const Calls& calls) {
  write_string_attribute(file, "format", format_name, "/", calls);
  write_attribute(file, "format_version", H5T_STD_I32LE, H5T_NATIVE_INT, &current_format_version,
                  "/", calls);
  Fnv1a64 contents;
  write_text(file, "case_toml", "/case_toml", record.case_toml, contents, calls);
  write_arrays(file, "/arrays", record.arrays, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, contents, calls);
  write_arrays(file, "/integer_arrays", record.integer_arrays, H5T_STD_I64LE, H5T_NATIVE_INT64,
               contents, calls);
  write_scalars(file, "/scalars", record.scalars, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, contents,
                calls);
  write_scalars(file, "/integers", record.integers, H5T_STD_I64LE, H5T_NATIVE_INT64, contents,
                calls);
  {
    const Handle group(calls.id(H5Gcreate2(file, "/texts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                "creating group /texts"),
                       H5Gclose);
    for (const auto& [name, text] : record.texts)
      write_text(group.get(), name, "/texts/" + name, text, contents, calls);
  }
  const std::uint64_t sum = contents.value();
  write_attribute(file, "contents_fnv1a64", H5T_STD_U64LE, H5T_NATIVE_UINT64, &sum, "/", calls);
}

bool is_name_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == ':' || c == '.';
}

template <class Map>
void check_names(const Map& values, const char* kind, const std::string& prefix) {
  for (const auto& entry : values) {
    const std::string& name = entry.first;
    if (name.empty() || name == "." || name == ".." ||
        !std::all_of(name.begin(), name.end(), is_name_character))
      throw std::invalid_argument(prefix + kind + " name '" + name +
                                  "' is not allowed (letters, digits, '_', ':' and '.' only)");
  }
}

void check_text(const std::string& text, const std::string& what, const std::string& prefix) {
  if (text.find('\0') != std::string::npos)
    throw std::invalid_argument(prefix + what + " contains a NUL byte");
}

void check_record(const CheckpointRecord& record, const std::string& prefix) {
  check_names(record.arrays, "array", prefix);
  check_names(record.integer_arrays, "integer array", prefix);
  check_names(record.scalars, "scalar", prefix);
  check_names(record.integers, "integer", prefix);
  check_names(record.texts, "text", prefix);
  check_text(record.case_toml, "the case text", prefix);
  for (const auto& [name, text] : record.texts)
    check_text(text, "text '" + name + "'", prefix);
}

// ---- reading ----------------------------------------------------------------------------

struct Reader {
  Calls calls;
  std::uintmax_t file_size; // no value in the file can be larger: bounds every allocation

  [[noreturn]] void damaged(const std::string& what) const {
    calls.refuse(what + " is damaged (checksum mismatch)");
  }
};

std::uint64_t read_checksum(hid_t dataset, const std::string& path, const Reader& reader) {
  const std::string what = std::string("attribute ") + checksum_attribute + " of " + path;
  const Handle attribute(
      reader.calls.id(H5Aopen(dataset, checksum_attribute, H5P_DEFAULT), "opening " + what),
      H5Aclose);
  std::uint64_t sum = 0;
  reader.calls.status(H5Aread(attribute.get(), H5T_NATIVE_UINT64, &sum), "reading " + what);
  return sum;
}

// A scalar fixed-length string, from a dataset or an attribute, without its NUL padding.
std::string read_string(hid_t object, bool is_attribute, const std::string& what,
                        const Reader& reader) {
  const Calls& calls = reader.calls;
  const Handle type(calls.id(is_attribute ? H5Aget_type(object) : H5Dget_type(object),
                             "reading the type of " + what),
                    H5Tclose);
  const Handle space(calls.id(is_attribute ? H5Aget_space(object) : H5Dget_space(object),
                              "reading the dataspace of " + what),
                     H5Sclose);
  const std::size_t size = H5Tget_size(type.get());
  if (H5Tget_class(type.get()) != H5T_STRING ||
      calls.status(H5Tis_variable_str(type.get()), "reading the type of " + what) != 0 ||
      H5Sget_simple_extent_type(space.get()) != H5S_SCALAR || size == 0 || size > reader.file_size)
    calls.refuse(what + " is not a fixed-length string");
  const Handle memory_type = string_type(size, calls);
  std::string text(size, '\0');
  calls.status(is_attribute
                   ? H5Aread(object, memory_type.get(), text.data())
                   : H5Dread(object, memory_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()),
               "reading " + what);
  text.erase(text.find_last_not_of('\0') + 1);
  return text;
}

std::string read_text(hid_t group, const std::string& name, const std::string& path,
                      Fnv1a64& contents, const Reader& reader) {
  const Handle dataset(
      reader.calls.id(H5Dopen2(group, name.c_str(), H5P_DEFAULT), "opening dataset " + path),
      H5Dclose);
  std::string text = read_string(dataset.get(), false, "dataset " + path, reader);
  const std::uint64_t sum = read_checksum(dataset.get(), path, reader);
  if (checksum(text) != sum)
    reader.damaged("dataset " + path);
  add_to_contents(contents, path, sum);
  return text;
}

// A dataset of 8-byte numbers: 1-D for an array, scalar otherwise. The file's type must be
// the one written (class, size, sign), so that HDF5 never converts silently.
template <class T>
std::vector<T> read_numbers(hid_t group, const std::string& name, const std::string& path,
                            bool scalar, Fnv1a64& contents, const Reader& reader) {
  constexpr bool is_float = std::is_floating_point_v<T>;
  const Calls& calls = reader.calls;
  const Handle dataset(
      calls.id(H5Dopen2(group, name.c_str(), H5P_DEFAULT), "opening dataset " + path), H5Dclose);
  const Handle type(calls.id(H5Dget_type(dataset.get()), "reading the type of " + path), H5Tclose);
  const bool right_type = H5Tget_class(type.get()) == (is_float ? H5T_FLOAT : H5T_INTEGER) &&
                          H5Tget_size(type.get()) == sizeof(T) &&
                          (is_float || H5Tget_sign(type.get()) == H5T_SGN_2);
  if (!right_type)
    calls.refuse("dataset " + path + " does not hold " +
                 (is_float ? "64-bit floats" : "64-bit signed integers"));
  const Handle space(calls.id(H5Dget_space(dataset.get()), "reading the dataspace of " + path),
                     H5Sclose);
  hsize_t count = 1;
  if (scalar) {
    if (H5Sget_simple_extent_type(space.get()) != H5S_SCALAR)
      calls.refuse("dataset " + path + " is not a single value");
  } else {
    if (H5Sget_simple_extent_type(space.get()) != H5S_SIMPLE ||
        H5Sget_simple_extent_ndims(space.get()) != 1)
      calls.refuse("dataset " + path + " is not a 1-D array");
    calls.status(H5Sget_simple_extent_dims(space.get(), &count, nullptr),
                 "reading the size of " + path);
    if (count > reader.file_size / sizeof(T))
      reader.damaged("dataset " + path);
  }
  std::vector<T> values(count);
  const hid_t memory_type = is_float ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
  if (count > 0)
    calls.status(H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                 "reading dataset " + path);
  const std::uint64_t sum = read_checksum(dataset.get(), path, reader);
  if (checksum(values.data(), values.size()) != sum)
    reader.damaged("dataset " + path);
  add_to_contents(contents, path, sum);
  return values;
}

// The group's link names in HDF5's name order (the order is the same as std::map's).
std::vector<std::string> names_in(hid_t group, const std::string& group_name,
                                  const Reader& reader) {
  H5G_info_t info;
  reader.calls.status(H5Gget_info(group, &info), "listing group " + group_name);
  if (info.nlinks > reader.file_size)
    reader.damaged("group " + group_name);
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const std::string what = "reading a name in group " + group_name;
    const ssize_t length =
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (length < 0 || static_cast<std::uintmax_t>(length) > reader.file_size)
      reader.calls.fail(what + " failed");
    std::vector<char> name(static_cast<std::size_t>(length) + 1);
    if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(),
                           H5P_DEFAULT) != length)
      reader.calls.fail(what + " failed");
    names.emplace_back(name.data(), static_cast<std::size_t>(length));
  }
  return names;
}

// Calls read(group, name, path) for each dataset in the group.
template <class Read>
void read_group(hid_t file, const std::string& group_name, const Reader& reader, Read read) {
  const Handle group(reader.calls.id(H5Gopen2(file, group_name.c_str(), H5P_DEFAULT),
                                     "opening group " + group_name),
                     H5Gclose);
  for (const std::string& name : names_in(group.get(), group_name, reader))
    read(group.get(), name, group_name + "/" + name);
}

void check_format(hid_t file, const Reader& reader) {
  const Calls& calls = reader.calls;
  const char* not_ours = "not a deltasph checkpoint (no format attribute \"deltasph checkpoint\")";
  if (calls.status(H5Aexists(file, "format"), "looking for the format attribute") == 0)
    calls.refuse(not_ours);
  {
    const Handle attribute(
        calls.id(H5Aopen(file, "format", H5P_DEFAULT), "opening attribute format"), H5Aclose);
    std::string format;
    try {
      format = read_string(attribute.get(), true, "attribute format", reader);
    } catch (const CheckpointError&) {
      calls.refuse(not_ours);
    }
    if (format != format_name)
      calls.refuse(not_ours);
  }
  if (calls.status(H5Aexists(file, "format_version"), "looking for attribute format_version") == 0)
    calls.refuse("the format_version attribute is missing");
  const Handle attribute(
      calls.id(H5Aopen(file, "format_version", H5P_DEFAULT), "opening attribute format_version"),
      H5Aclose);
  const Handle type(calls.id(H5Aget_type(attribute.get()), "reading the type of format_version"),
                    H5Tclose);
  if (H5Tget_class(type.get()) != H5T_INTEGER)
    calls.refuse("the format_version attribute is not an integer");
  int version = 0;
  calls.status(H5Aread(attribute.get(), H5T_NATIVE_INT, &version), "reading format_version");
  if (version != current_format_version)
    calls.refuse("format version " + std::to_string(version) +
                 " is not supported (this build reads version " +
                 std::to_string(current_format_version) + ")");
}

CheckpointRecord read_contents(hid_t file, const Reader& reader) {
  check_format(file, reader);
  CheckpointRecord record;
  Fnv1a64 contents;
  record.case_toml = read_text(file, "case_toml", "/case_toml", contents, reader);
  read_group(
      file, "/arrays", reader, [&](hid_t group, const std::string& name, const std::string& path) {
        record.arrays[name] = read_numbers<double>(group, name, path, false, contents, reader);
      });
  read_group(file, "/integer_arrays", reader,
             [&](hid_t group, const std::string& name, const std::string& path) {
               record.integer_arrays[name] =
                   read_numbers<std::int64_t>(group, name, path, false, contents, reader);
             });
  read_group(file, "/scalars", reader,
             [&](hid_t group, const std::string& name, const std::string& path) {
               record.scalars[name] =
                   read_numbers<double>(group, name, path, true, contents, reader).at(0);
             });
  read_group(file, "/integers", reader,
             [&](hid_t group, const std::string& name, const std::string& path) {
               record.integers[name] =
                   read_numbers<std::int64_t>(group, name, path, true, contents, reader).at(0);
             });
  read_group(file, "/texts", reader,
             [&](hid_t group, const std::string& name, const std::string& path) {
               record.texts[name] = read_text(group, name, path, contents, reader);
             });

  const Calls& calls = reader.calls;
  const Handle attribute(calls.id(H5Aopen(file, "contents_fnv1a64", H5P_DEFAULT),
                                  "opening attribute contents_fnv1a64"),
                         H5Aclose);
  std::uint64_t sum = 0;
  calls.status(H5Aread(attribute.get(), H5T_NATIVE_UINT64, &sum), "reading contents_fnv1a64");
  if (sum != contents.value())
    calls.refuse("the table of contents is damaged (checksum mismatch)");
  return record;
}

} // namespace

void write_checkpoint(const std::filesystem::path& path, const CheckpointRecord& record) {
  const std::string prefix = "cannot write checkpoint '" + path.string() + "': ";
  check_record(record, prefix);
  hdf5::silence_errors();
  const Calls calls(prefix);
  AtomicFile atomic(path.string());
  {
    // Closing fails rather than lingers while an object is still open, so a successful
    // H5Fclose means everything has reached the temporary file.
    const Handle access(calls.id(H5Pcreate(H5P_FILE_ACCESS), "creating a property list"), H5Pclose);
    calls.status(H5Pset_fclose_degree(access.get(), H5F_CLOSE_SEMI), "setting the close degree");
    Handle file(calls.id(H5Fcreate(atomic.temporary_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT,
                                   access.get()),
                         "creating '" + atomic.temporary_path() + "'"),
                H5Fclose);
    write_contents(file.get(), record, calls);
    calls.status(file.close(), "closing '" + atomic.temporary_path() + "'");
  }
  atomic.commit();
}

CheckpointRecord read_checkpoint(const std::filesystem::path& path) {
  const std::string prefix = "cannot read checkpoint '" + path.string() + "': ";
  hdf5::silence_errors();
  try {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
      throw CheckpointError(prefix + (std::filesystem::exists(path, error)
                                          ? "it is not a regular file"
                                          : "the file does not exist"));
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error)
      throw CheckpointError(prefix + "reading its size failed: " + error.message());
    const Reader reader{Calls(prefix, raise_checkpoint_error), size};
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      throw CheckpointError(prefix + "not an HDF5 file");
    }
    const Handle file(
        reader.calls.id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "opening the file"),
        H5Fclose);
    return read_contents(file.get(), reader);
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    // std::bad_alloc and the like: still the file's fault or at least about this file.
    throw CheckpointError(prefix + e.what());
  }
}

} // namespace dsph::io
