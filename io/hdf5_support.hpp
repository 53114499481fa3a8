// What io's HDF5 files (checkpoint_file.cpp, ledger_h5.cpp) share around the HDF5 C API:
// owned identifiers, failed calls as exceptions, quiet error printing. Private to io's
// .cpp files: no public io header includes it, so no HDF5 type reaches io's users.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace dsph::io::hdf5 {

// Error printing is per thread in a thread-safe HDF5 build, so this runs at every entry.
void silence_errors();

// Throws the exception that a refusal becomes, given the whole message.
using Raise = void (*)(const std::string& message);
[[noreturn]] void raise_runtime_error(const std::string& message);

// Turns failed HDF5 calls into exceptions (std::runtime_error unless `raise` says
// otherwise), each message starting with `prefix` (the file's name).
class Calls {
public:
  explicit Calls(std::string prefix, Raise raise = raise_runtime_error)
      : prefix_(std::move(prefix)), raise_(raise) {}

  // Ends with HDF5's most specific reason, taken off this thread's error stack.
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void refuse(const std::string& why) const;
  hid_t id(hid_t id, const std::string& what) const {
    if (id < 0)
      fail(what + " failed");
    return id;
  }
  int status(int status, const std::string& what) const {
    if (status < 0)
      fail(what + " failed");
    return status;
  }

private:
  std::string prefix_;
  Raise raise_;
};

// Owns one HDF5 identifier.
class Handle {
public:
  using Close = herr_t (*)(hid_t);
  Handle(hid_t id, Close close) : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0)
      close_(id_);
  }
  hid_t get() const { return id_; }
  // Closes now and says whether that worked (for a file, it is where the data is written).
  herr_t close() { return close_(std::exchange(id_, -1)); }

private:
  hid_t id_;
  Close close_;
};

// A fixed-length, NUL-padded string type of `size` bytes (at least 1).
Handle string_type(std::size_t size, const Calls& calls);

// The attribute `columns` of `object` (a file or a dataset): a 1-D array of fixed-length,
// NUL-padded strings, the names in order.
void write_columns_attribute(hid_t object, const std::vector<std::string>& columns,
                             const Calls& calls);

} // namespace dsph::io::hdf5
