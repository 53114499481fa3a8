// Tracker and field pictures: a point cloud on the shared scene, coloured directly by band
// or through the diverging lookup table, plus the field's scalar bar.
#include "particle_pictures.hpp"

#include "colours.hpp"
#include "detail/diverging_table.hpp"
#include "detail/layout.hpp"
#include "detail/picture_window.hpp"
#include "detail/scene.hpp"
#include "detail/text_style.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

// A mapper colouring the data's point (or cell) scalars through the table over its range.
vtkSmartPointer<vtkPolyDataMapper> mapped_scalars(vtkPolyData* data, vtkLookupTable* table,
                                                  bool cell_scalars) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOn();
  if (cell_scalars)
    mapper->SetScalarModeToUseCellData();
  else
    mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToMapScalars();
  mapper->SetLookupTable(table);
  mapper->UseLookupTableScalarRangeOn();
  return mapper;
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
  const auto mapper = mapped_scalars(cloud, table, false);

  auto renderer = detail::make_scene_renderer(frame, layout);
  renderer->AddActor(
      detail::make_points_actor(mapper, detail::point_size_pixels(layout, point_size_world)));
  picture.window()->AddRenderer(renderer);
  picture.window()->AddRenderer(make_colour_bar_renderer(layout, table, title));
  picture.write_png(path);
}

std::array<int, 2> field_raster_size(const Frame& frame) {
  validate(frame);
  const detail::Layout layout = detail::particle_layout(frame, true);
  return {std::max(1, static_cast<int>(std::ceil(layout.box.width()))),
          std::max(1, static_cast<int>(std::ceil(layout.box.height())))};
}

void render_raster_png(const std::string& path, const Frame& frame, const Raster& raster,
                       const std::string& title, double limit) {
  validate(frame);
  if (raster.nx <= 0 || raster.ny <= 0)
    throw std::invalid_argument("field raster: " + std::to_string(raster.nx) + " x " +
                                std::to_string(raster.ny) + " cells; both must be positive");
  detail::check_lengths(static_cast<std::size_t>(raster.nx) * static_cast<std::size_t>(raster.ny),
                        raster.value.size(), "raster value");
  if (!(limit > 0.0) || !std::isfinite(limit))
    limit = automatic_field_limit(raster.value);
  const detail::Layout layout = detail::particle_layout(frame, true);

  detail::PictureWindow picture(frame.width, frame.height); // first: outlives the VTK objects
  // Cell corners on a (nx + 1) x (ny + 1) lattice, shifted by the box centre like the
  // particles (scene.hpp); one quad per finite cell, coloured by its value.
  const double cx = 0.5 * (frame.lo[0] + frame.hi[0]), cy = 0.5 * (frame.lo[1] + frame.hi[1]);
  const double sx = (frame.hi[0] - frame.lo[0]) / raster.nx;
  const double sy = (frame.hi[1] - frame.lo[1]) / raster.ny;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(raster.nx + 1) * (raster.ny + 1));
  for (int j = 0; j <= raster.ny; ++j)
    for (int i = 0; i <= raster.nx; ++i)
      points->SetPoint(static_cast<vtkIdType>(j) * (raster.nx + 1) + i, frame.lo[0] + i * sx - cx,
                       frame.lo[1] + j * sy - cy, detail::particle_depth);
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName(title.c_str());
  for (int j = 0; j < raster.ny; ++j)
    for (int i = 0; i < raster.nx; ++i) {
      const double v = raster.value[static_cast<std::size_t>(j) * raster.nx + i];
      if (!std::isfinite(v))
        continue;
      const vtkIdType a = static_cast<vtkIdType>(j) * (raster.nx + 1) + i;
      const vtkIdType corners[4] = {a, a + 1, a + raster.nx + 2, a + raster.nx + 1};
      quads->InsertNextCell(4, corners);
      scalars->InsertNextValue(v);
    }
  vtkNew<vtkPolyData> cells;
  cells->SetPoints(points);
  cells->SetPolys(quads);
  cells->GetCellData()->SetScalars(scalars);

  auto table = diverging_lookup_table(limit);
  const auto mapper = mapped_scalars(cells, table, true);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();

  auto renderer = detail::make_scene_renderer(frame, layout);
  renderer->AddActor(actor);
  picture.window()->AddRenderer(renderer);
  picture.window()->AddRenderer(make_colour_bar_renderer(layout, table, title));
  picture.write_png(path);
}

} // namespace dsph::render
