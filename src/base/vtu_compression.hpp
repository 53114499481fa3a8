// The compression of a .vtu file's data, chosen by the case key output.vtu_compression
// (io/ writes the frames with it): plain data of the case, so that the reader knows the
// names without VTK.
#pragma once

#include "named_value.hpp"

#include <vector>

namespace dsph {

// zlib, which every common reader opens (ParaView, VisIt, PyVista, meshio); lz4, faster
// to write (a 10^6-particle frame in 0.3 s against 1.7-2.0 s) but not read by meshio;
// lzma, the smallest; none.
enum class VtuCompression { zlib, lz4, lzma, none };

inline const std::vector<NamedValue<VtuCompression>>& vtu_compressions() {
  static const std::vector<NamedValue<VtuCompression>> table = {{VtuCompression::zlib, "zlib"},
                                                                {VtuCompression::lz4, "lz4"},
                                                                {VtuCompression::lzma, "lzma"},
                                                                {VtuCompression::none, "none"}};
  return table;
}

} // namespace dsph
