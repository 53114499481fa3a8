// The STL reader: CGAL reads the triangle soup (ASCII or binary), orients it into a
// Surface_mesh, checks it is closed and cuts it by the plane z = slice_z.
#include "outline.hpp"

#include "scene.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace dsph::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// CGAL's reader only says yes or no (and yes to a file too short for a binary header);
// when no triangle came out, the bytes tell why.
std::string why_no_triangles(const std::string& data, bool parsed) {
  if (data.empty())
    return "empty file (0 bytes)";
  if (data.compare(0, 5, "solid") == 0) {
    if (parsed)
      return "it holds no triangles";
    if (data.find("endsolid") == std::string::npos)
      return "truncated ASCII STL: it starts with 'solid' but 'endsolid' is missing";
    return "malformed ASCII STL: a facet is not a triangle of three 'vertex x y z' lines";
  }
  const bool text = std::all_of(data.begin(), data.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isprint(u) || std::isspace(u);
  });
  if (text)
    return "not an STL file: it is text that does not start with 'solid'";
  if (data.size() < 84)
    return "truncated binary STL: " + std::to_string(data.size()) +
           " bytes, shorter than the 84-byte header";
  std::uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, sizeof count);
  const std::uint64_t expected = 84 + 50 * static_cast<std::uint64_t>(count);
  if (data.size() < expected)
    return "truncated binary STL: the header announces " + std::to_string(count) + " triangles (" +
           std::to_string(expected) + " bytes) but the file has " + std::to_string(data.size()) +
           " bytes";
  return parsed ? "it holds no triangles" : "unreadable binary STL";
}

} // namespace

std::vector<Vec> read_stl_section(const std::string& path, double slice_z,
                                  const std::string& body) {
  const std::string file = "STL file '" + path + "'";
  const std::string tail = " (body '" + body + "')";
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(file + ": cannot open it (" + std::strerror(errno) + ")" + tail);
  const std::string data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};

  std::vector<Point3> points;
  std::vector<std::vector<std::size_t>> triangles;
  std::istringstream bytes(data, std::ios::binary);
  const bool read = CGAL::IO::read_STL(bytes, points, triangles);
  if (!read || triangles.empty())
    throw InputError(file + ": " + why_no_triangles(data, read) + tail);

  PMP::repair_polygon_soup(points, triangles);
  PMP::orient_polygon_soup(points, triangles); // may split non-manifold vertices
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  if (mesh.number_of_faces() == 0)
    throw InputError(file + ": every triangle is degenerate" + tail);
  if (!CGAL::is_closed(mesh)) {
    std::size_t border = 0;
    for (const auto h : mesh.halfedges())
      border += mesh.is_border(h) ? 1 : 0;
    throw InputError(file + ": the surface is not closed (" + std::to_string(border) +
                     " border edges); a body needs a closed, watertight surface" + tail);
  }

  CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(mesh);
  std::vector<std::vector<Point3>> loops;
  slicer(Kernel::Plane_3(0, 0, 1, -slice_z), std::back_inserter(loops));
  const std::string plane = "the plane z = " + fmt(slice_z);
  if (loops.empty()) {
    double zmin = points.front().z(), zmax = zmin;
    for (const Point3& p : points) {
      zmin = std::min(zmin, p.z());
      zmax = std::max(zmax, p.z());
    }
    throw InputError(file + ": " + plane +
                     " does not cut the surface, so there is no loop (its z " + "range is [" +
                     fmt(zmin) + ", " + fmt(zmax) + "]); set slice_z inside it" + tail);
  }
  if (loops.size() > 1)
    throw InputError(file + ": " + plane + " cuts the surface in " + std::to_string(loops.size()) +
                     " separate loops; a body outline must be a single loop" + tail);
  const std::vector<Point3>& loop = loops.front();
  if (loop.size() < 4 || loop.front() != loop.back())
    throw InputError(file + ": " + plane + " gives an open polyline, not a closed loop" + tail);

  std::vector<Vec> vertices;
  for (std::size_t k = 0; k + 1 < loop.size(); ++k) // the last point repeats the first
    vertices.emplace_back(CGAL::to_double(loop[k].x()), CGAL::to_double(loop[k].y()));
  return vertices;
}

} // namespace dsph::geometry
