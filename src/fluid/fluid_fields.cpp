// Pointwise derived fields of the fluid particles.
#include "fluid_fields.hpp"

#include "neighbours/parallel.hpp"

namespace dsph {

void FluidFields::resize(std::size_t n) {
  for (auto& x : position)
    x.resize(n);
  pressure.resize(n);
  volume.resize(n);
  for (auto& g : density_gradient)
    g.resize(n);
}

void FluidFields::update_position(const Domain& domain, const PerAxis<const double*>& r,
                                  std::size_t n) {
  for (int a = 0; a < dim; ++a) {
    double* x = position[a].data();
    const double* x0 = r[a];
    parallel_for(static_cast<std::ptrdiff_t>(n),
                 [=, &domain](std::ptrdiff_t i) { x[i] = domain.wrap(a, x0[i]); });
  }
}

void FluidFields::update_pressure_and_volume(const SchemeParameters& scheme, const double* rho,
                                             const double* mass, std::size_t n) {
  double* p = pressure.data();
  double* V = volume.data();
  const LinearEquationOfState eos = scheme.eos;
  parallel_for(static_cast<std::ptrdiff_t>(n), [=](std::ptrdiff_t i) {
    p[i] = eos.pressure(rho[i]);
    V[i] = mass[i] / rho[i];
  });
}

} // namespace dsph
