// Tracker and field pictures: a point cloud on the shared scene, coloured directly by band
// or through the diverging lookup table, plus the field's scalar bar.
#include "render/particle_pictures.hpp"

#include "render/colours.hpp"
#include "render/detail/diverging_table.hpp"
#include "render/detail/layout.hpp"
#include "render/detail/picture_window.hpp"
#include "render/detail/scene.hpp"
#include "render/detail/text_style.hpp"

#include <vtkActor.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace dsph::render {

namespace {

vtkSmartPointer<vtkLookupTable> diverging_lookup_table(double limit) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  const auto& entries = detail::diverging_table();
  table->SetNumberOfTableValues(static_cast<vtkIdType>(entries.size()));
  table->SetTableRange(-limit, limit);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    table->SetTableValue(static_cast<vtkIdType>(i), entries[i].r / 255.0, entries[i].g / 255.0,
                         entries[i].b / 255.0, 1.0);
  }
  const Rgb nan = colours::not_a_number;
  table->SetNanColor(nan.r / 255.0, nan.g / 255.0, nan.b / 255.0, 1.0);
  return table;
}

vtkSmartPointer<vtkRenderer> make_colour_bar_renderer(const detail::Layout& layout,
                                                      vtkLookupTable* table,
                                                      const std::string& title) {
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  const double w = layout.width;
  const double h = layout.height;
  renderer->SetViewport(layout.colour_bar.x0 / w, layout.colour_bar.y0 / h,
                        layout.colour_bar.x1 / w, layout.colour_bar.y1 / h);
  const Rgb bg = colours::background;
  renderer->SetBackground(bg.r / 255.0, bg.g / 255.0, bg.b / 255.0);

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(table);
  bar->SetTitle(title.c_str());
  bar->SetMaximumNumberOfColors(static_cast<int>(detail::diverging_table_size));
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%-#.3g");
  bar->SetOrientationToVertical();
  bar->UnconstrainedFontSizeOn();
  const int font = layout.font_size;
  detail::style_text(bar->GetTitleTextProperty(), font);
  detail::style_text(bar->GetLabelTextProperty(), std::max(10, (font * 4) / 5));
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(0.08, 0.04);
  bar->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPosition2Coordinate()->SetValue(0.9, 0.92);
  bar->SetBarRatio(0.25);
  renderer->AddActor2D(bar);
  return renderer;
}

} // namespace

double automatic_field_limit(const std::vector<double>& value) {
  std::vector<double> magnitude;
  magnitude.reserve(value.size());
  for (double v : value) {
    if (std::isfinite(v)) {
      magnitude.push_back(std::abs(v));
    }
  }
  if (magnitude.empty()) {
    return 1.0;
  }
  const auto rank = static_cast<std::size_t>(0.995 * static_cast<double>(magnitude.size() - 1));
  std::nth_element(magnitude.begin(), magnitude.begin() + static_cast<std::ptrdiff_t>(rank),
                   magnitude.end());
  const double limit = magnitude[rank];
  return limit > 0.0 ? limit : 1.0;
}

void render_trackers_png(const std::string& path, const Frame& frame, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<int>& band,
                         double point_size_world) {
  validate(frame);
  detail::check_lengths(x.size(), y.size(), "y");
  detail::check_lengths(x.size(), band.size(), "band");
  const detail::Layout layout = detail::particle_layout(frame, false);

  detail::PictureWindow picture(frame.width, frame.height); // first: outlives the VTK objects
  auto cloud = detail::make_point_cloud(frame, x, y);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("band colour");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(band.size()));
  unsigned char* p = rgb->GetPointer(0);
  for (std::size_t i = 0; i < band.size(); ++i) {
    const Rgb c = band_colour(band[i]);
    p[3 * i] = c.r;
    p[3 * i + 1] = c.g;
    p[3 * i + 2] = c.b;
  }
  cloud->GetPointData()->SetScalars(rgb);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();

  auto renderer = detail::make_scene_renderer(frame, layout);
  renderer->AddActor(
      detail::make_points_actor(mapper, detail::point_size_pixels(layout, point_size_world)));
  picture.window()->AddRenderer(renderer);
  picture.write_png(path);
}

void render_field_png(const std::string& path, const Frame& frame, const std::vector<double>& x,
                      const std::vector<double>& y, const std::vector<double>& value,
                      const std::string& title, double point_size_world, double limit) {
  validate(frame);
  detail::check_lengths(x.size(), y.size(), "y");
  detail::check_lengths(x.size(), value.size(), "value");
  if (!(limit > 0.0) || !std::isfinite(limit)) {
    limit = automatic_field_limit(value);
  }
  const detail::Layout layout = detail::particle_layout(frame, true);

  detail::PictureWindow picture(frame.width, frame.height); // first: outlives the VTK objects
  auto cloud = detail::make_point_cloud(frame, x, y);
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName(title.c_str());
  scalars->SetNumberOfValues(static_cast<vtkIdType>(value.size()));
  std::copy(value.begin(), value.end(), scalars->GetPointer(0));
  cloud->GetPointData()->SetScalars(scalars);

  auto table = diverging_lookup_table(limit);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToMapScalars();
  mapper->SetLookupTable(table);
  mapper->UseLookupTableScalarRangeOn();

  auto renderer = detail::make_scene_renderer(frame, layout);
  renderer->AddActor(
      detail::make_points_actor(mapper, detail::point_size_pixels(layout, point_size_world)));
  picture.window()->AddRenderer(renderer);
  picture.window()->AddRenderer(make_colour_bar_renderer(layout, table, title));
  picture.write_png(path);
}

} // namespace dsph::render
