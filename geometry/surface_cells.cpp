// Splitting the cells a body's surface cuts (src/bodies/surface_cells.hpp).
#include "surface_cells.hpp"

#include "bodies/solid.hpp"

#include <algorithm>
#include <cmath>

namespace dsph::geometry {

double clipped_area(const std::vector<Vec>& polygon, const Vec& lo, const Vec& hi) {
  std::vector<Vec> in = polygon, out;
  for (int side = 0; side < 4; ++side) {
    const int a = side / 2;
    const bool upper = side % 2 == 1;
    const double bound = upper ? hi[a] : lo[a];
    auto kept = [&](const Vec& p) { return upper ? p[a] <= bound : p[a] >= bound; };
    out.clear();
    for (std::size_t k = 0; k < in.size(); ++k) {
      const Vec& p = in[k];
      const Vec& q = in[(k + 1) % in.size()];
      if (kept(p))
        out.push_back(p);
      if (kept(p) != kept(q))
        out.push_back(p + (bound - p[a]) / (q[a] - p[a]) * (q - p));
    }
    in.swap(out);
    if (in.size() < 3)
      return 0.0;
  }
  return std::abs(outline_area(in));
}

std::vector<double> split_surface_cells(const Lattice& lattice, const std::vector<char>& not_fluid,
                                        const Shape& shape, const GhostLayer& ghosts,
                                        std::vector<double>& point_area) {
  const double dx = lattice.dx, cell = dx * dx;
  // The window: the body's bounds and a cell more, within the tank.
  const Box b = shape.bounds();
  const long i0 = std::max(0L, lattice.first_from(0, b.lo.x()) - 2),
             i1 = std::min(lattice.count[0] - 1, lattice.last_upto(0, b.hi.x()) + 2),
             j0 = std::max(0L, lattice.first_from(1, b.lo.y()) - 2),
             j1 = std::min(lattice.count[1] - 1, lattice.last_upto(1, b.hi.y()) + 2);
  const long ni = i1 - i0 + 1, nj = j1 - j0 + 1;
  auto in_window = [&](long i, long j) { return i >= i0 && i <= i1 && j >= j0 && j <= j1; };
  auto local = [&](long i, long j) { return static_cast<std::size_t>((j - j0) * ni + (i - i0)); };
  auto removed = [&](long i, long j) { return not_fluid[lattice.flat(i, j)] != 0; };

  // Each cell's solid part; then what each point stands for: its own kind's part of its
  // cell, and a share of the other kind's part of each neighbouring cell of the other kind.
  const Vec half(0.5 * dx, 0.5 * dx);
  std::vector<double> stands_for(static_cast<std::size_t>(ni * nj), 0.0);
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      const bool ghost = removed(i, j);
      long partners = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if ((di || dj) && in_window(i + di, j + dj) && removed(i + di, j + dj) != ghost)
            ++partners;
      if (partners == 0) { // no neighbour of the other kind: the cell stays whole
        stands_for[local(i, j)] += cell;
        continue;
      }
      const Vec p = lattice.point(i, j);
      const double solid_part = clipped_area(shape.outline(), p - half, p + half);
      const double own = ghost ? solid_part : cell - solid_part;
      stands_for[local(i, j)] += own;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if ((di || dj) && in_window(i + di, j + dj) && removed(i + di, j + dj) != ghost)
            stands_for[local(i + di, j + dj)] += (cell - own) / static_cast<double>(partners);
    }

  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i)
      if (!removed(i, j))
        point_area[lattice.flat(i, j)] = stands_for[local(i, j)];
  std::vector<double> share(ghosts.size(), 1.0);
  for (std::size_t g = 0; g < ghosts.size(); ++g) {
    const Vec& x = ghosts.position[g];
    const long i = std::lround((x.x() - lattice.lo[0]) / dx - 0.5),
               j = std::lround((x.y() - lattice.lo[1]) / dx - 0.5);
    if (in_window(i, j))
      share[g] = stands_for[local(i, j)] / cell;
  }
  return share;
}

} // namespace dsph::geometry
