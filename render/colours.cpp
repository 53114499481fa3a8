// The diverging colour table of field pictures, computed once with VTK's Msh
// interpolation between the two end colours of colours.hpp.
#include "colours.hpp"

#include "detail/diverging_table.hpp"

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>

#include <cmath>

namespace dsph::render {

namespace detail {

const std::array<Rgb, diverging_table_size>& diverging_table() {
  static const std::array<Rgb, diverging_table_size> table = [] {
    vtkNew<vtkColorTransferFunction> map;
    map->SetColorSpaceToDiverging();
    const Rgb lo = colours::diverging_negative;
    const Rgb hi = colours::diverging_positive;
    map->AddRGBPoint(0.0, lo.r / 255.0, lo.g / 255.0, lo.b / 255.0);
    map->AddRGBPoint(1.0, hi.r / 255.0, hi.g / 255.0, hi.b / 255.0);
    std::array<Rgb, diverging_table_size> entries{};
    for (std::size_t i = 0; i < entries.size(); ++i) {
      double rgb[3];
      map->GetColor(static_cast<double>(i) / static_cast<double>(entries.size() - 1), rgb);
      auto byte = [](double c) { return static_cast<std::uint8_t>(std::lround(255.0 * c)); };
      entries[i] = Rgb{byte(rgb[0]), byte(rgb[1]), byte(rgb[2])};
    }
    return entries;
  }();
  return table;
}

std::size_t diverging_index(double value, double limit) {
  // The same bins as vtkLookupTable over [-limit, limit]: N equal bins, clamped.
  const double n = static_cast<double>(diverging_table_size);
  const double bin = (value + limit) * (n / (2.0 * limit));
  if (!(bin > 0.0)) {
    return 0;
  }
  if (bin >= n - 1.0) {
    return diverging_table_size - 1;
  }
  return static_cast<std::size_t>(bin);
}

} // namespace detail

Rgb diverging_colour(double value, double limit) {
  if (std::isnan(value)) {
    return colours::not_a_number;
  }
  return detail::diverging_table()[detail::diverging_index(value, limit)];
}

} // namespace dsph::render
