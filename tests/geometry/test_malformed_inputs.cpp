// Refused inputs: every malformed outline, file or placement gives an InputError with its
// own message, naming the file (and the line, for polygon text) or the body.
#include "helpers.hpp"

#include <catch2/catch.hpp>

#include <functional>

using namespace geotest;
using dsph::geometry::build_scene;
using dsph::geometry::InputError;

namespace {

struct Refusal {
  std::string label;
  std::function<SceneSpec()> make;
  std::string says;  // the distinctive part of the message
  std::string names; // the file or body the message must name
};

SceneSpec with(std::vector<OutlineSpec> bodies) {
  SceneSpec s = tank(-2, 2, 0.05);
  s.bodies = std::move(bodies);
  return s;
}

SceneSpec polygon_text(const std::string& file, const std::string& text) {
  return with({from_file("wing", "polygon", write_file(file, text))});
}

SceneSpec stl_bytes(const std::string& file, const std::string& bytes, double slice_z = 0) {
  OutlineSpec s = from_file("hull", "stl", write_file(file, bytes));
  s.slice_z = slice_z;
  return with({s});
}

SceneSpec stl_data(const std::string& file, double slice_z = 0) {
  OutlineSpec s = from_file("hull", "stl", data(file));
  s.slice_z = slice_z;
  return with({s});
}

std::vector<Refusal> refusals() {
  const std::string prism = binary_stl(box_triangles(-0.5f, 0.5f, -0.5f, 0.5f, -1.f, 1.f));
  return {
      {"bow-tie", [] { return polygon_text("bowtie.poly", "0 0\n1 1\n1 0\n0 1\n"); },
       "self-intersecting", "bowtie.poly"},
      {"NaN", [] { return polygon_text("nan.poly", "0 0\n1 0\n# next\n1 nan\n0 1\n"); },
       "line 4: coordinate 'nan' is not a finite number", "nan.poly"},
      {"infinity", [] { return polygon_text("inf.poly", "0 0\n1 0\ninf 1\n"); },
       "line 3: coordinate 'inf' is not a finite number", "inf.poly"},
      {"words", [] { return polygon_text("words.poly", "0 0\none 0\n1 1\n"); },
       "line 2: 'one' is not a number", "words.poly"},
      {"three fields", [] { return polygon_text("xyz.poly", "0 0 0\n1 0 0\n1 1 0\n"); },
       "line 1: expected two numbers 'x y' but found 3 fields", "xyz.poly"},
      {"empty polygon file", [] { return polygon_text("empty.poly", ""); },
       "the file is empty (it holds no vertex lines)", "empty.poly"},
      {"comments only", [] { return polygon_text("comments.poly", "# nothing\n\n  # here\n"); },
       "the file is empty (it holds no vertex lines)", "comments.poly"},
      {"missing polygon file",
       [] { return with({from_file("wing", "polygon", (scratch() / "absent.poly").string())}); },
       "cannot open it", "absent.poly"},
      {"too few vertices", [] { return polygon_text("two.poly", "0 0\n1 1\n0 0\n1 1\n"); },
       "only 2 distinct vertices; it needs at least 3", "two.poly"},
      {"collinear", [] { return polygon_text("line.poly", "0 0\n1 0\n2 0\n"); },
       "all vertices lie on one straight line", "line.poly"},
      {"truncated ASCII STL", [] { return stl_data("truncated.stl"); }, "truncated ASCII STL",
       "truncated.stl"},
      {"truncated binary STL",
       [prism] { return stl_bytes("cut.stl", prism.substr(0, 84 + 50 * 7 + 12)); },
       "truncated binary STL: the header announces 12 triangles (684 bytes) but the file has 446",
       "cut.stl"},
      {"garbage STL",
       [] { return stl_bytes("garbage.stl", "this is not a mesh at all, only words and words\n"); },
       "not an STL file: it is text that does not start with 'solid'", "garbage.stl"},
      {"empty STL", [] { return stl_bytes("empty.stl", ""); }, "empty file (0 bytes)", "empty.stl"},
      {"missing STL",
       [] { return with({from_file("hull", "stl", (scratch() / "absent.stl").string())}); },
       "cannot open it", "absent.stl"},
      {"open STL surface", [] { return stl_data("open_prism.stl"); },
       "the surface is not closed (4 border edges)", "open_prism.stl"},
      {"cut gives two loops", [] { return stl_data("two_prisms.stl"); },
       "cuts the surface in 2 separate loops", "two_prisms.stl"},
      {"cut gives no loop", [] { return stl_data("square_prism.stl", 5.0); },
       "the plane z = 5 does not cut the surface", "square_prism.stl"},
      {"body outside the tank", [] { return with({circle("cyl", Vec(1.8, 0.0), 0.5)}); },
       "body 'cyl' is not inside the tank", "cyl"},
      {"polygon body outside the tank",
       [] {
         OutlineSpec s = from_file("big", "polygon", data("square.poly"));
         s.scale = 5.0;
         return with({s});
       },
       "(body 'big') is not inside the tank", "square.poly"},
      {"overlapping bodies",
       [] {
         return with({circle("a", Vec(0, 0), 0.5),
                      from_file("b", "polygon", data("square.poly"), Vec(0.9, 0.0))});
       },
       "bodies 'a' and 'b' overlap", "'b'"},
      {"body inside another",
       [] {
         return with({circle("outer", Vec(0, 0), 1.0), circle("inner", Vec(0.1, 0), 0.2)});
       },
       "bodies 'outer' and 'inner' overlap", "inner"},
      {"unknown shape",
       [] {
         OutlineSpec s = circle("blob", Vec::Zero(), 0.5);
         s.shape = "sphere";
         return with({s});
       },
       "unknown shape 'sphere'; known shapes are circle, ellipse, polygon, stl", "blob"},
      {"negative radius", [] { return with({circle("cyl", Vec::Zero(), -0.5)}); },
       "the circle's radius must be a positive finite number (got -0.5)", "cyl"},
      {"same name twice",
       [] {
         return with({circle("twin", Vec(-1, 0), 0.3), circle("twin", Vec(1, 0), 0.3)});
       },
       "the name is used twice", "twin"},
      {"body smaller than dx", [] { return with({circle("dot", Vec(0.0, 0.0), 0.01)}); },
       "is too small for dx = 0.05", "dot"},
      {"periodic length not a multiple of dx",
       [] {
         SceneSpec s = tank(0, 1.03, 0.1);
         s.domain.periodic = {true, false};
         return s;
       },
       "the periodic x length 1.03 is not a whole number of dx = 0.1", "periodic x"},
  };
}

} // namespace

TEST_CASE("malformed inputs each give their own message naming the file or body", "[refusals]") {
  const std::vector<Refusal> table = refusals();
  for (const Refusal& r : table) {
    CAPTURE(r.label);
    std::string message;
    try {
      build_scene(r.make());
    } catch (const InputError& e) {
      message = e.what();
    }
    CAPTURE(message);
    REQUIRE_FALSE(message.empty());
    CHECK(message.find(r.says) != std::string::npos);
    CHECK(message.find(r.names) != std::string::npos);
    // its own message: no other kind of refusal reads the same
    for (const Refusal& other : table)
      if (other.says != r.says)
        CHECK(message.find(other.says) == std::string::npos);
  }
}

TEST_CASE("load_outline alone refuses a bad outline before any particle exists", "[refusals]") {
  CHECK_THROWS_AS(dsph::geometry::load_outline(
                      from_file("w", "polygon", write_file("bow.poly", "0 0\n1 1\n1 0\n0 1\n"))),
                  InputError);
  CHECK_NOTHROW(dsph::geometry::load_outline(from_file("w", "polygon", data("square.poly"))));
}
