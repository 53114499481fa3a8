// The one text style of every picture: DejaVu Sans when the system has it, else VTK's
// built-in Times. (VTK's built-in "Arial" in Debian draws [ ] like ( ), which would
// garble units such as "[1/s]".)
#pragma once

class vtkTextProperty;

namespace dsph::render::detail {

// Sets font, size (pixels), weight and colours::text on `text`; no shadow, no italics.
void style_text(vtkTextProperty* text, int size, bool bold = false);

} // namespace dsph::render::detail
