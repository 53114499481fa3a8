// The tank's acoustic modes from its sides and c0.
#include "acoustic_modes.hpp"

#include <algorithm>
#include <cstdio>

namespace dsph {

std::vector<AcousticMode> tank_acoustic_modes(const Case& c, double f_max, int axis_only) {
  std::vector<AcousticMode> modes;
  const Domain& d = c.domain;
  for (int a = 0; a < dim; ++a) {
    if (axis_only >= 0 && a != axis_only)
      continue;
    const char axis = a == 0 ? 'x' : 'y';
    const double L = d.length(a);
    double first = 0.0, spacing = 0.0; // f_n = first + (n - 1) spacing
    const char* law = "";
    if (d.periodic[a]) {
      first = spacing = c.fluid.c0 / L;
      law = "c0 / L (periodic)";
    } else {
      int pressure_ends = 0;
      bool absorbing = false;
      for (int end = 0; end < 2; ++end) {
        const bool outflow = c.open.outflow && c.open.outflow->side == TankSide{a, end};
        if (!outflow)
          continue;
        if (c.open.outflow->treatment == OutflowTreatment::characteristic)
          absorbing = true;
        else
          ++pressure_ends;
      }
      if (absorbing)
        continue;
      if (pressure_ends == 0) {
        first = spacing = 0.5 * c.fluid.c0 / L;
        law = "c0 / 2L";
      } else if (pressure_ends == 1) {
        first = 0.25 * c.fluid.c0 / L;
        spacing = 0.5 * c.fluid.c0 / L;
        law = "(2n - 1) c0 / 4L";
      } else {
        first = spacing = 0.5 * c.fluid.c0 / L;
        law = "c0 / 2L (pressure at both ends)";
      }
    }
    for (int n = 1; first + (n - 1) * spacing <= f_max; ++n) {
      char name[96];
      std::snprintf(name, sizeof name, "n = %d along %c, %s", n, axis, law);
      modes.push_back({first + (n - 1) * spacing, a, name});
    }
  }
  std::sort(modes.begin(), modes.end(),
            [](const AcousticMode& p, const AcousticMode& q) { return p.frequency < q.frequency; });
  return modes;
}

} // namespace dsph
