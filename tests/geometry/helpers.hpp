// Shared pieces of the geometry tests: scratch files, a binary STL writer, and brute-force
// references (distance to a polygon, lattice enumeration) that the library must agree with.
#pragma once

#include "geometry/scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

namespace geotest {

using dsph::Vec;
using dsph::geometry::OutlineSpec;
using dsph::geometry::SceneSpec;

inline std::string data(const std::string& name) {
  return std::string(GEOMETRY_TEST_DATA) + "/" + name;
}
// The ready outlines of cases/shapes.
inline std::string shapes(const std::string& name) {
  return std::string(GEOMETRY_SHAPES_DIR) + "/" + name;
}

// A scratch folder of this process (ctest runs tests side by side), removed at exit.
inline std::filesystem::path scratch() {
  struct Folder {
    std::filesystem::path path;
    Folder()
        : path(std::filesystem::temp_directory_path() /
               ("deltasph_geometry_tests_" + std::to_string(::getpid()))) {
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

inline std::string write_file(const std::string& name, const std::string& content) {
  const auto path = scratch() / name;
  std::ofstream(path, std::ios::binary) << content;
  return path.string();
}

using Vertex3 = std::array<float, 3>;
using Triangle3 = std::array<Vertex3, 3>;

// The 12 triangles of an axis-aligned box, counter-clockwise seen from outside.
inline std::vector<Triangle3> box_triangles(float x0, float x1, float y0, float y1, float z0,
                                            float z1) {
  std::array<Vertex3, 8> c;
  for (int k = 0; k < 8; ++k)
    c[k] = {k & 1 ? x1 : x0, k & 2 ? y1 : y0, k & 4 ? z1 : z0};
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Triangle3> out;
  for (const auto& q : quads) {
    out.push_back({c[q[0]], c[q[1]], c[q[2]]});
    out.push_back({c[q[0]], c[q[2]], c[q[3]]});
  }
  return out;
}

// Binary STL: 80-byte header, uint32 count, then per triangle normal + 3 vertices (float32)
// and a 2-byte attribute.
inline std::string binary_stl(const std::vector<Triangle3>& tris) {
  std::string out = "binary STL written by the geometry tests";
  out.resize(80, ' ');
  auto put = [&out](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
  put(&n, 4);
  for (const Triangle3& t : tris) {
    const float normal[3] = {0, 0, 0};
    put(normal, sizeof normal);
    for (const Vertex3& v : t)
      put(v.data(), 3 * sizeof(float));
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return out;
}

// Distance from p to the closed polygon, over every segment (the reference, not the method).
inline double polygon_distance(const std::vector<Vec>& loop, const Vec& p) {
  double best = INFINITY;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec a = loop[k], b = loop[(k + 1) % loop.size()];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (a + t * (b - a))).norm());
  }
  return best;
}

// Even-odd crossing test for a point in a closed polygon.
inline bool polygon_contains(const std::vector<Vec>& loop, const Vec& p) {
  bool in = false;
  for (std::size_t k = 0, m = loop.size() - 1; k < loop.size(); m = k++) {
    const Vec& a = loop[k];
    const Vec& b = loop[m];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

inline double perimeter(const std::vector<Vec>& loop) {
  double s = 0;
  for (std::size_t k = 0; k < loop.size(); ++k)
    s += (loop[(k + 1) % loop.size()] - loop[k]).norm();
  return s;
}

inline OutlineSpec circle(const std::string& name, Vec center, double radius) {
  OutlineSpec s;
  s.name = name;
  s.shape = "circle";
  s.center = center;
  s.radius = radius;
  return s;
}

inline OutlineSpec from_file(const std::string& name, const std::string& shape,
                             const std::string& file, Vec center = Vec::Zero()) {
  OutlineSpec s;
  s.name = name;
  s.shape = shape;
  s.file = file;
  s.center = center;
  return s;
}

// A closed tank [lo, hi]^2 with no periodic axis, its lattice cells whole (the lattice's
// own layers, which these tests check; the split cells' tests name split).
inline SceneSpec tank(double lo, double hi, double dx, double h_over_dx = 2.0) {
  SceneSpec s;
  s.surface_cells = dsph::SurfaceCells::whole;
  s.domain.lo = {lo, lo};
  s.domain.hi = {hi, hi};
  s.domain.periodic = {false, false};
  s.dx = dx;
  s.h = h_over_dx * dx;
  return s;
}

// Lattice index (i, j) of a point that must be a lattice point lo + (i + 1/2) dx.
using Key = std::pair<long, long>;

inline Key lattice_key(const Vec& p, double lo, double dx) {
  const double fi = (p.x() - lo) / dx - 0.5, fj = (p.y() - lo) / dx - 0.5;
  REQUIRE(std::abs(fi - std::round(fi)) < 1e-9);
  REQUIRE(std::abs(fj - std::round(fj)) < 1e-9);
  return {std::lround(fi), std::lround(fj)};
}

inline std::set<Key> keys(const std::vector<Vec>& pts, const Vec& shift, double lo, double dx) {
  std::set<Key> out;
  for (const Vec& p : pts)
    out.insert(lattice_key(p + shift, lo, dx));
  return out;
}

// Lattice points of the tank [lo, hi]^2 (or beyond it by `pad`) that satisfy `keep`.
inline std::set<Key> enumerate(double lo, double hi, double dx, double pad,
                               const std::function<bool(const Vec&)>& keep) {
  std::set<Key> out;
  const long n = std::lround((hi - lo) / dx), extra = std::lround(std::ceil(pad / dx));
  for (long j = -extra; j < n + extra; ++j)
    for (long i = -extra; i < n + extra; ++i)
      if (keep(Vec(lo + (i + 0.5) * dx, lo + (j + 0.5) * dx)))
        out.insert({i, j});
  return out;
}

} // namespace geotest
