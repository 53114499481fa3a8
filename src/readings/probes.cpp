// Shepard interpolation at one point over the 3 x 3 cell block around it.
#include "probes.hpp"

#include "base/input_error.hpp"

#include <cmath>
#include <sstream>

namespace dsph {

ProbeValues shepard_probe(const Vec& x_in, const WendlandC2& kernel, const NeighbourGrid& grid,
                          const ProbeFields& f) {
  const Domain& domain = grid.domain();
  Vec x;
  for (int a = 0; a < dim; ++a)
    x[a] = domain.wrap(a, x_in[a]);
  const double support2 = grid.support() * grid.support();
  double weight = 0, u = 0, v = 0, p = 0, omega = 0;
  grid.for_each_block_cell(grid.cell_of(x), [&](int c, double sx, double sy) {
    const auto [first, last] = grid.cell_range(c);
    for (std::int32_t k = first; k < last; ++k) {
      const std::int32_t j = grid.sorted()[k];
      const double dx = (x[0] - f.r[0][j]) - sx, dy = (x[1] - f.r[1][j]) - sy;
      const double r2 = dx * dx + dy * dy;
      if (r2 >= support2)
        continue;
      const double w = kernel.value(std::sqrt(r2)) * f.volume[j];
      weight += w;
      u += w * f.u[0][j];
      v += w * f.u[1][j];
      p += w * f.pressure[j];
      omega += w * f.vorticity[j];
    }
  });
  if (!(weight > 0.0))
    return {};
  return {u / weight, v / weight, p / weight, omega / weight};
}

void check_probes(const Case& c, const std::vector<Solid>& solids) {
  for (const Case::Probe& probe : c.probes)
    for (std::size_t k = 0; k < probe.points.size(); ++k)
      for (const Solid& s : solids)
        if (!s.is_walls() && inside_outline(s, RigidState{}, probe.points[k])) {
          std::ostringstream m;
          m << "probe '" << probe.name << "': ";
          if (probe.line)
            m << "its point " << k << " of " << probe.points.size() << ", ";
          m << "(" << probe.points[k][0] << ", " << probe.points[k][1] << ") m, lies inside body '"
            << s.name << "' at the start; a probe reads the fluid";
          throw InputError(m.str());
        }
}

} // namespace dsph
