// Test helpers: PNG read-back with vtkPNGReader, pixel counting, scratch folders.
#include "png_pixels.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace dsph::render::testing {

Image read_png(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  if (reader->CanReadFile(path.c_str()) == 0) {
    throw std::runtime_error("not a readable PNG: " + path);
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int channels = data->GetNumberOfScalarComponents();
  Image image;
  image.width = dims[0];
  image.height = dims[1];
  image.pixels.resize(static_cast<std::size_t>(dims[0]) * dims[1]);
  for (int j = 0; j < dims[1]; ++j) {
    for (int i = 0; i < dims[0]; ++i) {
      const auto* p = static_cast<const unsigned char*>(data->GetScalarPointer(i, j, 0));
      image.pixels[static_cast<std::size_t>(j) * dims[0] + i] =
          channels >= 3 ? Rgb{p[0], p[1], p[2]} : Rgb{p[0], p[0], p[0]};
    }
  }
  return image;
}

bool near(Rgb a, Rgb b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

std::size_t count_near(const Image& image, Rgb colour, int tolerance,
                       const detail::PixelRect& region) {
  const int i0 = std::max(0, static_cast<int>(std::ceil(region.x0)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(region.y0)));
  const int i1 = std::min(image.width, static_cast<int>(std::min(region.x1, 1e9)));
  const int j1 = std::min(image.height, static_cast<int>(std::min(region.y1, 1e9)));
  std::size_t count = 0;
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) {
      count += near(image.at(i, j), colour, tolerance) ? 1 : 0;
    }
  }
  return count;
}

std::size_t columns_with(const Image& image, Rgb colour, int tolerance) {
  std::size_t columns = 0;
  for (int i = 0; i < image.width; ++i) {
    for (int j = 0; j < image.height; ++j) {
      if (near(image.at(i, j), colour, tolerance)) {
        ++columns;
        break;
      }
    }
  }
  return columns;
}

Rgb pixel_at_world(const Image& image, const detail::Layout& layout, const Frame& frame, double x,
                   double y) {
  const auto p = detail::to_pixel(layout, frame, x, y);
  const int i = std::clamp(static_cast<int>(std::floor(p[0])), 0, image.width - 1);
  const int j = std::clamp(static_cast<int>(std::floor(p[1])), 0, image.height - 1);
  return image.at(i, j);
}

ScratchFolder::ScratchFolder() {
  ::unsetenv("DISPLAY");
  REQUIRE(std::getenv("DISPLAY") == nullptr);
  static std::atomic<int> counter{0};
  const fs::path folder =
      fs::temp_directory_path() /
      ("deltasph_render_tests_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(folder);
  fs::create_directories(folder);
  path_ = folder.string();
}

ScratchFolder::~ScratchFolder() {
  if (std::getenv("DSPH_KEEP_TEST_PNG") == nullptr) {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
}

std::vector<std::string> ScratchFolder::entries() const {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(path_)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Polygon circle(double cx, double cy, double r, int n) {
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / n;
    p.vertices.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return p;
}

} // namespace dsph::render::testing
