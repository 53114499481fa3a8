// The Taylor-Green vortex's set-up (docs/references.md): the periodic unit square at
// Re = 100 (U = L = 1, nu = 0.01), c0 = 10 U, to t = 1, at dx = 1/n.
#pragma once

#include "base/case.hpp"

namespace dsph::test {

inline Case taylor_green_box(int n, double h_over_dx) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  c.resolution.dx = 1.0 / n;
  c.resolution.h_over_dx = h_over_dx;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  c.time.end = 1.0;
  c.initial.flow = InitialFlow::taylor_green;
  return c;
}

} // namespace dsph::test
