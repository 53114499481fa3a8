// The GLX shims that let Debian's GLX-only VTK render through OSMesa with no X display.
// Linked into the executable (see render/CMakeLists.txt) and exported from it with -rdynamic.
//
// VTK loads OpenGL through GLEW, and Debian's GLEW asks GLX for a display and for every
// function pointer. The process's symbol lookup finds an executable's exported symbols
// before those of libGLX, so these definitions win: function pointers come from OSMesa,
// and the few GLX queries GLEW makes at start-up get answers that satisfy it (a non-null
// display, GLX 1.4, no extensions). No X connection is ever opened.
// The signatures match <GL/glx.h>, written with plain C types so that no X header is needed.

#include <GL/osmesa.h>

#include <cstring>

namespace {

// Never dereferenced: GLEW only checks that a display exists.
int dummy_display = 0;

using ProcAddress = void (*)();

} // namespace

extern "C" {

void* glXGetCurrentDisplay() {
  return &dummy_display;
}

int glXQueryVersion(void* /*display*/, int* major, int* minor) {
  if (major != nullptr) {
    *major = 1;
  }
  if (minor != nullptr) {
    *minor = 4;
  }
  return 1; // True
}

const char* glXGetClientString(void* /*display*/, int /*name*/) {
  return "";
}

const char* glXQueryExtensionsString(void* /*display*/, int /*screen*/) {
  return "";
}

ProcAddress glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (n == nullptr) {
    return nullptr;
  }
  // GLEW looks these four up through the loader too (GLX 1.2 and later).
  if (std::strcmp(n, "glXGetCurrentDisplay") == 0) {
    return reinterpret_cast<ProcAddress>(&glXGetCurrentDisplay);
  }
  if (std::strcmp(n, "glXQueryVersion") == 0) {
    return reinterpret_cast<ProcAddress>(&glXQueryVersion);
  }
  if (std::strcmp(n, "glXGetClientString") == 0) {
    return reinterpret_cast<ProcAddress>(&glXGetClientString);
  }
  if (std::strcmp(n, "glXQueryExtensionsString") == 0) {
    return reinterpret_cast<ProcAddress>(&glXQueryExtensionsString);
  }
  return reinterpret_cast<ProcAddress>(OSMesaGetProcAddress(n));
}

ProcAddress glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}

// Referenced by the library (offscreen_context.cpp): an executable that lacks this object
// fails to link with this name in the message, and at run time the library compares this
// address with what the dynamic linker finds, to tell whether the shims are exported.
void* dsph_render_glx_shim_address() {
  return reinterpret_cast<void*>(&glXGetProcAddressARB);
}

} // extern "C"
