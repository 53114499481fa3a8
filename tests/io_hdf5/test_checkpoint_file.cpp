// checkpoint.h5 read back bit for bit, and refused with a CheckpointError naming the file
// when it is truncated, has a byte flipped anywhere, is not HDF5, is not ours, or is missing.
#define CATCH_CONFIG_MAIN
#include "io/checkpoint_file.hpp"

#include "scratch.hpp"

#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using dsph::io::CheckpointError;
using dsph::io::CheckpointRecord;
using dsph::io::read_checkpoint;
using dsph::io::write_checkpoint;

namespace {

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

double from_bits(std::uint64_t bits) {
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

template <class T> std::string bytes_of(const T* values, std::size_t count) {
  return std::string(reinterpret_cast<const char*>(values), count * sizeof(T)); // little-endian
}

template <class T> bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <class Map> bool same_maps(const Map& a, const Map& b) {
  if (a.size() != b.size())
    return false;
  for (const auto& [name, value] : a) {
    const auto other = b.find(name);
    if (other == b.end() || !same_bits(value, other->second))
      return false;
  }
  return true;
}

bool same_record(const CheckpointRecord& a, const CheckpointRecord& b) {
  return a.case_toml == b.case_toml && same_maps(a.arrays, b.arrays) &&
         same_maps(a.integer_arrays, b.integer_arrays) && same_maps(a.scalars, b.scalars) &&
         same_maps(a.integers, b.integers) && a.texts == b.texts;
}

// Every kind of value, with the doubles that a careless format loses.
CheckpointRecord sample_record() {
  CheckpointRecord record;
  record.case_toml = "[case]\nname = \"cylinder\" # déjà vu\nend_time = 2.5\n";
  record.arrays["state"] = {1.0,
                            -0.0,
                            1e-310, // denormal
                            std::numeric_limits<double>::denorm_min(),
                            from_bits(0x7ff8000000dead01ULL), // quiet NaN with a payload
                            from_bits(0x7ff0000000000123ULL), // signalling NaN
                            from_bits(0xfff8000000000001ULL), // negative NaN
                            std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::max(),
                            0.1 + 0.2};
  record.arrays["empty"] = {};
  record.arrays["cylinder:mass.0"] = {2.0, 3.0};
  record.integer_arrays["cell"] = {std::numeric_limits<std::int64_t>::min(), -1, 0,
                                   std::numeric_limits<std::int64_t>::max()};
  record.integer_arrays["none"] = {};
  record.scalars["t"] = 0.1 + 0.2;
  record.scalars["nan"] = from_bits(0x7ff4000000000042ULL);
  record.scalars["minus_zero"] = -0.0;
  record.scalars["tiny"] = 1e-310;
  record.integers["step"] = 123456789012345;
  record.integers["min"] = std::numeric_limits<std::int64_t>::min();
  record.texts["note"] = "restart from here";
  record.texts["empty"] = "";
  return record;
}

// The message of the CheckpointError that reading the file throws (the test fails when
// reading succeeds or throws anything else).
std::string refusal(const fs::path& path) {
  try {
    read_checkpoint(path);
  } catch (const CheckpointError& error) {
    return error.what();
  }
  FAIL("reading '" << path.string() << "' did not throw a CheckpointError");
  return {};
}

// Flips one byte of the file where `pattern` occurs (exactly once), `offset` bytes in.
void flip_byte_in(const fs::path& path, const std::string& pattern, std::size_t offset) {
  std::string bytes = scratch::read_bytes(path);
  const std::size_t at = bytes.find(pattern);
  REQUIRE(at != std::string::npos);
  REQUIRE(bytes.find(pattern, at + 1) == std::string::npos);
  bytes[at + offset] = static_cast<char>(~bytes[at + offset]);
  write_bytes(path, bytes);
}

} // namespace

TEST_CASE("checkpoint: every kind of value is read back bit for bit") {
  scratch::TemporaryFolder folder("checkpoint", "round_trip");
  const fs::path path = folder.path / "checkpoint.h5";
  const CheckpointRecord record = sample_record();
  write_checkpoint(path, record);
  CHECK(folder.entries() == std::vector<std::string>{"checkpoint.h5"}); // no temporary left

  const CheckpointRecord back = read_checkpoint(path);
  CHECK(back.case_toml == record.case_toml);
  CHECK(same_maps(back.arrays, record.arrays));
  CHECK(same_maps(back.integer_arrays, record.integer_arrays));
  CHECK(same_maps(back.scalars, record.scalars));
  CHECK(same_maps(back.integers, record.integers));
  CHECK(back.texts == record.texts);
  REQUIRE(back.arrays.count("empty") == 1);
  CHECK(back.arrays.at("empty").empty());
  CHECK(std::signbit(back.scalars.at("minus_zero")));

  SECTION("writing again replaces the file whole") {
    CheckpointRecord other;
    other.case_toml = "x = 1\n";
    other.integers["step"] = 7;
    write_checkpoint(path, other);
    CHECK(folder.entries() == std::vector<std::string>{"checkpoint.h5"});
    CHECK(same_record(read_checkpoint(path), other));
  }
  SECTION("an empty record round-trips") {
    write_checkpoint(path, CheckpointRecord{});
    CHECK(same_record(read_checkpoint(path), CheckpointRecord{}));
  }
}

TEST_CASE("checkpoint: a truncated file is refused, naming the file") {
  scratch::TemporaryFolder folder("checkpoint", "truncated");
  const fs::path path = folder.path / "checkpoint.h5";
  write_checkpoint(path, sample_record());
  const std::string bytes = scratch::read_bytes(path);
  const fs::path half = folder.path / "half.h5";
  write_bytes(half, bytes.substr(0, bytes.size() / 2));
  CHECK_THAT(refusal(half), Contains(half.string()));
}

TEST_CASE("checkpoint: a byte flipped in a large state array is refused as damaged") {
  scratch::TemporaryFolder folder("checkpoint", "flipped_state");
  const fs::path path = folder.path / "checkpoint.h5";
  CheckpointRecord record = sample_record();
  std::vector<double> state(200000);
  for (std::size_t k = 0; k < state.size(); ++k)
    state[k] = 1000.0 + 0.25 * static_cast<double>(k); // each value once: findable
  record.arrays["state"] = state;
  write_checkpoint(path, record);
  REQUIRE(same_record(read_checkpoint(path), record));

  flip_byte_in(path, bytes_of(&state[100000], 4), 3);
  const std::string message = refusal(path);
  CHECK_THAT(message, Contains(path.string()));
  CHECK_THAT(message, Contains("dataset /arrays/state is damaged (checksum mismatch)"));
}

TEST_CASE("checkpoint: a byte flipped in any other value is refused as damaged") {
  scratch::TemporaryFolder folder("checkpoint", "flipped_value");
  const fs::path path = folder.path / "checkpoint.h5";
  CheckpointRecord record = sample_record();
  record.case_toml = "[case]\nname = \"a case text found once\"\n";
  record.texts["note"] = "a text found once";
  record.scalars["t"] = 0.123456789012345;
  record.integers["step"] = 0x0102030405060708;
  record.integer_arrays["cell"] = {0x1112131415161718, 0x2122232425262728};
  write_checkpoint(path, record);

  std::string expected;
  SECTION("the case text") {
    flip_byte_in(path, "a case text found once", 5);
    expected = "dataset /case_toml is damaged";
  }
  SECTION("a text") {
    flip_byte_in(path, "a text found once", 0);
    expected = "dataset /texts/note is damaged";
  }
  SECTION("a scalar") {
    flip_byte_in(path, bytes_of(&record.scalars["t"], 1), 7);
    expected = "dataset /scalars/t is damaged";
  }
  SECTION("an integer") {
    flip_byte_in(path, bytes_of(&record.integers["step"], 1), 0);
    expected = "dataset /integers/step is damaged";
  }
  SECTION("an integer array") {
    flip_byte_in(path, bytes_of(record.integer_arrays["cell"].data(), 2), 12);
    expected = "dataset /integer_arrays/cell is damaged";
  }
  SECTION("a dataset's name") {
    flip_byte_in(path, "cylinder:mass.0", 2);
    expected = "damaged";
  }
  CHECK_THAT(refusal(path), Contains(expected) && Contains(path.string()));
}

// HDF5's own metadata has no checksum in this (oldest) file format: a flipped byte there
// must still end as a CheckpointError or, where the byte is unused, as the same record.
TEST_CASE("checkpoint: every single flipped byte is refused or harmless") {
  scratch::TemporaryFolder folder("checkpoint", "every_byte");
  const fs::path path = folder.path / "checkpoint.h5";
  const CheckpointRecord record = sample_record();
  write_checkpoint(path, record);
  const std::string bytes = scratch::read_bytes(path);
  const fs::path damaged = folder.path / "damaged.h5";
  std::size_t refused = 0;
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::string copy = bytes;
    copy[k] = static_cast<char>(~copy[k]);
    write_bytes(damaged, copy);
    try {
      const CheckpointRecord back = read_checkpoint(damaged);
      if (!same_record(back, record))
        FAIL("byte " << k << " of " << bytes.size() << " flipped: a different record was read");
    } catch (const CheckpointError& error) {
      ++refused;
      if (std::string(error.what()).find(damaged.string()) == std::string::npos)
        FAIL("byte " << k << ": the message does not name the file: " << error.what());
    }
  }
  // About a quarter are refused: most of a small file is room HDF5 reserves (B-tree
  // nodes, heap space) that nothing reads.
  INFO(refused << " of " << bytes.size() << " flipped bytes refused");
  CHECK(refused > 0);
}

TEST_CASE("checkpoint: a missing file and a file that is not HDF5 are refused") {
  scratch::TemporaryFolder folder("checkpoint", "not_hdf5");
  const fs::path missing = folder.path / "missing.h5";
  CHECK_THAT(refusal(missing), Contains(missing.string()) && Contains("does not exist"));

  const fs::path text = folder.path / "text.h5";
  write_bytes(text, "t,Ps_V\n0,1\n");
  CHECK_THAT(refusal(text), Contains(text.string()) && Contains("not an HDF5 file"));

  const fs::path empty = folder.path / "empty.h5";
  write_bytes(empty, "");
  CHECK_THAT(refusal(empty), Contains(empty.string()) && Contains("not an HDF5 file"));

  CHECK_THAT(refusal(folder.path), Contains("not a regular file"));
}

TEST_CASE("checkpoint: an HDF5 file that is not a deltasph checkpoint is refused") {
  scratch::TemporaryFolder folder("checkpoint", "not_ours");
  const fs::path path = folder.path / "other.h5";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);

  SECTION("no format attribute") {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t group = H5Gcreate2(file, "/arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(group >= 0);
    H5Gclose(group);
    REQUIRE(H5Fclose(file) >= 0);
    CHECK_THAT(refusal(path), Contains(path.string()) && Contains("not a deltasph checkpoint"));
  }
  SECTION("another format version") {
    write_checkpoint(path, sample_record());
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t attribute = H5Aopen(file, "format_version", H5P_DEFAULT);
    REQUIRE(attribute >= 0);
    const int version = 2;
    REQUIRE(H5Awrite(attribute, H5T_NATIVE_INT, &version) >= 0);
    H5Aclose(attribute);
    REQUIRE(H5Fclose(file) >= 0);
    CHECK_THAT(refusal(path), Contains(path.string()) && Contains("format version 2"));
  }
}

TEST_CASE("checkpoint: bad names are refused before anything is written") {
  scratch::TemporaryFolder folder("checkpoint", "bad_names");
  const fs::path path = folder.path / "checkpoint.h5";
  for (const std::string name : {"a/b", "", ".", "..", "with space", "é"}) {
    INFO("name '" << name << "'");
    CheckpointRecord record;
    record.arrays[name] = {1.0};
    CHECK_THROWS_AS(write_checkpoint(path, record), std::invalid_argument);
    record = CheckpointRecord{};
    record.integers[name] = 1;
    CHECK_THROWS_AS(write_checkpoint(path, record), std::invalid_argument);
  }
  CheckpointRecord record;
  record.texts["note"] = std::string("a\0b", 3);
  CHECK_THROWS_AS(write_checkpoint(path, record), std::invalid_argument);
  CHECK(folder.entries().empty());
}

TEST_CASE("checkpoint: writing into a missing folder fails, naming the file") {
  scratch::TemporaryFolder folder("checkpoint", "no_folder");
  const fs::path path = folder.path / "missing" / "checkpoint.h5";
  CHECK_THROWS_WITH(write_checkpoint(path, sample_record()), Contains(path.string()));
  CHECK(folder.entries().empty());
}
