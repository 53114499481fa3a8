// The compression of a .vtu file's data, chosen by the case key output.vtu_compression.
// Apart from particle_output.hpp so that the case reader knows the names without VTK.
#pragma once

#include <string>
#include <vector>

namespace dsph::io {

// zlib, which every common reader opens (ParaView, VisIt, PyVista, meshio); lz4, faster
// to write (a 10^6-particle frame in 0.3 s against 1.7-2.0 s) but not read by meshio;
// lzma, the smallest; none.
enum class VtuCompression { zlib, lz4, lzma, none };
// The names in VtuCompression's order.
const std::vector<std::string>& vtu_compression_names();
// The compression of that name; std::invalid_argument listing the names otherwise.
VtuCompression vtu_compression_named(const std::string& name);

} // namespace dsph::io
