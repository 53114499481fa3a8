// Line charts with vtkChartXY in a vtkContextView that renders into the off-screen
// OSMesa window instead of the X window the view would make for itself.
#include "chart.hpp"

#include "colours.hpp"
#include "detail/picture_window.hpp"
#include "detail/text_style.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dsph::render {

namespace {

void style_axis(vtkAxis* axis, const std::string& title, int font) {
  axis->SetTitle(title);
  detail::style_text(axis->GetTitleProperties(), font);
  detail::style_text(axis->GetLabelProperties(), (font * 7) / 8);
}

vtkSmartPointer<vtkTable> series_table(const Series& s) {
  vtkNew<vtkDoubleArray> xs;
  xs->SetName("x");
  xs->SetNumberOfValues(static_cast<vtkIdType>(s.x.size()));
  std::copy(s.x.begin(), s.x.end(), xs->GetPointer(0));
  vtkNew<vtkDoubleArray> ys;
  ys->SetName(s.name.c_str());
  ys->SetNumberOfValues(static_cast<vtkIdType>(s.y.size()));
  std::copy(s.y.begin(), s.y.end(), ys->GetPointer(0));
  auto table = vtkSmartPointer<vtkTable>::New();
  table->AddColumn(xs);
  table->AddColumn(ys);
  return table;
}

// The range of the finite y values, widened by 5 % each way so that no curve runs along
// the plot's frame; false if there is none.
bool padded_y_range(const std::vector<Series>& series, double range[2]) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Series& s : series) {
    if (s.x.size() < 2) {
      continue;
    }
    for (double y : s.y) {
      if (std::isfinite(y)) {
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    }
  }
  if (!(lo <= hi)) {
    return false;
  }
  const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(1e-12, 0.05 * std::abs(hi));
  range[0] = lo - pad;
  range[1] = hi + pad;
  return true;
}

// Where the legend goes so that it hides no curve. Its box is estimated in pixels (one
// row of the label font per series, the longest label, the line sample) against the plot
// area VTK leaves inside the title and axis labels, then tried in the four corners: the
// first corner no curve passes through gets it. If every corner holds data, the y range
// is raised until the curves leave a band at the top free for the legend.
struct LegendPlace {
  int horizontal = vtkChartLegend::RIGHT;
  int vertical = vtkChartLegend::TOP;
};

LegendPlace place_legend(const std::vector<Series>& series, double y_range[2], int width,
                         int height, int font) {
  std::size_t rows = 0, longest = 0;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  for (const Series& s : series) {
    if (s.x.size() < 2)
      continue;
    ++rows;
    longest = std::max(longest, s.name.size());
    for (const double x : s.x)
      if (std::isfinite(x)) {
        x_lo = std::min(x_lo, x);
        x_hi = std::max(x_hi, x);
      }
  }
  LegendPlace place;
  if (rows == 0 || !(x_lo < x_hi))
    return place;
  // The plot area: the title and the x axis take about 6 font heights, the y axis labels
  // and title about 7 font widths; the box is taken 15 % larger than estimated.
  const double plot_w = std::max(1.0, width - 7.0 * font),
               plot_h = std::max(1.0, height - 6.0 * font);
  const double box_w = std::min(1.0, 1.15 * (0.6 * font * longest + 4.0 * font) / plot_w);
  const double box_h = std::min(1.0, 1.15 * (rows * 1.25 * font + font) / plot_h);
  auto holds_data = [&](double fx0, double fx1, double fy0, double fy1) {
    const double x0 = x_lo + fx0 * (x_hi - x_lo), x1 = x_lo + fx1 * (x_hi - x_lo);
    const double y0 = y_range[0] + fy0 * (y_range[1] - y_range[0]);
    const double y1 = y_range[0] + fy1 * (y_range[1] - y_range[0]);
    auto inside = [&](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; };
    for (const Series& s : series)
      for (std::size_t k = 1; s.x.size() >= 2 && k < s.x.size(); ++k)
        for (int part = 0; part <= 8; ++part) { // points along the segment, ends included
          const double a = part / 8.0;
          if (inside((1 - a) * s.x[k - 1] + a * s.x[k], (1 - a) * s.y[k - 1] + a * s.y[k]))
            return true;
        }
    return false;
  };
  const std::pair<int, int> corners[] = {{vtkChartLegend::RIGHT, vtkChartLegend::TOP},
                                         {vtkChartLegend::LEFT, vtkChartLegend::TOP},
                                         {vtkChartLegend::RIGHT, vtkChartLegend::BOTTOM},
                                         {vtkChartLegend::LEFT, vtkChartLegend::BOTTOM}};
  for (const auto& [h, v] : corners) {
    const double fx0 = h == vtkChartLegend::RIGHT ? 1.0 - box_w : 0.0;
    const double fy0 = v == vtkChartLegend::TOP ? 1.0 - box_h : 0.0;
    if (!holds_data(fx0, fx0 + box_w, fy0, fy0 + box_h))
      return LegendPlace{h, v};
  }
  // A band at the top: the data keeps the lower (1 - box_h) of the plot.
  const double share = std::max(0.25, 1.0 - box_h);
  y_range[1] = y_range[0] + (y_range[1] - y_range[0]) / share;
  return place;
}

} // namespace

void render_chart_png(const std::string& path, const std::string& title, const std::string& x_title,
                      const std::string& y_title, const std::vector<Series>& series, int width,
                      int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::invalid_argument("render: chart size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not between 1 and 16384 a side");
  }
  for (const Series& s : series) {
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument("render: series '" + s.name + "' has " +
                                  std::to_string(s.x.size()) + " x values and " +
                                  std::to_string(s.y.size()) + " y values");
    }
  }
  const int font = std::clamp(std::min(width, height) / 40, 12, 36);

  detail::PictureWindow picture(width, height); // first: outlives the VTK objects
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(picture.window());
  const Rgb bg = colours::background;
  view->GetRenderer()->SetBackground(bg.r / 255.0, bg.g / 255.0, bg.b / 255.0);

  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  detail::style_text(chart->GetTitleProperties(), (font * 5) / 4, true);
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), x_title, font);
  style_axis(chart->GetAxis(vtkAxis::LEFT), y_title, font);
  double y_range[2];
  const bool have_range = padded_y_range(series, y_range);
  const LegendPlace legend =
      have_range ? place_legend(series, y_range, width, height, font) : LegendPlace{};
  chart->SetShowLegend(true);
  chart->GetLegend()->SetLabelSize(font);
  chart->GetLegend()->SetHorizontalAlignment(legend.horizontal);
  chart->GetLegend()->SetVerticalAlignment(legend.vertical);

  for (std::size_t i = 0; i < series.size(); ++i) {
    if (series[i].x.size() < 2) {
      continue; // VTK reports an error for a line of fewer than two points
    }
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(series_table(series[i]), 0, 1);
    line->SetLabel(series[i].name);
    const Rgb c = series_colour(i);
    line->SetColor(c.r, c.g, c.b, 255);
    line->SetWidth(2.0f);
    if (series_dashed(i)) {
      line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
  }
  if (have_range) {
    chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::LEFT)->SetRange(y_range);
  }
  picture.write_png(path);
}

} // namespace dsph::render
