// The moment matrix, its conditioning test, and the Shepard fallback.
#include "mls_interpolation.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace dsph {

namespace {

// Below this reciprocal condition the MLS moment matrix is refused (corners, nodes
// with fluid on one side only) and Shepard interpolation is used instead.
constexpr double mls_min_rcond = 1e-3;
// A point whose kernel sum of fluid volumes is below this has too few fluid neighbours
// for even Shepard to mean much; it still gets the Shepard value.
constexpr double min_kernel_sum = 1e-6;
// Below this ratio of its smallest to its largest LDLT pivot the matrix is singular to
// round-off.
constexpr double min_pivot_ratio = 1e-12;

} // namespace

MlsValue first_order_mls(const Vec& x, const WendlandC2& kernel, const NeighbourGrid& grid,
                         const MlsFields& f) {
  const double h = kernel.h();
  // Moments with offsets scaled by h, so that the matrix is O(1).
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero(); // columns: p, ux, uy
  grid.for_each_neighbour(x, f.r, [&](std::int32_t j, const Vec& d, double r2) {
    const double w = kernel.value(std::sqrt(r2)) * f.volume[j];
    const Eigen::Vector3d basis(1.0, -d[0] / h, -d[1] / h); // (r_j - x) / h
    A.noalias() += w * basis * basis.transpose();
    b.noalias() += w * basis * Eigen::RowVector3d(f.pressure[j], f.u[0][j], f.u[1][j]);
  });
  MlsValue v;
  const double kernel_sum = A(0, 0);
  if (!(kernel_sum > min_kernel_sum))
    return v;
  const Eigen::LDLT<Eigen::Matrix3d> mls(A);
  // LDLT solves an exactly singular matrix with a pseudo-inverse of D, and estimates
  // rcond through that solve, so a zero pivot (collinear fluid points) can pass the
  // rcond test: refuse it by its pivots as well.
  const Eigen::Vector3d pivots = mls.vectorD().cwiseAbs();
  if (mls.info() == Eigen::Success && mls.rcond() > mls_min_rcond &&
      pivots.minCoeff() > min_pivot_ratio * pivots.maxCoeff()) {
    const Eigen::Matrix3d c = mls.solve(b);
    v.fit = MlsValue::Fit::mls;
    v.p = c(0, 0);
    v.u = Vec(c(0, 1), c(0, 2));
  } else {
    v.fit = MlsValue::Fit::shepard;
    v.p = b(0, 0) / kernel_sum;
    v.u = Vec(b(0, 1), b(0, 2)) / kernel_sum;
  }
  return v;
}

} // namespace dsph
