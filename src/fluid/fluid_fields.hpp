// Fields derived from the state at each Runge-Kutta stage and shared by the passes
// over the neighbours: pressure, volume, the renormalised density gradient and the
// shifting velocity.
#pragma once

#include "base/dimension.hpp"
#include "base/domain.hpp"
#include "scheme.hpp"
#include "stepper/state.hpp"

#include <vector>

namespace dsph {

struct FluidFields {
  // Positions wrapped into the periodic box; the state keeps them unwrapped so that
  // E_P = -sum m g.r stays continuous when a particle crosses a periodic side.
  PerAxis<std::vector<double>> position;
  std::vector<double> pressure;
  std::vector<double> volume;
  PerAxis<std::vector<double>> density_gradient;
  // du_shift of shifting.hpp, sized and filled by the density gradient's pass; empty
  // without shifting.
  PerAxis<std::vector<double>> shift_velocity;

  void resize(std::size_t n);
  // p_i from the equation of state and V_i = m_i / rho_i.
  void update_position(const Domain& domain, const PerAxis<const double*>& r, std::size_t n);
  void update_pressure_and_volume(const SchemeParameters& scheme, const double* rho,
                                  const double* mass, std::size_t n);
};

} // namespace dsph
