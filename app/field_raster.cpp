// One Shepard interpolation per cell centre, rows in parallel.
#include "field_raster.hpp"

#include "neighbours/neighbour_grid.hpp"
#include "neighbours/parallel.hpp"
#include "readings/probes.hpp"

namespace dsph::app {

namespace {

FieldRasters empty_rasters(std::array<int, 2> size) {
  FieldRasters r;
  for (render::Raster* raster : {&r.vorticity, &r.pressure}) {
    raster->nx = size[0];
    raster->ny = size[1];
    raster->value.assign(static_cast<std::size_t>(size[0]) * size[1], 0.0);
  }
  return r;
}

// The centre of raster cell (i, j).
Vec cell_centre(const Case& c, std::array<int, 2> size, int i, int j) {
  const double sx = c.domain.length(0) / size[0], sy = c.domain.length(1) / size[1];
  return Vec(c.domain.lo[0] + (i + 0.5) * sx, c.domain.lo[1] + (j + 0.5) * sy);
}

} // namespace

FieldRasters field_rasters(Simulation& sim, std::array<int, 2> size) {
  const Case& c = sim.case_data();
  std::vector<Vec> centres;
  centres.reserve(static_cast<std::size_t>(size[0]) * size[1]);
  for (int j = 0; j < size[1]; ++j)
    for (int i = 0; i < size[0]; ++i)
      centres.push_back(cell_centre(c, size, i, j));
  const std::vector<ProbeValues> v = sim.interpolate(centres, Simulation::Readers::first_rank);
  FieldRasters r = empty_rasters(size);
  for (std::size_t k = 0; k < v.size(); ++k) {
    r.vorticity.value[k] = v[k].omega;
    r.pressure.value[k] = v[k].p - c.fluid.p_background;
  }
  return r;
}

FieldRasters field_rasters(const Case& c, const io::ParticleFrame& particles, std::size_t fluid,
                           std::array<int, 2> size) {
  const double h = c.resolution.h_over_dx * c.resolution.dx;
  const WendlandC2 kernel(h);
  NeighbourGrid grid(c.domain, kernel.support());
  grid.build({particles.x.data(), particles.y.data()}, fluid);
  const ProbeFields f{{particles.x.data(), particles.y.data()},
                      {particles.ux.data(), particles.uy.data()},
                      particles.pressure.data(),
                      particles.volume.data(),
                      particles.vorticity.data()};
  const auto [nx, ny] = size;
  FieldRasters r = empty_rasters(size);
  parallel_for(ny, [&](std::ptrdiff_t j) {
    for (int i = 0; i < nx; ++i) {
      const ProbeValues v =
          shepard_probe(cell_centre(c, size, i, static_cast<int>(j)), kernel, grid, f);
      const std::size_t k = static_cast<std::size_t>(j) * nx + i;
      r.vorticity.value[k] = v.omega;
      r.pressure.value[k] = v.p - c.fluid.p_background;
    }
  });
  return r;
}

} // namespace dsph::app
