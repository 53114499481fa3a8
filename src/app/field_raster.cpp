// One Shepard interpolation per cell centre, rows in parallel.
#include "field_raster.hpp"

#include "neighbour_grid.hpp"
#include "parallel.hpp"
#include "probes.hpp"

namespace dsph::app {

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
  FieldRasters r;
  for (render::Raster* raster : {&r.vorticity, &r.pressure}) {
    raster->nx = nx;
    raster->ny = ny;
    raster->value.assign(static_cast<std::size_t>(nx) * ny, 0.0);
  }
  const double sx = c.domain.length(0) / nx, sy = c.domain.length(1) / ny;
  parallel_for(ny, [&](std::ptrdiff_t j) {
    for (int i = 0; i < nx; ++i) {
      const Vec x(c.domain.lo[0] + (i + 0.5) * sx, c.domain.lo[1] + (j + 0.5) * sy);
      const ProbeValues v = shepard_probe(x, kernel, grid, f);
      const std::size_t k = static_cast<std::size_t>(j) * nx + i;
      r.vorticity.value[k] = v.omega;
      r.pressure.value[k] = v.p - c.fluid.p_background;
    }
  });
  return r;
}

} // namespace dsph::app
