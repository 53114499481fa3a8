// What the .vtu tests share: a scratch folder, a particle frame whose values would show
// a lossy path, and VTK's reader of a .vtu.
#pragma once

#include "io/particle_output.hpp"

#include <catch2/catch.hpp>

#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

namespace dsph::io::testing {

namespace fs = std::filesystem;

// A fresh folder per test, removed at the end.
struct ScratchFolder {
  ScratchFolder() {
    static int count = 0;
    path = fs::temp_directory_path() /
           ("deltasph_io_vtk_" + std::to_string(::getpid()) + "_" + std::to_string(count++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  fs::path path;
};

// n_fluid fluid particles then n_ghost ghosts of two solids; every value differs from
// its neighbours and most are not short decimals, so a lossy path would show.
inline ParticleFrame make_frame(std::size_t n_fluid, std::size_t n_ghost, double time,
                                unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const std::size_t n = n_fluid + n_ghost;
  ParticleFrame f;
  f.time = time;
  for (std::size_t i = 0; i < n; ++i) {
    const bool ghost = i >= n_fluid;
    f.x.push_back(2.0 * uniform(random));
    f.y.push_back(uniform(random));
    f.type.push_back(ghost ? 1 : 0);
    f.solid.push_back(ghost ? static_cast<int>(i % 2) : -1);
    f.pressure.push_back(1.0e3 * uniform(random));
    f.density.push_back(1000.0 + uniform(random));
    f.ux.push_back(uniform(random));
    f.uy.push_back(uniform(random));
    f.vorticity.push_back(10.0 * uniform(random));
    f.mass.push_back(1.0e-3 * (1.5 + uniform(random)));
    f.volume.push_back(1.0e-6 * (1.5 + uniform(random)));
    f.neighbours.push_back(static_cast<int>(20 + i % 17));
    f.kernel_sum.push_back(ghost ? 0.0 : 0.9 + 0.2 * uniform(random));
    f.mirror_x.push_back(ghost ? uniform(random) : 0.0);
    f.mirror_y.push_back(ghost ? uniform(random) : 0.0);
    f.normal_x.push_back(ghost ? uniform(random) : 0.0);
    f.normal_y.push_back(ghost ? uniform(random) : 0.0);
    f.uB_x.push_back(ghost ? uniform(random) : 0.0);
    f.uB_y.push_back(ghost ? uniform(random) : 0.0);
  }
  return f;
}

inline vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const fs::path& file) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == vtkErrorCode::NoError);
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  REQUIRE(grid != nullptr);
  return grid;
}

} // namespace dsph::io::testing
