// One off-screen VTK render window on its own OSMesa context, and the step that turns
// what it rendered into a PNG file. Private to the render library.
#pragma once

#include "offscreen_context.hpp"

#include <string>

class vtkGenericOpenGLRenderWindow;

namespace dsph::render::detail {

// The OSMesa context is made first and destroyed last, so VTK can release its OpenGL
// resources while the context is still current. One picture per window.
class PictureWindow {
public:
  PictureWindow(int width, int height);
  ~PictureWindow();
  PictureWindow(const PictureWindow&) = delete;
  PictureWindow& operator=(const PictureWindow&) = delete;

  // Add renderers (or give it to a vtkContextView) before write_png.
  vtkGenericOpenGLRenderWindow* window() const { return window_; }

  // Renders, reads the picture back and writes it to `path` through a temporary name.
  // Throws std::runtime_error naming the file if the folder is missing, VTK reports an
  // error, the picture came out blank (the OpenGL set-up failed) or writing fails.
  void write_png(const std::string& path);

private:
  OffscreenContext context_;
  vtkGenericOpenGLRenderWindow* window_ = nullptr;
};

} // namespace dsph::render::detail
