// PNG line charts of time series (ledger powers and energies, forces), drawn with VTK's
// charts. Plain data in; the chart knows nothing of what the series mean.
#pragma once

#include <string>
#include <vector>

namespace dsph::render {

// One curve: y[i] against x[i], joined in the order given. NaN or infinite points break
// the curve there. The name appears in the legend.
struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
};

// Draws every series as a 2 px line on a white background, the index-th one in
// series_colour(index) (dashed from the tenth on, see render/colours.hpp), with a legend
// in the first corner of the plot (top right, top left, bottom right, bottom left) where
// it hides no curve, or, if every corner holds one, at the top right above the curves
// (the y axis is then raised to leave it a band of its own); the title above, and axis
// titles that should carry units ("t U/D [-]", "power [W/m]"). The axes fit all the data. A series
// with fewer than two points is left out (a line needs two), legend included, but keeps its colour
// slot so that the others keep theirs. Written like the particle pictures: temporary name in the
// same folder, then renamed. Throws std::invalid_argument when a series has x and y of different
// lengths or the size is not positive, and std::runtime_error when the picture cannot be made or
// written.
void render_chart_png(const std::string& path, const std::string& title, const std::string& x_title,
                      const std::string& y_title, const std::vector<Series>& series,
                      int width = 1200, int height = 700);

} // namespace dsph::render
