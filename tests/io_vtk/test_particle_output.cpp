// The .vtu/.pvd output read back independently: VTK's own XML reader for the .vtu files,
// plain text for the .pvd collection; plus restarts, errors and the time for 10⁶ particles.
#define CATCH_CONFIG_MAIN
#include "io/particle_output.hpp"
#include "io/vtk_series.hpp"
#include "vtu_fixtures.hpp"

#include <catch2/catch.hpp>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace dsph::io;
using namespace dsph::io::testing;

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The index of the first value that differs, or -1.
template <class Array, class T>
long first_difference(Array* array, const std::vector<T>& expected) {
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (array->GetValue(static_cast<vtkIdType>(i)) != expected[i]) {
      return static_cast<long>(i);
    }
  }
  return -1;
}

template <class T>
void check_scalar(vtkPointData* data, const char* name, const std::vector<T>& expected) {
  INFO("array " << name);
  vtkAbstractArray* found = data->GetAbstractArray(name);
  REQUIRE(found != nullptr);
  CHECK(found->GetNumberOfComponents() == 1);
  REQUIRE(found->GetNumberOfTuples() == static_cast<vtkIdType>(expected.size()));
  if constexpr (std::is_same_v<T, int>) {
    auto* array = vtkIntArray::SafeDownCast(found);
    REQUIRE(array != nullptr);
    CHECK(first_difference(array, expected) == -1);
  } else {
    auto* array = vtkDoubleArray::SafeDownCast(found);
    REQUIRE(array != nullptr);
    CHECK(first_difference(array, expected) == -1);
  }
}

void check_vector(vtkPointData* data, const char* name, const std::vector<double>& a,
                  const std::vector<double>& b) {
  INFO("array " << name);
  auto* array = vtkDoubleArray::SafeDownCast(data->GetAbstractArray(name));
  REQUIRE(array != nullptr);
  REQUIRE(array->GetNumberOfComponents() == 3);
  REQUIRE(array->GetNumberOfTuples() == static_cast<vtkIdType>(a.size()));
  long bad = -1;
  for (std::size_t i = 0; i < a.size() && bad < 0; ++i) {
    const auto t = static_cast<vtkIdType>(i);
    if (array->GetComponent(t, 0) != a[i] || array->GetComponent(t, 1) != b[i] ||
        array->GetComponent(t, 2) != 0.0) {
      bad = static_cast<long>(i);
    }
  }
  CHECK(bad == -1);
}

double time_value(vtkUnstructuredGrid* grid) {
  auto* array = vtkDoubleArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("TimeValue"));
  REQUIRE(array != nullptr);
  REQUIRE(array->GetNumberOfTuples() == 1);
  return array->GetValue(0);
}

// Every file under `folder`, as paths relative to it.
std::set<std::string> files_under(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_directory()) {
      names.insert(fs::relative(entry.path(), folder).string());
    }
  }
  return names;
}

struct ListedDataSet {
  std::string timestep;
  std::string file;
};

// The DataSet elements of a .pvd, parsed here independently of read_pvd.
std::vector<ListedDataSet> listed(const std::string& pvd_text) {
  std::vector<ListedDataSet> sets;
  const std::regex element("<DataSet([^>]*)/>");
  const std::regex timestep("\\btimestep=\"([^\"]*)\"");
  const std::regex file("\\bfile=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(pvd_text.begin(), pvd_text.end(), element);
       it != std::sregex_iterator(); ++it) {
    const std::string attributes = (*it)[1];
    std::smatch t, f;
    REQUIRE(std::regex_search(attributes, t, timestep));
    REQUIRE(std::regex_search(attributes, f, file));
    sets.push_back({t[1], f[1]});
  }
  return sets;
}

} // namespace

TEST_CASE("a .vtu read back with VTK's reader gives exactly the particle arrays written", "[vtk]") {
  ScratchFolder dir;
  const ParticleFrame frame = make_frame(700, 300, 0.125, 1);
  VtkSeries series(dir.path, "particles");
  series.write(frame);
  REQUIRE(series.frames() == 1);
  const fs::path file = dir.path / "particles" / "particles_000000.vtu";
  REQUIRE(series.file_path(0) == file);

  const auto grid = read_vtu(file);
  const std::size_t n = frame.x.size();
  REQUIRE(grid->GetNumberOfPoints() == static_cast<vtkIdType>(n));
  REQUIRE(grid->GetNumberOfCells() == static_cast<vtkIdType>(n));
  long bad_cell = -1;
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(n) && bad_cell < 0; ++i) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCells()->GetCellAtId(i, size, ids);
    if (grid->GetCellType(i) != VTK_VERTEX || size != 1 || ids[0] != i) {
      bad_cell = static_cast<long>(i);
    }
  }
  CHECK(bad_cell == -1);

  long bad_point = -1;
  for (std::size_t i = 0; i < n && bad_point < 0; ++i) {
    double p[3];
    grid->GetPoint(static_cast<vtkIdType>(i), p);
    if (p[0] != frame.x[i] || p[1] != frame.y[i] || p[2] != 0.0) {
      bad_point = static_cast<long>(i);
    }
  }
  CHECK(bad_point == -1);
  CHECK(grid->GetPoints()->GetDataType() == VTK_DOUBLE);

  vtkPointData* data = grid->GetPointData();
  std::set<std::string> names;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
    names.insert(data->GetArrayName(a));
  }
  CHECK(names == std::set<std::string>{"type", "solid", "pressure", "density", "velocity",
                                       "vorticity", "mass", "volume", "neighbours", "kernel_sum",
                                       "mirror_node", "normal", "u_B"});
  check_scalar(data, "type", frame.type);
  check_scalar(data, "solid", frame.solid);
  check_scalar(data, "pressure", frame.pressure);
  check_scalar(data, "density", frame.density);
  check_vector(data, "velocity", frame.ux, frame.uy);
  check_scalar(data, "vorticity", frame.vorticity);
  check_scalar(data, "mass", frame.mass);
  check_scalar(data, "volume", frame.volume);
  check_scalar(data, "neighbours", frame.neighbours);
  check_scalar(data, "kernel_sum", frame.kernel_sum);
  check_vector(data, "mirror_node", frame.mirror_x, frame.mirror_y);
  check_vector(data, "normal", frame.normal_x, frame.normal_y);
  check_vector(data, "u_B", frame.uB_x, frame.uB_y);
  CHECK(time_value(grid) == frame.time);

  // Binary, ZLib-compressed (the frame's default), appended raw: what the header says.
  const std::string head = read_text(file).substr(0, 4096);
  CHECK(head.find("type=\"UnstructuredGrid\"") != std::string::npos);
  CHECK(head.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
  CHECK(head.find("format=\"appended\"") != std::string::npos);
  CHECK(head.find("<AppendedData encoding=\"raw\">") != std::string::npos);

  // Each compression the case may name is the file's, and reads back to the same values.
  const std::vector<std::pair<dsph::VtuCompression, std::string>> compressors = {
      {dsph::VtuCompression::lz4, "compressor=\"vtkLZ4DataCompressor\""},
      {dsph::VtuCompression::lzma, "compressor=\"vtkLZMADataCompressor\""},
      {dsph::VtuCompression::none, ""}};
  for (const auto& [compression, header] : compressors) {
    ParticleFrame other = frame;
    other.compression = compression;
    write_vtu(other, file);
    const std::string text = read_text(file).substr(0, 4096);
    INFO(dsph::name_of(dsph::vtu_compressions(), compression));
    if (header.empty())
      CHECK(text.find("compressor=") == std::string::npos);
    else
      CHECK(text.find(header) != std::string::npos);
    const auto again = read_vtu(file);
    check_scalar(again->GetPointData(), "pressure", frame.pressure);
  }
}

TEST_CASE("an empty particle frame is a valid .vtu with no points", "[vtk]") {
  ScratchFolder dir;
  VtkSeries series(dir.path, "particles");
  series.write(ParticleFrame{});
  const auto grid = read_vtu(series.file_path(0));
  CHECK(grid->GetNumberOfPoints() == 0);
  CHECK(grid->GetNumberOfCells() == 0);
}

TEST_CASE("trackers read back with their bands and velocities, in a series of their own", "[vtk]") {
  ScratchFolder dir;
  VtkSeries series(dir.path, "trackers");
  TrackerFrame f;
  f.time = 0.75;
  for (int k = 0; k < 50; ++k) {
    f.x.push_back(0.1 * k + 1.0 / 3.0);
    f.y.push_back(std::sin(k));
    f.ux.push_back(std::cos(k));
    f.uy.push_back(-1.0 / (k + 1));
    f.band.push_back(k % 4);
  }
  series.write(f);
  CHECK(fs::exists(dir.path / "trackers.pvd"));
  const auto grid = read_vtu(dir.path / "trackers" / "trackers_000000.vtu");
  REQUIRE(grid->GetNumberOfPoints() == 50);
  CHECK(grid->GetNumberOfCells() == 50);
  CHECK(grid->GetCellType(7) == VTK_VERTEX);
  CHECK(grid->GetPoint(7)[0] == f.x[7]);
  CHECK(grid->GetPoint(7)[1] == f.y[7]);
  check_scalar(grid->GetPointData(), "band", f.band);
  check_vector(grid->GetPointData(), "velocity", f.ux, f.uy);
  CHECK(time_value(grid) == 0.75);
  f.band.pop_back();
  CHECK_THROWS_AS(series.write(f), std::invalid_argument);
}

TEST_CASE("body outlines are closed polylines with their normals and names", "[vtk]") {
  ScratchFolder dir;
  OutlineFrame frame;
  frame.time = 0.75;
  frame.names = {"cylinder", "plate"};
  const std::size_t nodes = 40;
  const double pi = std::acos(-1.0);
  frame.nodes.resize(2);
  frame.normals.resize(2);
  for (std::size_t k = 0; k < nodes; ++k) {
    const double angle = 2.0 * pi * static_cast<double>(k) / nodes;
    frame.nodes[0].push_back({0.5 * std::cos(angle), 0.5 * std::sin(angle)});
    frame.normals[0].push_back({std::cos(angle), std::sin(angle)});
  }
  frame.nodes[1] = {{2.0, -0.1}, {2.2, -0.1}, {2.2, 0.1}, {2.0, 0.1}};
  frame.normals[1] = {{0.0, -1.0}, {1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};

  VtkSeries series(dir.path, "body");
  series.write(frame);
  const auto grid = read_vtu(dir.path / "body" / "body_000000.vtu");

  REQUIRE(grid->GetNumberOfPoints() == static_cast<vtkIdType>(nodes + 4));
  REQUIRE(grid->GetNumberOfCells() == 2);
  auto* normal = vtkDoubleArray::SafeDownCast(grid->GetPointData()->GetAbstractArray("normal"));
  auto* point_body = vtkIntArray::SafeDownCast(grid->GetPointData()->GetAbstractArray("body"));
  auto* cell_body = vtkIntArray::SafeDownCast(grid->GetCellData()->GetAbstractArray("body"));
  auto* names = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("body_names"));
  REQUIRE(normal != nullptr);
  REQUIRE(normal->GetNumberOfComponents() == 3);
  REQUIRE(point_body != nullptr);
  REQUIRE(cell_body != nullptr);
  REQUIRE(names != nullptr);
  REQUIRE(names->GetNumberOfValues() == 2);

  for (vtkIdType b = 0; b < 2; ++b) {
    INFO("body " << b);
    CHECK(grid->GetCellType(b) == VTK_POLY_LINE);
    CHECK(cell_body->GetValue(b) == b);
    CHECK(names->GetValue(b) == frame.names[static_cast<std::size_t>(b)]);
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCells()->GetCellAtId(b, size, ids);
    const auto& body_nodes = frame.nodes[static_cast<std::size_t>(b)];
    const auto& body_normals = frame.normals[static_cast<std::size_t>(b)];
    REQUIRE(size == static_cast<vtkIdType>(body_nodes.size() + 1));
    CHECK(ids[size - 1] == ids[0]); // closed
    for (std::size_t k = 0; k < body_nodes.size(); ++k) {
      double p[3];
      grid->GetPoint(ids[k], p);
      CHECK(p[0] == body_nodes[k][0]);
      CHECK(p[1] == body_nodes[k][1]);
      CHECK(p[2] == 0.0);
      CHECK(normal->GetComponent(ids[k], 0) == body_normals[k][0]);
      CHECK(normal->GetComponent(ids[k], 1) == body_normals[k][1]);
      CHECK(normal->GetComponent(ids[k], 2) == 0.0);
      CHECK(point_body->GetValue(ids[k]) == b);
    }
  }
  CHECK(time_value(grid) == 0.75);
  CHECK(grid->GetPointData()->GetAbstractArray("Cp") == nullptr); // none given, none written
}

TEST_CASE("body outlines carry pressure, Cp and Cf node by node when the frame has them", "[vtk]") {
  ScratchFolder dir;
  OutlineFrame frame;
  frame.names = {"a", "b"};
  frame.nodes = {{{0, 0}, {1, 0}, {0, 1}}, {{3, 0}, {4, 0}}};
  frame.normals = {{{0, -1}, {1, 0}, {-1, 0}}, {{0, 1}, {0, -1}}};
  frame.pressure = {{1.0, 2.0, 3.0}, {4.0, 5.0}};
  frame.Cp = {{-1.5, 0.25, 1.0}, {std::nan(""), 0.5}};
  frame.Cf = {{0.01, 0.02, 0.03}, {0.04, 0.05}};
  VtkSeries series(dir.path, "body");
  series.write(frame);
  const auto grid = read_vtu(dir.path / "body" / "body_000000.vtu");
  for (const auto& [name, values] :
       {std::pair<const char*, const std::vector<std::vector<double>>*>{"pressure",
                                                                        &frame.pressure},
        {"Cp", &frame.Cp},
        {"Cf", &frame.Cf}}) {
    INFO(name);
    auto* array = vtkDoubleArray::SafeDownCast(grid->GetPointData()->GetAbstractArray(name));
    REQUIRE(array != nullptr);
    REQUIRE(array->GetNumberOfTuples() == 5);
    vtkIdType id = 0;
    for (const std::vector<double>& body : *values)
      for (const double v : body) {
        const double read = array->GetValue(id++);
        CHECK(((std::isnan(v) && std::isnan(read)) || read == v));
      }
  }
  frame.Cf[1].pop_back();
  CHECK_THROWS_WITH(series.write(frame), Catch::Contains("one value per node of every body"));
}

TEST_CASE("the .pvd lists every file with its time, in order, relative to itself", "[vtk]") {
  ScratchFolder dir;
  const std::vector<double> times = {0.0, 0.1, 1.0 / 3.0, 2.5e-7, 12.0};
  VtkSeries series(dir.path, "particles");
  for (std::size_t i = 0; i < times.size(); ++i) {
    series.write(make_frame(20, 5, times[i], static_cast<unsigned>(i)));

    const std::string text = read_text(dir.path / "particles.pvd");
    CHECK(text.find("<VTKFile type=\"Collection\"") != std::string::npos);
    CHECK(text.find("<Collection>") != std::string::npos);
    CHECK(text.find("</Collection>") != std::string::npos);
    const auto sets = listed(text);
    REQUIRE(sets.size() == i + 1);
    for (std::size_t k = 0; k <= i; ++k) {
      INFO("data set " << k << " after " << i + 1 << " writes");
      char expected[64];
      std::snprintf(expected, sizeof expected, "particles/particles_%06zu.vtu", k);
      CHECK(sets[k].file == expected);
      CHECK(std::stod(sets[k].timestep) == times[k]); // the time, bit for bit
      CHECK(fs::is_regular_file(dir.path / sets[k].file));
    }
  }
  CHECK(read_pvd_times(series.pvd_path()) == times);
  // Each file carries its own time too.
  CHECK(time_value(read_vtu(series.file_path(2))) == times[2]);
}

TEST_CASE("files appear whole: no temporary file is left behind after a write", "[vtk]") {
  ScratchFolder dir;
  VtkSeries particles(dir.path, "particles");
  VtkSeries body(dir.path, "body");
  std::set<std::string> expected;
  for (std::size_t i = 0; i < 3; ++i) {
    particles.write(make_frame(50, 10, 0.1 * static_cast<double>(i), 7));
    body.write(OutlineFrame{0.1 * static_cast<double>(i),
                            {"square"},
                            {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}},
                            {{{0, -1}, {1, 0}, {0, 1}, {-1, 0}}},
                            {},
                            {},
                            {}});
    expected.insert("particles.pvd");
    expected.insert("body.pvd");
    expected.insert(fs::relative(particles.file_path(i), dir.path).string());
    expected.insert(fs::relative(body.file_path(i), dir.path).string());
    CHECK(files_under(dir.path) == expected);
  }
}

TEST_CASE("a restarted run continues the series from the frames its checkpoint kept", "[vtk]") {
  ScratchFolder dir;
  const std::vector<double> times = {0.0, 0.1, 0.2, 1.0 / 3.0};
  {
    VtkSeries first_run(dir.path, "particles");
    for (double t : times) {
      first_run.write(make_frame(10, 2, t, 3));
    }
  }
  // The checkpoint was taken after 3 frames; the run went on to write a 4th.
  VtkSeries restarted(dir.path, "particles");
  restarted.resume(3);
  CHECK(restarted.frames() == 3);
  CHECK(restarted.times() == std::vector<double>(times.begin(), times.begin() + 3));
  CHECK(read_pvd_times(restarted.pvd_path()) == restarted.times());
  CHECK_FALSE(fs::exists(restarted.file_path(3)));

  restarted.write(make_frame(10, 2, 0.3, 4));
  CHECK(restarted.frames() == 4);
  CHECK(read_pvd_times(restarted.pvd_path()) == std::vector<double>{0.0, 0.1, 0.2, 0.3});
  CHECK(time_value(read_vtu(restarted.file_path(3))) == 0.3);

  SECTION("with the times given, e.g. from the checkpoint") {
    VtkSeries again(dir.path, "particles");
    again.resume(2, {0.0, 0.1});
    CHECK(read_pvd_times(again.pvd_path()) == std::vector<double>{0.0, 0.1});
    CHECK_FALSE(fs::exists(again.file_path(2)));
  }
  SECTION("refused when the files or times are not there") {
    VtkSeries again(dir.path, "particles");
    CHECK_THROWS_AS(again.resume(3, {0.0, 0.1}), std::invalid_argument);
    fs::remove(again.file_path(1));
    CHECK_THROWS_WITH(again.resume(3),
                      Catch::Contains("particles_000001.vtu") && Catch::Contains("missing"));
  }
  SECTION("starting over at frame 0 needs no .pvd") {
    fs::remove(restarted.pvd_path());
    VtkSeries again(dir.path, "particles");
    again.resume(0);
    CHECK(again.frames() == 0);
    CHECK(read_pvd_times(again.pvd_path()).empty());
    CHECK_FALSE(fs::exists(again.file_path(0)));
  }
}

TEST_CASE("output that cannot be written is refused with the file's name", "[vtk]") {
  ScratchFolder dir;
  SECTION("a series name that is no file name") {
    CHECK_THROWS_AS(VtkSeries(dir.path, "a/b"), std::invalid_argument);
    CHECK_THROWS_AS(VtkSeries(dir.path, ""), std::invalid_argument);
    CHECK_THROWS_AS(VtkSeries(dir.path, ".."), std::invalid_argument);
  }
  SECTION("a folder that cannot be made") {
    std::ofstream(dir.path / "plain_file") << "x";
    CHECK_THROWS_WITH(VtkSeries(dir.path / "plain_file", "particles"),
                      Catch::Contains("plain_file"));
  }
  SECTION("a .vtu that VTK's writer cannot open") {
    VtkSeries series(dir.path, "particles");
    // A folder where the writer's temporary file would go.
    fs::create_directories(dir.path / "particles" /
                           (".particles_000000.vtu." + std::to_string(::getpid()) + ".tmp"));
    CHECK_THROWS_WITH(series.write(make_frame(5, 1, 0.0, 1)),
                      Catch::Contains("particles_000000.vtu"));
    CHECK(series.frames() == 0);
    CHECK_FALSE(fs::exists(series.file_path(0)));
  }
  SECTION("a .pvd that cannot be replaced") {
    VtkSeries series(dir.path, "particles");
    fs::create_directories(series.pvd_path()); // a folder in its place
    CHECK_THROWS_WITH(series.write(make_frame(5, 1, 0.0, 1)), Catch::Contains("particles.pvd"));
    CHECK(series.frames() == 0);
  }
  SECTION("a series folder removed under the writer") {
    VtkSeries series(dir.path, "particles");
    fs::remove_all(dir.path / "particles");
    CHECK_THROWS_WITH(series.write(make_frame(5, 1, 0.0, 1)),
                      Catch::Contains("particles_000000.vtu"));
  }
  SECTION("a frame whose arrays differ in length") {
    VtkSeries series(dir.path, "particles");
    ParticleFrame frame = make_frame(5, 1, 0.0, 1);
    frame.pressure.pop_back();
    CHECK_THROWS_WITH(series.write(frame), Catch::Contains("pressure"));
    CHECK(series.frames() == 0);
  }
  SECTION("a .pvd that is not a collection") {
    std::ofstream(dir.path / "other.pvd") << "<VTKFile type=\"UnstructuredGrid\"/>";
    CHECK_THROWS_WITH(read_pvd(dir.path / "other.pvd"), Catch::Contains("other.pvd"));
    CHECK_THROWS_WITH(read_pvd(dir.path / "absent.pvd"), Catch::Contains("absent.pvd"));
  }
}

TEST_CASE("writing a frame of 10^6 particles (the figure is printed, not asserted)",
          "[vtk][timing]") {
  ScratchFolder dir;
  const ParticleFrame frame = make_frame(900000, 100000, 1.0, 11);
  VtkSeries series(dir.path, "particles");
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  series.write(frame);
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  const auto bytes = fs::file_size(series.file_path(0));
  // CPU time too: on a shared machine the wall time says more about the load.
  WARN("one .vtu of 10^6 particles written in " << elapsed.count() << " s wall, " << cpu
                                                << " s CPU (" << static_cast<double>(bytes) / 1.0e6
                                                << " MB)");
  CHECK(bytes > 0);
}
