// The spatial dimension of the build as a compile-time constant, and the small
// fixed-size vector and matrix types used inside pair interactions.
#pragma once

#include <Eigen/Core>
#include <array>

namespace dsph {

inline constexpr int dim = 2;

using Vec = Eigen::Matrix<double, dim, 1>;
using Mat = Eigen::Matrix<double, dim, dim>;

template <class T> using PerAxis = std::array<T, dim>;

} // namespace dsph
