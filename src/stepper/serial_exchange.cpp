// One process's exchange: its own particles are all the fluid.
#include "serial_exchange.hpp"

#include "neighbours/parallel.hpp"

namespace dsph {

Energies SerialExchange::initial_energies(const StateView<const double>& y, const double* mass,
                                          std::size_t n, const SchemeParameters& scheme) const {
  return compute_energies(y, mass, n, scheme.eos, scheme.gravity);
}

StagePoints SerialExchange::gather(const StateLayout& layout, const StateView<const double>& y,
                                   const StateView<double>& dydt, const double* mass,
                                   const std::vector<std::int32_t>& home) {
  return StagePoints{layout, y, dydt, mass, home.data(), nullptr};
}

std::vector<double> SerialExchange::sum(const std::vector<double>& partials, std::size_t slots) {
  return sum_in_order(partials, slots);
}

} // namespace dsph
