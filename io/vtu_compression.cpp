// The compressions' names.
#include "vtu_compression.hpp"

#include <stdexcept>

namespace dsph::io {

const std::vector<std::string>& vtu_compression_names() {
  static const std::vector<std::string> names = {"zlib", "lz4", "lzma", "none"};
  return names;
}

VtuCompression vtu_compression_named(const std::string& name) {
  const std::vector<std::string>& names = vtu_compression_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (name == names[k])
      return static_cast<VtuCompression>(k);
  std::string known;
  for (const std::string& n : names)
    known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown compression '" + name + "' (known: " + known + ")");
}

} // namespace dsph::io
