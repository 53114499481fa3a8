// The polygon outline text reader: line by line, so that every refusal can name the line;
// no CGAL here.
#include "outline.hpp"

#include "base/text_fields.hpp"
#include "scene.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace dsph::geometry {

std::vector<Vec> read_polygon_file(const std::string& path, const std::string& body) {
  const std::string file = "polygon file '" + path + "'";
  const std::string tail = " (body '" + body + "')";
  std::ifstream in(path);
  if (!in)
    throw InputError(file + ": cannot open it (" + std::strerror(errno) + ")" + tail);

  std::vector<Vec> vertices;
  std::string raw;
  long line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string text = trimmed(raw.substr(0, raw.find('#')));
    if (text.empty())
      continue;
    std::string spaced = text;
    for (char& c : spaced)
      if (c == ',')
        c = ' ';
    std::istringstream tokens(spaced);
    std::vector<std::string> words;
    for (std::string w; tokens >> w;)
      words.push_back(w);
    const std::string at = file + ", line " + std::to_string(line) + ": ";
    if (words.size() != 2)
      throw InputError(at + "expected two numbers 'x y' but found " + std::to_string(words.size()) +
                       " fields in '" + text + "'" + tail);
    Vec v;
    for (int a = 0; a < 2; ++a) {
      double value = 0;
      if (!parse_number(words[a], value))
        throw InputError(at + "'" + words[a] + "' is not a number" + tail);
      if (!std::isfinite(value))
        throw InputError(at + "coordinate '" + words[a] + "' is not a finite number" + tail);
      v[a] = value;
    }
    vertices.push_back(v);
  }
  if (in.bad())
    throw InputError(file + ": reading failed after line " + std::to_string(line) + tail);
  if (vertices.empty())
    throw InputError(file + ": the file is empty (it holds no vertex lines)" + tail);
  return vertices;
}

} // namespace dsph::geometry
