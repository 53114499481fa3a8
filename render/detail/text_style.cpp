// Font selection for all text; see text_style.hpp.
#include "text_style.hpp"

#include "render/colours.hpp"

#include <vtkTextProperty.h>

#include <filesystem>
#include <string>

namespace dsph::render::detail {

namespace {

// Debian's fonts-dejavu-core, installed with VTK's dependencies.
const std::string& dejavu_file(bool bold) {
  static const std::string regular = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  static const std::string heavy = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
  static const bool have_regular = std::filesystem::exists(regular);
  static const bool have_heavy = std::filesystem::exists(heavy);
  static const std::string none;
  if (bold) {
    return have_heavy ? heavy : none;
  }
  return have_regular ? regular : none;
}

} // namespace

void style_text(vtkTextProperty* text, int size, bool bold) {
  const std::string& file = dejavu_file(bold);
  if (!file.empty()) {
    text->SetFontFamily(VTK_FONT_FILE);
    text->SetFontFile(file.c_str());
    text->SetBold(false); // the file is the weight
  } else {
    text->SetFontFamilyToTimes();
    text->SetBold(bold);
  }
  text->SetFontSize(size);
  text->SetItalic(false);
  text->SetShadow(false);
  const Rgb c = colours::text;
  text->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
  text->SetOpacity(1.0);
}

} // namespace dsph::render::detail
