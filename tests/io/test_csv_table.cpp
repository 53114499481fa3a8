// The CSV tables' reader: what CsvTable writes reads back number for number (17 digits), and
// a damaged file is refused naming its line.
#include "io/csv_table.hpp"

#include "tests/io_hdf5/scratch.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

using namespace dsph;

TEST_CASE("read_csv gives back what CsvTable wrote, bit for bit", "[csv]") {
  scratch::TemporaryFolder folder("io", "csv_round_trip");
  const std::vector<std::vector<double>> rows = {
      {0.1, 1.0 / 3.0, -1e-300}, {M_PI, -0.0, 6.02214076e23}, {std::nextafter(1.0, 2.0), 2, -3}};
  {
    io::CsvTable table(folder.path / "t.csv", {"t", "E_K", "dW"});
    for (const auto& row : rows)
      table.append(row);
    table.flush();
  }
  const io::CsvRows back = io::read_csv(folder.path / "t.csv");
  CHECK(back.columns == std::vector<std::string>{"t", "E_K", "dW"});
  REQUIRE(back.rows.size() == rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (std::size_t q = 0; q < rows[k].size(); ++q)
      CHECK(std::memcmp(&back.rows[k][q], &rows[k][q], sizeof(double)) == 0);
}

TEST_CASE("read_csv refuses a damaged table, naming the file and line", "[csv]") {
  scratch::TemporaryFolder folder("io", "csv_damaged");
  auto refused = [&](const std::string& text, const char* name = "bad.csv") {
    const std::filesystem::path path = folder.path / name;
    if (!text.empty() || std::string(name) == "bad.csv")
      std::ofstream(path) << text;
    try {
      io::read_csv(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused("t,E_K\n0,1\n0.5,x\n"),
             Catch::Contains("bad.csv:3") && Catch::Contains("'x' is not a number"));
  CHECK_THAT(refused("t,E_K\n0,1\n0.5\n"),
             Catch::Contains("bad.csv:3") && Catch::Contains("1 values for 2 columns"));
  CHECK_THAT(refused("t,E_K\n0,\n"), Catch::Contains("bad.csv:2"));
  CHECK_THAT(refused(""), Catch::Contains("is empty"));
  CHECK_THAT(refused("", "missing.csv"),
             Catch::Contains("cannot read") && Catch::Contains("missing.csv"));
}
