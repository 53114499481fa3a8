// The motion table reader: a good table reads back number for number, and every kind of
// malformed table is refused with its own message naming the file and the line.
#include "io/motion_table.hpp"

#include "base/input_error.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace dsph;

namespace {

// A scratch folder of this process (ctest runs tests side by side), removed at exit.
const std::filesystem::path& scratch() {
  struct Folder {
    std::filesystem::path path;
    Folder()
        : path(std::filesystem::temp_directory_path() /
               ("deltasph_motion_table_tests_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

std::string write_table(const std::string& name, const std::string& text) {
  const std::filesystem::path path = scratch() / name;
  std::ofstream(path) << text;
  return path.string();
}

// Refused with a message holding the file's name, "line N" where a line is at fault, and the
// words that tell this refusal from the others.
void refused(const std::string& name, const std::string& text, int line, const std::string& words) {
  const std::string path = write_table(name, text);
  INFO(text);
  std::string message;
  try {
    io::read_motion_table(path);
  } catch (const InputError& e) {
    message = e.what();
  }
  INFO(message);
  CHECK(message.find(path) != std::string::npos);
  if (line > 0)
    CHECK(message.find("line " + std::to_string(line) + ":") != std::string::npos);
  else
    CHECK(message.find("line ") == std::string::npos);
  CHECK(message.find(words) != std::string::npos);
}

} // namespace

TEST_CASE("A table with comments, commas, and 3 or 4 columns reads back") {
  const std::string path = write_table("good.txt", "# t ux uy omega\n"
                                                   "\n"
                                                   "0 0 0\n"
                                                   "0.5, 1.25, -0.5, 0.1   # commas\n"
                                                   "   \t\n"
                                                   "1.0\t2e0 ,  3   # tab, blank before comma\n"
                                                   "2.5 1 0 -2.5\r\n");
  const std::vector<MotionTableRow> rows = io::read_motion_table(path);
  REQUIRE(rows.size() == 4);
  const double expected[4][4] = {
      {0, 0, 0, 0}, {0.5, 1.25, -0.5, 0.1}, {1, 2, 3, 0}, {2.5, 1, 0, -2.5}};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    INFO("row " << k);
    CHECK(rows[k].t == expected[k][0]);
    CHECK(rows[k].ux == expected[k][1]);
    CHECK(rows[k].uy == expected[k][2]);
    CHECK(rows[k].omega == expected[k][3]);
  }
  // What it reads is a valid table law.
  MotionLaw law;
  law.law = MotionLawKind::table;
  law.table = rows;
  CHECK_NOTHROW(check_motion_law(law));
  CHECK(rigid_state(law, 0.25).velocity.x() == Approx(0.625));
}

TEST_CASE("Malformed tables are refused, each with its own message and line") {
  const std::string head = "# t ux uy omega\n0 0 0 0\n";
  refused("nan.txt", head + "1 nan 0\n", 3, "ux: 'nan' is not a finite number");
  refused("inf.txt", head + "1 0 0 -inf\n", 3, "omega: '-inf' is not a finite number");
  refused("overflow.txt", head + "1e400 0 0\n", 3, "t: '1e400' is not a finite number");
  refused("word.txt", head + "1 0 fast\n", 3, "uy: 'fast' is not a number");
  refused("unit.txt", head + "1 0.5m 0\n", 3, "ux: '0.5m' is not a number");
  refused("header.txt", "t ux uy omega\n0 0 0\n", 1, "a header line must start with '#'");
  refused("decreasing.txt", head + "1 0 0\n0.5 0 0\n", 4,
          "t = 0.5 is less than the previous row's t = 1 (line 3)");
  refused("equal.txt", head + "\n# a comment\n0 1 1\n", 5,
          "t = 0 repeats the previous row's t (line 2)");
  refused("two.txt", head + "1 0\n", 3, "expected 3 or 4 numbers 't ux uy [omega]' but found 2");
  refused("five.txt", head + "1 0 0 0 7\n", 3,
          "expected 3 or 4 numbers 't ux uy [omega]' but found 5");
  refused("double_comma.txt", head + "1,0,,0\n", 3, "an empty field between commas");
  refused("trailing_comma.txt", head + "1,0,0,\n", 3, "an empty field between commas");
  refused("empty.txt", "", 0, "the file holds no rows");
  refused("comments_only.txt", "# only a comment\n\n  # and another\n", 0,
          "the file holds no rows");

  const std::string missing = (scratch() / "no_such_table.txt").string();
  CHECK_THROWS_AS(io::read_motion_table(missing), InputError);
  CHECK_THROWS_WITH(io::read_motion_table(missing), Catch::Contains(missing) &&
                                                        Catch::Contains("cannot open it") &&
                                                        Catch::Contains("No such file"));
  const std::string folder = scratch().string();
  CHECK_THROWS_WITH(io::read_motion_table(folder),
                    Catch::Contains(folder) && Catch::Contains("is a folder"));
}
