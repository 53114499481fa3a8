// The 257-entry cool-to-warm table behind diverging_colour() and the field pictures'
// lookup table. Odd, so that value 0 falls on the middle entry, the map's neutral grey.
#pragma once

#include "render/colours.hpp"

#include <array>
#include <cstddef>

namespace dsph::render::detail {

inline constexpr std::size_t diverging_table_size = 257;

// Entry i is the map at (i / 256) of the way from colours::diverging_negative to
// colours::diverging_positive, rounded to bytes.
const std::array<Rgb, diverging_table_size>& diverging_table();

// Which entry `value` gets over [-limit, +limit] (limit > 0), as vtkLookupTable bins it.
std::size_t diverging_index(double value, double limit);

} // namespace dsph::render::detail
