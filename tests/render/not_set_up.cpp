// An executable linked against deltasph_render without what deltasph_enable_rendering()
// guarantees: its first picture must fail with a message naming the fix, not come out
// black. Prints the message; ctest matches it.
#include "render/particle_pictures.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

int main() {
  ::unsetenv("DISPLAY");
  const auto path = std::filesystem::temp_directory_path() / "deltasph_not_set_up.png";
  std::filesystem::remove(path);
  try {
    dsph::render::render_trackers_png(path.string(), dsph::render::Frame{}, {0.5}, {0.5}, {0});
  } catch (const std::runtime_error& error) {
    std::printf("refused: %s\n", error.what());
    return std::filesystem::exists(path) ? 1 : 0;
  }
  std::printf("rendered although the executable exports no GLX shims\n");
  return 1;
}
