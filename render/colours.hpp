// Every colour the pictures of deltasph use, in one place so that pictures, documents and
// tests agree. All are 8-bit sRGB triples exactly as they appear in the PNG files.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace dsph::render {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

constexpr bool operator==(Rgb a, Rgb b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}
constexpr bool operator!=(Rgb a, Rgb b) {
  return !(a == b);
}

namespace colours {

// Pictures of particles (trackers and fields).
inline constexpr Rgb background{255, 255, 255}; // white, also the chart background
inline constexpr Rgb tank_outline{0, 0, 0};     // black rectangle, 2 px
inline constexpr Rgb body_fill{110, 110, 110};  // mid-dark grey, drawn over the particles
inline constexpr Rgb body_outline{0, 0, 0};     // black, 2 px
inline constexpr Rgb text{0, 0, 0};             // label, scalar bar and chart text

// Lagrangian tracker bands: blue and vermillion of the Okabe-Ito palette, told apart by
// colour-blind readers and both clear of the grey bodies and the white background.
inline constexpr Rgb band_0{0, 114, 178};
inline constexpr Rgb band_1{213, 94, 0};

// Field pictures: Moreland's cool-to-warm diverging map, symmetric about 0. The ends are
// the colours of -limit and +limit (values beyond are clamped to them); 0 is light grey.
inline constexpr Rgb diverging_negative{59, 76, 192};
inline constexpr Rgb diverging_zero{221, 221, 221};
inline constexpr Rgb diverging_positive{180, 4, 38};
inline constexpr Rgb not_a_number{0, 160, 0}; // a particle whose value is NaN

// Chart series, in order: Okabe-Ito blue, vermillion, bluish green, reddish purple,
// orange, sky blue, then brown, grey and dark purple (nine: the ledger's power plot has
// nine terms). Black is left to the axes and text, and yellow out for its poor contrast
// on white. Series 10 and later reuse the colours with dashes.
inline constexpr std::array<Rgb, 9> series{{{0, 114, 178},
                                            {213, 94, 0},
                                            {0, 158, 115},
                                            {204, 121, 167},
                                            {230, 159, 0},
                                            {86, 180, 233},
                                            {140, 86, 75},
                                            {127, 127, 127},
                                            {110, 40, 150}}};

} // namespace colours

// Colour of a tracker band: even bands get band_0, odd bands band_1.
constexpr Rgb band_colour(int band) {
  return (band % 2 == 0) ? colours::band_0 : colours::band_1;
}

// Colour of the index-th series of a chart (cycling through colours::series).
constexpr Rgb series_colour(std::size_t index) {
  return colours::series[index % colours::series.size()];
}

// Whether the index-th series is drawn dashed (once the colours have all been used).
constexpr bool series_dashed(std::size_t index) {
  return index >= colours::series.size();
}

// The colour a field value gets in a field picture whose colour range is [-limit, +limit]
// (limit > 0): the same 256-entry table the renderer uses, so tests and legends can
// predict pixels. NaN gives colours::not_a_number.
Rgb diverging_colour(double value, double limit);

} // namespace dsph::render
