// A particle frame cut into pieces (one a rank): the .pvtu that joins them, read back by
// VTK's parallel reader, and a restarted series that drops later frames' pieces.
#include "io/particle_output.hpp"
#include "io/vtk_series.hpp"
#include "vtu_fixtures.hpp"

#include <catch2/catch.hpp>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkXMLPUnstructuredGridReader.h>

#include <type_traits>

using namespace dsph::io;
using namespace dsph::io::testing;

TEST_CASE("a frame written in pieces is one data set in a .pvtu, and a restart drops pieces",
          "[vtk]") {
  ScratchFolder dir;
  {
    VtkSeries series(dir.path, "particles");
    series.write(make_frame(20, 4, 0.0, 1)); // one process's frame, whole
    // Two frames of three pieces (ranks): the fluid cut in three, the ghosts with the first.
    for (std::size_t f = 1; f <= 2; ++f) {
      const ParticleFrame whole = make_frame(30, 6, 0.1 * static_cast<double>(f), 2);
      for (int piece = 0; piece < 3; ++piece) {
        ParticleFrame part = whole;
        auto keep = [&](auto& array) {
          std::remove_reference_t<decltype(array)> kept;
          for (std::size_t i = 0; i < array.size(); ++i)
            if (i < 30 ? static_cast<int>(i % 3) == piece : piece == 0)
              kept.push_back(array[i]);
          array = kept;
        };
        keep(part.x), keep(part.y), keep(part.type), keep(part.solid), keep(part.pressure);
        keep(part.density), keep(part.ux), keep(part.uy), keep(part.vorticity), keep(part.mass);
        keep(part.volume), keep(part.neighbours), keep(part.kernel_sum), keep(part.mirror_x);
        keep(part.mirror_y), keep(part.normal_x), keep(part.normal_y), keep(part.uB_x);
        keep(part.uB_y);
        write_vtu(part, VtkSeries::piece_path(dir.path, "particles", f, piece).string());
      }
      series.write_pieces(whole.time, 3);
    }
    const std::vector<PvdEntry> entries = read_pvd(series.pvd_path());
    REQUIRE(entries.size() == 3);
    CHECK(entries[0].file == "particles/particles_000000.vtu");
    CHECK(entries[1].file == "particles/particles_000001.pvtu");
    CHECK(entries[2].time == 0.2);
    // VTK's parallel reader joins the pieces: every particle, every array.
    vtkNew<vtkXMLPUnstructuredGridReader> reader;
    reader->SetFileName(series.pvtu_path(1).string().c_str());
    reader->Update();
    REQUIRE(reader->GetErrorCode() == vtkErrorCode::NoError);
    vtkUnstructuredGrid* grid = reader->GetOutput();
    CHECK(grid->GetNumberOfPoints() == 36);
    CHECK(grid->GetNumberOfCells() == 36);
    const auto grid_whole = read_vtu(series.file_path(0));
    REQUIRE(grid->GetPointData()->GetNumberOfArrays() ==
            grid_whole->GetPointData()->GetNumberOfArrays());
    for (int k = 0; k < grid_whole->GetPointData()->GetNumberOfArrays(); ++k) {
      vtkDataArray* expected = grid_whole->GetPointData()->GetArray(k);
      vtkDataArray* read = grid->GetPointData()->GetArray(expected->GetName());
      INFO(expected->GetName());
      REQUIRE(read != nullptr);
      CHECK(read->GetNumberOfComponents() == expected->GetNumberOfComponents());
      CHECK(read->GetDataType() == expected->GetDataType());
    }
    double total_mass = 0.0, expected_mass = 0.0;
    vtkDataArray* mass = grid->GetPointData()->GetArray("mass");
    for (vtkIdType i = 0; i < 36; ++i)
      total_mass += mass->GetTuple1(i);
    for (double m : make_frame(30, 6, 0.1, 2).mass)
      expected_mass += m;
    CHECK(total_mass == Approx(expected_mass).epsilon(1e-14));
  }
  // A restart from a checkpoint after 2 frames, on any number of ranks.
  VtkSeries restarted(dir.path, "particles");
  restarted.resume(2);
  CHECK(read_pvd(restarted.pvd_path()).back().file == "particles/particles_000001.pvtu");
  CHECK(fs::exists(VtkSeries::piece_path(dir.path, "particles", 1, 2)));
  CHECK_FALSE(fs::exists(restarted.pvtu_path(2)));
  for (int piece = 0; piece < 3; ++piece)
    CHECK_FALSE(fs::exists(VtkSeries::piece_path(dir.path, "particles", 2, piece)));
  // ... and a frame that names a missing file is refused.
  fs::remove(restarted.pvtu_path(1));
  VtkSeries again(dir.path, "particles");
  CHECK_THROWS_WITH(again.resume(2), Catch::Contains("particles_000001.pvtu' is missing"));
}
