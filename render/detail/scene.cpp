// Tank, bodies, label, camera and point cloud of particle pictures; see scene.hpp.
#include "scene.hpp"

#include "render/colours.hpp"
#include "text_style.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTriangleFilter.h>

#include <stdexcept>
#include <string>

namespace dsph::render::detail {

namespace {

struct Origin {
  double x;
  double y;
};

Origin box_centre(const Frame& frame) {
  return {0.5 * (frame.lo[0] + frame.hi[0]), 0.5 * (frame.lo[1] + frame.hi[1])};
}

void set_colour(vtkProperty* property, Rgb c) {
  property->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

vtkSmartPointer<vtkActor> unlit_actor(vtkMapper* mapper, Rgb colour) {
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  set_colour(actor->GetProperty(), colour);
  return actor;
}

// Closed outlines (tank and bodies) as one polydata of closed polylines, and optionally
// their interiors as polygons.
vtkSmartPointer<vtkPolyData> outlines(const std::vector<Polygon>& polygons, Origin origin,
                                      double depth, bool as_polygons) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const Polygon& polygon : polygons) {
    const auto first = points->GetNumberOfPoints();
    const auto n = static_cast<vtkIdType>(polygon.vertices.size());
    for (const auto& v : polygon.vertices) {
      points->InsertNextPoint(v[0] - origin.x, v[1] - origin.y, depth);
    }
    cells->InsertNextCell(as_polygons ? n : n + 1);
    for (vtkIdType i = 0; i < n; ++i) {
      cells->InsertCellPoint(first + i);
    }
    if (!as_polygons) {
      cells->InsertCellPoint(first);
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  if (as_polygons) {
    poly->SetPolys(cells);
  } else {
    poly->SetLines(cells);
  }
  return poly;
}

vtkSmartPointer<vtkActor> line_actor(vtkPolyData* lines, Rgb colour) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->ScalarVisibilityOff();
  auto actor = unlit_actor(mapper, colour);
  actor->GetProperty()->SetLineWidth(2.0f);
  return actor;
}

void place_camera(vtkRenderer* renderer, const Layout& layout) {
  // The world point under the centre of the scene, relative to the box centre.
  const double ppu = layout.pixels_per_unit;
  const double scene_cx = 0.5 * (layout.scene.x0 + layout.scene.x1);
  const double scene_cy = 0.5 * (layout.scene.y0 + layout.scene.y1);
  const double box_cx = 0.5 * (layout.box.x0 + layout.box.x1);
  const double box_cy = 0.5 * (layout.box.y0 + layout.box.y1);
  const double fx = (scene_cx - box_cx) / ppu;
  const double fy = (scene_cy - box_cy) / ppu;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(fx, fy, 0.0);
  camera->SetPosition(fx, fy, 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5 * layout.scene.height() / ppu);
  camera->SetClippingRange(0.5, 1.5);
}

} // namespace

void check_lengths(std::size_t expected, std::size_t actual, const char* what) {
  if (expected != actual) {
    throw std::invalid_argument("render: " + std::string(what) + " has " + std::to_string(actual) +
                                " entries where x has " + std::to_string(expected));
  }
}

vtkSmartPointer<vtkRenderer> make_scene_renderer(const Frame& frame, const Layout& layout) {
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  const double w = layout.width;
  const double h = layout.height;
  renderer->SetViewport(layout.scene.x0 / w, layout.scene.y0 / h, layout.scene.x1 / w,
                        layout.scene.y1 / h);
  const Rgb bg = colours::background;
  renderer->SetBackground(bg.r / 255.0, bg.g / 255.0, bg.b / 255.0);
  place_camera(renderer, layout);

  const Origin origin = box_centre(frame);
  if (!frame.bodies.empty()) {
    // Bodies may be concave: triangulate their interiors before drawing them.
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(outlines(frame.bodies, origin, body_fill_depth, true));
    vtkNew<vtkPolyDataMapper> fill;
    fill->SetInputConnection(triangles->GetOutputPort());
    fill->ScalarVisibilityOff();
    renderer->AddActor(unlit_actor(fill, colours::body_fill));
    renderer->AddActor(
        line_actor(outlines(frame.bodies, origin, outline_depth, false), colours::body_outline));
  }

  const Polygon tank{{{frame.lo[0], frame.lo[1]},
                      {frame.hi[0], frame.lo[1]},
                      {frame.hi[0], frame.hi[1]},
                      {frame.lo[0], frame.hi[1]}}};
  renderer->AddActor(
      line_actor(outlines({tank}, origin, outline_depth, false), colours::tank_outline));

  if (!frame.label.empty()) {
    vtkNew<vtkTextActor> label;
    label->SetInput(frame.label.c_str());
    vtkTextProperty* text = label->GetTextProperty();
    style_text(text, layout.font_size);
    text->SetJustificationToLeft();
    text->SetVerticalJustificationToTop();
    label->SetDisplayPosition(static_cast<int>(layout.label_anchor[0]),
                              static_cast<int>(layout.label_anchor[1]));
    renderer->AddActor2D(label);
  }
  return renderer;
}

vtkSmartPointer<vtkPolyData> make_point_cloud(const Frame& frame, const std::vector<double>& x,
                                              const std::vector<double>& y) {
  check_lengths(x.size(), y.size(), "y");
  const Origin origin = box_centre(frame);
  const auto n = static_cast<vtkIdType>(x.size());

  // Filled through raw pointers: a million InsertNext calls would cost more than drawing.
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  float* xyz = coordinates->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    xyz[3 * i] = static_cast<float>(x[i] - origin.x);
    xyz[3 * i + 1] = static_cast<float>(y[i] - origin.y);
    xyz[3 * i + 2] = static_cast<float>(particle_depth);
  }
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(n + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(n);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    off[i] = i;
    conn[i] = i;
  }
  off[n] = n;
  vtkNew<vtkCellArray> vertices;
  vertices->SetData(offsets, connectivity);

  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(vertices);
  return cloud;
}

vtkSmartPointer<vtkActor> make_points_actor(vtkMapper* mapper, int point_size) {
  auto actor = unlit_actor(mapper, colours::text);
  actor->GetProperty()->SetPointSize(static_cast<float>(point_size));
  actor->GetProperty()->SetRepresentationToPoints();
  return actor;
}

} // namespace dsph::render::detail
