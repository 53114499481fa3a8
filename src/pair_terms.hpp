// The pointwise pair interactions of the delta-SPH scheme, eq. (1)-(2), as small
// inline functions of one pair's data, so that each can be tested on two particles.
// Conventions: r_ij = r_i - r_j, grad_i W_ij = F(r) r_ij with F = W'(r)/r <= 0.
#pragma once

#include "dimension.hpp"

namespace dsph {

// (u_j - u_i) . grad_i W_ij: the velocity-divergence part of the continuity equation.
inline double divergence_term(const Vec& u_ji, const Vec& grad_ij) {
  return u_ji.dot(grad_ij);
}

// pi_ij = K (u_j - u_i) . r_ji / |r_ji|^2, eq. (2), written with r_ij. Symmetric in (i, j).
inline double viscous_pi(double K, const Vec& u_ji, const Vec& r_ij, double r2) {
  return -K * u_ji.dot(r_ij) / r2;
}

// psi_ji of eq. (2): (rho_j - rho_i) - 1/2 (<grad rho>_j + <grad rho>_i) . r_ji, written
// with r_ij. Antisymmetric in (i, j).
inline double delta_psi(double rho_i, double rho_j, const Vec& grad_rho_i, const Vec& grad_rho_j,
                        const Vec& r_ij) {
  return (rho_j - rho_i) + 0.5 * (grad_rho_j + grad_rho_i).dot(r_ij);
}

// 2 r_ji . grad_i W_ij / |r_ji|^2, the weight of psi_ji in D_i (eq. 2): with
// grad_i W_ij = F r_ij it is -2F, symmetric and >= 0.
inline double delta_weight(double F) {
  return -2.0 * F;
}

} // namespace dsph
