// OSMesa context creation and the check that the executable is set up for it.
#include "offscreen_context.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>

extern "C" void* dsph_render_glx_shim_address(); // render/detail/glx_shim.cpp

namespace dsph::render::detail {

namespace {

const char* const setup_hint =
    "call deltasph_enable_rendering(<target>) on the executable in CMake "
    "(see render/CMakeLists.txt)";

// Where the dynamic linker resolves a GL entry point for the whole process, compared with
// OSMesa's own definition of it.
bool osmesa_wins(const char* gl_name) {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&OSMesaCreateContextAttribs), &info) == 0 ||
      info.dli_fname == nullptr) {
    return false;
  }
  void* osmesa = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  if (osmesa == nullptr) {
    return false;
  }
  void* own = dlsym(osmesa, gl_name);
  void* seen = dlsym(RTLD_DEFAULT, gl_name);
  dlclose(osmesa);
  return own != nullptr && own == seen;
}

} // namespace

void check_process_setup() {
  static bool checked = false;
  if (checked) {
    return;
  }
  if (dlsym(RTLD_DEFAULT, "glXGetProcAddressARB") != dsph_render_glx_shim_address()) {
    throw std::runtime_error(
        "render: the executable does not export the GLX shims for OSMesa, so VTK would "
        "draw black pictures; " +
        std::string(setup_hint));
  }
  if (!osmesa_wins("glGetString") || !osmesa_wins("glDrawArrays")) {
    throw std::runtime_error("render: OpenGL calls do not reach libOSMesa (it must come before "
                             "VTK's OpenGL libraries on the link line); " +
                             std::string(setup_hint));
  }
  checked = true;
}

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("render: picture size must be positive, got " + std::to_string(width) +
                             "x" + std::to_string(height));
  }
  check_process_setup();
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            2,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    throw std::runtime_error("render: cannot create an OSMesa OpenGL 3.2 core context");
  }
  buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  if (OSMesaMakeCurrent(context, buffer_.data(), GL_UNSIGNED_BYTE, width, height) == GL_FALSE) {
    OSMesaDestroyContext(context);
    throw std::runtime_error("render: cannot make the OSMesa context current on a " +
                             std::to_string(width) + "x" + std::to_string(height) + " buffer");
  }
  context_ = context;
}

OffscreenContext::~OffscreenContext() {
  auto* context = static_cast<OSMesaContext>(context_);
  if (context != nullptr) {
    if (OSMesaGetCurrentContext() == context) {
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    }
    OSMesaDestroyContext(context);
  }
}

} // namespace dsph::render::detail
