// The right-hand side's parameters from a case.
#include "scheme.hpp"

#include "base/case.hpp"

namespace dsph {

SchemeParameters::SchemeParameters(const Case& c)
    : kernel(c.h()), eos{c.fluid.c0, c.fluid.rho0, c.fluid.p_background},
      mu(c.fluid.rho0 * c.fluid.nu), delta(c.scheme.delta),
      viscous_operator(c.scheme.viscous_operator), gravity(c.fluid.gravity),
      delta_renormalised(c.scheme.delta_renormalised), shifting(c.scheme.shifting),
      corner_continuity(c.scheme.corner_continuity), wall_transport(c.scheme.wall_transport),
      wall_layer(0.5 * c.resolution.dx) {
  if (shifting != Shifting::none)
    shift = ShiftingLaw(kernel, c.resolution.dx, c.reference.U);
}

} // namespace dsph
