// The version of deltasph, from CMake's project version.
#pragma once

namespace dsph {
inline constexpr const char* version = DELTASPH_VERSION;
}
