// Line charts with vtkChartXY in a vtkContextView that renders into the off-screen
// OSMesa window instead of the X window the view would make for itself.
#include "render/chart.hpp"

#include "render/colours.hpp"
#include "render/detail/picture_window.hpp"
#include "render/detail/text_style.hpp"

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
  chart->SetShowLegend(true);
  chart->GetLegend()->SetLabelSize(font);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);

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
  double y_range[2];
  if (padded_y_range(series, y_range)) {
    chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::LEFT)->SetRange(y_range);
  }
  picture.write_png(path);
}

} // namespace dsph::render
