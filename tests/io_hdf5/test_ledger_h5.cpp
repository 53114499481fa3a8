// ledger.h5 read back exactly, with every appended row already on disk while the writer
// still holds the file: read in this process, from a copy of its bytes, and by h5dump.
#include "io/ledger_h5.hpp"

#include "scratch.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using dsph::io::LedgerH5;
using dsph::io::LedgerTable;
using dsph::io::read_ledger_h5;

namespace {

const std::vector<std::string> columns = {"t", "Ps_V", "cylinder:Ps_V"};

std::vector<double> sample_row(std::size_t k) {
  const double t = 0.001 * static_cast<double>(k);
  return {t, std::sin(t) * 1e-7, k % 7 == 3 ? std::numeric_limits<double>::quiet_NaN() : -t / 3};
}

// Bit for bit, so a NaN equals itself.
bool same_rows(const std::vector<std::vector<double>>& a,
               const std::vector<std::vector<double>>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t r = 0; r < a.size(); ++r)
    if (a[r].size() != b[r].size() ||
        std::memcmp(a[r].data(), b[r].data(), a[r].size() * sizeof(double)) != 0)
      return false;
  return true;
}

// The file holds the test's columns and exactly these rows.
void check_read_back(const fs::path& path, const std::vector<std::vector<double>>& rows) {
  const LedgerTable table = read_ledger_h5(path);
  CHECK(table.columns == columns);
  CHECK(same_rows(table.rows, rows));
}

} // namespace

TEST_CASE("ledger.h5: columns and rows are read back exactly after appends") {
  scratch::TemporaryFolder folder("ledger_h5", "round_trip");
  const fs::path path = folder.path / "ledger.h5";
  std::vector<std::vector<double>> rows;
  {
    LedgerH5 ledger(path, columns);
    CHECK(ledger.rows() == 0);
    for (std::size_t k = 0; k < 600; ++k) { // past two chunks of 256 rows
      rows.push_back(sample_row(k));
      ledger.append(rows.back());
    }
    CHECK(ledger.rows() == 600);
  }
  CHECK(folder.entries() == std::vector<std::string>{"ledger.h5"}); // no temporary left
  check_read_back(path, rows);
}

TEST_CASE("ledger.h5: every appended row is on disk while the writer holds the file") {
  scratch::TemporaryFolder folder("ledger_h5", "visible");
  const fs::path path = folder.path / "ledger.h5";
  LedgerH5 ledger(path, columns);
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < 3; ++k) {
    rows.push_back(sample_row(k));
    ledger.append(rows.back());
  }

  // In this process HDF5 shares the file already open for writing, so this reads
  // through the writer's cache, not necessarily from the disk.
  CHECK(same_rows(read_ledger_h5(path).rows, rows));

  // A copy is a new file to HDF5: what it holds is what reached the disk.
  const fs::path copy = folder.path / "copy.h5";
  fs::copy_file(path, copy);
  check_read_back(copy, rows);

  // Another process opens the file while it is held (no lock shuts it out).
  if (std::system("command -v h5dump > /dev/null 2>&1") != 0) {
    WARN("h5dump not found (Debian package hdf5-tools): reading from another process not checked");
    return;
  }
  const fs::path dump = folder.path / "dump.txt";
  const std::string command = "h5dump -d /t '" + path.string() + "' > '" + dump.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  INFO(scratch::read_bytes(dump));
  REQUIRE(status == 0);
  CHECK_THAT(scratch::read_bytes(dump),
             Contains("( 3 ) / ( H5S_UNLIMITED )") && Contains("0.001, 0.002"));
}

TEST_CASE("ledger.h5: a restarted run's initial rows are kept, and an old file replaced") {
  scratch::TemporaryFolder folder("ledger_h5", "initial_rows");
  const fs::path path = folder.path / "ledger.h5";
  {
    LedgerH5 old(path, {"old_column"});
    old.append({1.0});
  }
  std::vector<std::vector<double>> rows = {sample_row(0), sample_row(1), sample_row(2)};
  {
    LedgerH5 ledger(path, columns, rows);
    CHECK(ledger.rows() == 3);
    rows.push_back(sample_row(3));
    ledger.append(rows.back());
    CHECK(ledger.rows() == 4);
  }
  CHECK(folder.entries() == std::vector<std::string>{"ledger.h5"});
  check_read_back(path, rows);
}

TEST_CASE("ledger.h5: wrong rows and bad column names are refused") {
  scratch::TemporaryFolder folder("ledger_h5", "refused");
  const fs::path path = folder.path / "ledger.h5";
  SECTION("a row of the wrong length") {
    LedgerH5 ledger(path, columns);
    ledger.append(sample_row(0));
    CHECK_THROWS_AS(ledger.append({1.0, 2.0}), std::invalid_argument);
    CHECK_THROWS_AS(ledger.append({1.0, 2.0, 3.0, 4.0}), std::invalid_argument);
    CHECK(ledger.rows() == 1);
    CHECK(read_ledger_h5(path).rows.size() == 1);
  }
  SECTION("an initial row of the wrong length") {
    CHECK_THROWS_AS(LedgerH5(path, columns, {sample_row(0), {1.0}}), std::invalid_argument);
    CHECK(folder.entries().empty());
  }
  SECTION("bad column names") {
    CHECK_THROWS_AS(LedgerH5(path, {"t", "cylinder/Ps_V"}), std::invalid_argument);
    CHECK_THROWS_AS(LedgerH5(path, {"t", ""}), std::invalid_argument);
    CHECK_THROWS_AS(LedgerH5(path, {"t", "t"}), std::invalid_argument);
    CHECK_THROWS_AS(LedgerH5(path, {}), std::invalid_argument);
    CHECK(folder.entries().empty());
  }
  SECTION("a file that is not a ledger") {
    std::ofstream(path) << "t,Ps_V\n";
    CHECK_THROWS_WITH(read_ledger_h5(path), Contains(path.string()));
  }
}
