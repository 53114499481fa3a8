// The error for bad input (case files, outlines, tables): its message names the
// file and the key or line, and the command exits with status 1.
#pragma once

#include <stdexcept>

namespace dsph {

class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace dsph
