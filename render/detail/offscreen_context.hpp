// An OSMesa OpenGL 3.2 core-profile context, current on a private RGBA buffer, for one
// picture. Private to the render library; no VTK and no GL header here.
#pragma once

#include <vector>

namespace dsph::render::detail {

// Creates the context and makes it current on construction, destroys it on destruction.
// Before that it checks that the executable was set up by deltasph_enable_rendering():
// the GLX shims exported and libOSMesa ahead of VTK's OpenGL libraries. Without those,
// VTK would render black pictures with no error, so this throws std::runtime_error
// naming the fix instead. Creation failures throw std::runtime_error too.
// Only one context is current per thread: create them one at a time.
class OffscreenContext {
public:
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

private:
  int width_;
  int height_;
  void* context_ = nullptr; // OSMesaContext, kept opaque here
  std::vector<unsigned char> buffer_;
};

// Throws std::runtime_error if the process's dynamic symbol lookup would not reach the
// GLX shims and OSMesa's GL entry points first; a no-op once it has passed.
void check_process_setup();

} // namespace dsph::render::detail
