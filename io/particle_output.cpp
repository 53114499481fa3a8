// Builds VTK unstructured grids from particle and outline frames and writes them with
// VTK's own XML writer; see particle_output.hpp. The only file that touches VTK types.
#include "particle_output.hpp"

#include "base/atomic_file.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <stdexcept>

namespace dsph::io {
namespace {

// Keeps VTK's error text for our exception instead of letting VTK print it to stderr
// (VTK prints only when the object has no observer for the event).
class ErrorCatcher : public vtkCommand {
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* call_data) override {
    if (call_data != nullptr && message.empty()) {
      message = static_cast<const char*>(call_data);
    }
  }
  // The reason only, without VTK's "ClassName (0x...): " prefix.
  std::string reason() const {
    const auto start = message.find("): ");
    std::string text = start == std::string::npos ? message : message.substr(start + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) {
      text.pop_back();
    }
    return text;
  }
  std::string message;
};

template <class T> void check_length(const std::vector<T>& array, const char* name, std::size_t n) {
  if (array.size() != n) {
    throw std::invalid_argument("particle frame: '" + std::string(name) + "' has " +
                                std::to_string(array.size()) + " values, expected " +
                                std::to_string(n) + " (one per particle, like 'x')");
  }
}

void check_frame(const ParticleFrame& f) {
  const std::size_t n = f.x.size();
  check_length(f.y, "y", n);
  check_length(f.type, "type", n);
  check_length(f.solid, "solid", n);
  check_length(f.pressure, "pressure", n);
  check_length(f.density, "density", n);
  check_length(f.ux, "ux", n);
  check_length(f.uy, "uy", n);
  check_length(f.vorticity, "vorticity", n);
  check_length(f.mass, "mass", n);
  check_length(f.volume, "volume", n);
  check_length(f.neighbours, "neighbours", n);
  check_length(f.kernel_sum, "kernel_sum", n);
  check_length(f.mirror_x, "mirror_x", n);
  check_length(f.mirror_y, "mirror_y", n);
  check_length(f.normal_x, "normal_x", n);
  check_length(f.normal_y, "normal_y", n);
  check_length(f.uB_x, "uB_x", n);
  check_length(f.uB_y, "uB_y", n);
}

template <class Array, class T>
vtkSmartPointer<Array> scalar_array(const char* name, const std::vector<T>& values) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(1);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

// A 2D vector as VTK's 3-component vector with z = 0, which ParaView shows as arrows.
vtkSmartPointer<vtkDoubleArray> vector_array(const char* name, const std::vector<double>& a,
                                             const std::vector<double>& b) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(a.size()));
  double* out = array->GetPointer(0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    out[3 * i] = a[i];
    out[3 * i + 1] = b[i];
    out[3 * i + 2] = 0.0;
  }
  return array;
}

void add_time(vtkUnstructuredGrid* grid, double time) {
  vtkNew<vtkDoubleArray> array;
  array->SetName("TimeValue"); // the name ParaView's readers take as the data set's time
  array->SetNumberOfTuples(1);
  array->SetValue(0, time);
  grid->GetFieldData()->AddArray(array);
}

void write_grid(vtkUnstructuredGrid* grid, const std::string& path, VtuCompression compression) {
  AtomicFile file(path);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  vtkNew<ErrorCatcher> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  // The pipeline reports the writer's failure once more, from its executive.
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetInputData(grid);
  writer->SetFileName(file.temporary_path().c_str());
  // Raw appended binary: no base64 pass over the data, which keeps 10⁶ particles fast.
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  switch (compression) {
  case VtuCompression::zlib:
    writer->SetCompressorTypeToZLib();
    break;
  case VtuCompression::lz4:
    writer->SetCompressorTypeToLZ4();
    break;
  case VtuCompression::lzma:
    writer->SetCompressorTypeToLZMA();
    break;
  case VtuCompression::none:
    writer->SetCompressorTypeToNone();
    break;
  }
  writer->SetHeaderTypeToUInt64();
  const int written = writer->Write();
  if (written == 0 || writer->GetErrorCode() != vtkErrorCode::NoError || !errors->message.empty()) {
    std::string reason = errors->reason();
    if (reason.empty()) {
      reason = "VTK's writer failed (error code " + std::to_string(writer->GetErrorCode()) + ")";
    }
    throw std::runtime_error("cannot write '" + path + "': " + reason);
  }
  file.commit();
}

// Points (x[i], y[i], 0) with one vertex cell each: cell i holds point i.
vtkSmartPointer<vtkUnstructuredGrid> vertex_grid(const std::vector<double>& x,
                                                 const std::vector<double>& y) {
  const std::size_t n = x.size();
  const auto count = static_cast<vtkIdType>(n);
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(count);
  double* xyz = coordinates->GetPointer(0);
  for (std::size_t i = 0; i < n; ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 1] = y[i];
    xyz[3 * i + 2] = 0.0;
  }
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(count + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count; ++i) {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(count, count);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);

  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);
  return grid;
}

vtkSmartPointer<vtkUnstructuredGrid> particle_grid(const ParticleFrame& f) {
  check_frame(f);
  vtkSmartPointer<vtkUnstructuredGrid> grid = vertex_grid(f.x, f.y);
  vtkPointData* data = grid->GetPointData();
  data->AddArray(scalar_array<vtkIntArray>("type", f.type));
  data->AddArray(scalar_array<vtkIntArray>("solid", f.solid));
  data->AddArray(scalar_array<vtkDoubleArray>("pressure", f.pressure));
  data->AddArray(scalar_array<vtkDoubleArray>("density", f.density));
  data->SetVectors(vector_array("velocity", f.ux, f.uy));
  data->AddArray(scalar_array<vtkDoubleArray>("vorticity", f.vorticity));
  data->AddArray(scalar_array<vtkDoubleArray>("mass", f.mass));
  data->AddArray(scalar_array<vtkDoubleArray>("volume", f.volume));
  data->AddArray(scalar_array<vtkIntArray>("neighbours", f.neighbours));
  data->AddArray(scalar_array<vtkDoubleArray>("kernel_sum", f.kernel_sum));
  data->AddArray(vector_array("mirror_node", f.mirror_x, f.mirror_y));
  data->AddArray(vector_array("normal", f.normal_x, f.normal_y));
  data->AddArray(vector_array("u_B", f.uB_x, f.uB_y));
  add_time(grid, f.time);
  return grid;
}

// The XML name of a data array's type, as VTK's writer puts it in the pieces.
const char* xml_type(vtkDataArray* array) {
  switch (array->GetDataType()) {
  case VTK_INT:
    return "Int32";
  case VTK_DOUBLE:
    return "Float64";
  default:
    throw std::logic_error(std::string("particle_output: no XML type for the array ") +
                           array->GetName());
  }
}

} // namespace

void write_vtu(const ParticleFrame& f, const std::string& path) {
  write_grid(particle_grid(f), path, f.compression);
}

void write_particle_pvtu(const std::vector<std::string>& pieces, const std::string& path) {
  // The arrays the pieces carry: those of a particle frame's grid, with no particle in it.
  vtkSmartPointer<vtkUnstructuredGrid> grid = particle_grid(ParticleFrame{});
  vtkPointData* data = grid->GetPointData();
  std::ostringstream text;
  text << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt64\">\n"
       << "  <PUnstructuredGrid GhostLevel=\"0\">\n"
       << "    <PPointData Vectors=\"" << data->GetVectors()->GetName() << "\">\n";
  for (int k = 0; k < data->GetNumberOfArrays(); ++k) {
    vtkDataArray* array = data->GetArray(k);
    text << "      <PDataArray type=\"" << xml_type(array) << "\" Name=\"" << array->GetName()
         << "\"";
    if (array->GetNumberOfComponents() > 1)
      text << " NumberOfComponents=\"" << array->GetNumberOfComponents() << "\"";
    text << "/>\n";
  }
  text << "    </PPointData>\n"
       << "    <PPoints>\n"
       << "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
       << "    </PPoints>\n"
       << "    <PCells>\n"
       << "      <PDataArray type=\"Int64\" Name=\"connectivity\"/>\n"
       << "      <PDataArray type=\"Int64\" Name=\"offsets\"/>\n"
       << "      <PDataArray type=\"UInt8\" Name=\"types\"/>\n"
       << "    </PCells>\n";
  // The pieces' names are the series' own (letters, digits, '_', '-', '.'): no escaping.
  for (const std::string& piece : pieces)
    text << "    <Piece Source=\"" << piece << "\"/>\n";
  text << "  </PUnstructuredGrid>\n"
       << "</VTKFile>\n";
  write_file_atomically(path, text.str());
}

void write_vtu(const TrackerFrame& f, const std::string& path) {
  const std::size_t n = f.x.size();
  if (f.y.size() != n || f.band.size() != n || f.ux.size() != n || f.uy.size() != n)
    throw std::invalid_argument("tracker frame: x, y, ux, uy and band must have one value per "
                                "tracker");
  vtkSmartPointer<vtkUnstructuredGrid> grid = vertex_grid(f.x, f.y);
  vtkPointData* data = grid->GetPointData();
  data->AddArray(scalar_array<vtkIntArray>("band", f.band));
  data->SetVectors(vector_array("velocity", f.ux, f.uy));
  add_time(grid, f.time);
  write_grid(grid, path, f.compression);
}

void write_vtu(const OutlineFrame& f, const std::string& path) {
  const std::size_t bodies = f.names.size();
  if (f.nodes.size() != bodies || f.normals.size() != bodies) {
    throw std::invalid_argument("outline frame: " + std::to_string(bodies) + " names, " +
                                std::to_string(f.nodes.size()) + " node lists and " +
                                std::to_string(f.normals.size()) +
                                " normal lists; expected one of each per body");
  }
  std::size_t total = 0;
  for (std::size_t b = 0; b < bodies; ++b) {
    if (f.nodes[b].size() < 2 || f.normals[b].size() != f.nodes[b].size()) {
      throw std::invalid_argument("outline frame: body '" + f.names[b] + "' has " +
                                  std::to_string(f.nodes[b].size()) + " nodes and " +
                                  std::to_string(f.normals[b].size()) +
                                  " normals; expected at least 2 nodes, one normal each");
    }
    total += f.nodes[b].size();
  }
  for (const auto* distribution : {&f.pressure, &f.Cp, &f.Cf}) {
    if (distribution->empty())
      continue;
    bool fits = distribution->size() == bodies;
    for (std::size_t b = 0; fits && b < bodies; ++b)
      fits = (*distribution)[b].size() == f.nodes[b].size();
    if (!fits)
      throw std::invalid_argument("outline frame: a surface distribution (pressure, Cp, Cf) "
                                  "must have one value per node of every body");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(total));
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("normal");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(total));
  vtkNew<vtkIntArray> point_body;
  point_body->SetName("body");
  point_body->SetNumberOfTuples(static_cast<vtkIdType>(total));
  vtkNew<vtkIntArray> cell_body;
  cell_body->SetName("body");
  cell_body->SetNumberOfTuples(static_cast<vtkIdType>(bodies));
  vtkNew<vtkStringArray> names;
  names->SetName("body_names");
  names->SetNumberOfValues(static_cast<vtkIdType>(bodies));
  vtkNew<vtkCellArray> cells;

  vtkIdType next = 0;
  for (std::size_t b = 0; b < bodies; ++b) {
    const vtkIdType first = next;
    const auto& nodes = f.nodes[b];
    cells->InsertNextCell(static_cast<vtkIdType>(nodes.size() + 1));
    for (std::size_t k = 0; k < nodes.size(); ++k, ++next) {
      points->SetPoint(next, nodes[k][0], nodes[k][1], 0.0);
      normals->SetTuple3(next, f.normals[b][k][0], f.normals[b][k][1], 0.0);
      point_body->SetValue(next, static_cast<int>(b));
      cells->InsertCellPoint(next);
    }
    cells->InsertCellPoint(first); // closes the outline
    cell_body->SetValue(static_cast<vtkIdType>(b), static_cast<int>(b));
    names->SetValue(static_cast<vtkIdType>(b), f.names[b]);
  }

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_POLY_LINE, cells);
  grid->GetPointData()->SetNormals(normals);
  grid->GetPointData()->AddArray(point_body);
  for (const auto& [name, distribution] :
       {std::pair<const char*, const std::vector<std::vector<double>>*>{"pressure", &f.pressure},
        {"Cp", &f.Cp},
        {"Cf", &f.Cf}}) {
    if (distribution->empty())
      continue;
    std::vector<double> values;
    for (const std::vector<double>& body : *distribution)
      values.insert(values.end(), body.begin(), body.end());
    grid->GetPointData()->AddArray(scalar_array<vtkDoubleArray>(name, values));
  }
  grid->GetCellData()->AddArray(cell_body);
  grid->GetFieldData()->AddArray(names);
  add_time(grid, f.time);

  write_grid(grid, path, f.compression);
}

} // namespace dsph::io
