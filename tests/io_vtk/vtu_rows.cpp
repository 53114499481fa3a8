// vtu_rows FILE.vtu|FILE.pvtu: every point of a particle file (a .pvtu's pieces joined by
// VTK's parallel reader) as one line of its coordinates and every point array's values in
// hexadecimal floating point (exact), the lines sorted, after a line naming the arrays:
// two files print the same text when they hold the same particles with the same values
// bit for bit, in any order and cut into any pieces. Exit 1 if VTK cannot read FILE.
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

template <class Reader> vtkUnstructuredGrid* read(Reader* reader, const std::string& file) {
  reader->SetFileName(file.c_str());
  reader->Update();
  return reader->GetErrorCode() == vtkErrorCode::NoError ? reader->GetOutput() : nullptr;
}

std::string hex(double v) {
  char text[40];
  std::snprintf(text, sizeof text, " %a", v);
  return text;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: vtu_rows FILE.vtu|FILE.pvtu\n";
    return 1;
  }
  const std::string file = argv[1];
  vtkNew<vtkXMLUnstructuredGridReader> whole;
  vtkNew<vtkXMLPUnstructuredGridReader> pieces;
  vtkUnstructuredGrid* grid = file.size() > 5 && file.substr(file.size() - 5) == ".pvtu"
                                  ? read(pieces.Get(), file)
                                  : read(whole.Get(), file);
  if (grid == nullptr) {
    std::cerr << "vtu_rows: VTK cannot read " << file << "\n";
    return 1;
  }
  vtkPointData* data = grid->GetPointData();
  std::string names = "x y z";
  for (int k = 0; k < data->GetNumberOfArrays(); ++k)
    names += std::string(" ") + data->GetArray(k)->GetName();
  std::vector<std::string> rows;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    double x[3];
    grid->GetPoint(i, x);
    std::string row = hex(x[0]) + hex(x[1]) + hex(x[2]);
    for (int k = 0; k < data->GetNumberOfArrays(); ++k) {
      vtkDataArray* array = data->GetArray(k);
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
        row += hex(array->GetComponent(i, c));
    }
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end());
  std::cout << names << "\n";
  for (const std::string& row : rows)
    std::cout << row << "\n";
  return 0;
}
