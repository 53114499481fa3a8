// The VTK pieces every particle picture shares: a renderer looking at the tank box with
// the bodies, the tank outline and the label, and a point cloud of particles.
#pragma once

#include "layout.hpp"
#include "render/frame.hpp"

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkMapper;
class vtkPolyData;
class vtkRenderer;

namespace dsph::render::detail {

// World coordinates are shifted by the centre of the tank box before they become float
// vertices, so a tank far from the origin keeps its precision. Depth orders the layers:
// particles at z = 0, body fills above them, outlines on top, seen from +z.
inline constexpr double particle_depth = 0.0;
inline constexpr double body_fill_depth = 0.1;
inline constexpr double outline_depth = 0.2;

// A renderer over layout.scene with a parallel camera that puts the box where the layout
// says, a white background, the tank outline, the filled and outlined bodies, and the
// label (if any).
vtkSmartPointer<vtkRenderer> make_scene_renderer(const Frame& frame, const Layout& layout);

// The particles as a vtkPolyData of vertex cells at z = particle_depth; colours are added
// by the caller as point scalars. x and y must have the same length.
vtkSmartPointer<vtkPolyData> make_point_cloud(const Frame& frame, const std::vector<double>& x,
                                              const std::vector<double>& y);

// An unlit actor (colours exactly as given) drawing `mapper`'s points as squares of
// point_size pixels.
vtkSmartPointer<vtkActor> make_points_actor(vtkMapper* mapper, int point_size);

// Throws std::invalid_argument unless every array has `expected` entries.
void check_lengths(std::size_t expected, std::size_t actual, const char* what);

} // namespace dsph::render::detail
