// The viscous term's pair operator, chosen by name in a case file (scheme.viscous_operator).
//
//   monaghan: the paper's eq. (2), mu sum_j V_j pi_ij grad_i W_ij with
//     pi_ij = K (u_j - u_i) . r_ji / |r_ji|^2, K = 2 (n + 2) (Monaghan & Gingold 1983):
//     each pair's force lies along r_ij, so the fluid's angular momentum is kept.
//   morris: mu sum_j V_j 2 (u_i - u_j) r_ij . grad_i W_ij / |r_ij|^2 (Morris, Fox & Zhu
//     1997, J. Comput. Phys. 136, 214-226), each pair's force along u_ij.
//
// Both approximate mu times the Laplacian of a solenoidal velocity, both dissipate
// (every pair's power is <= 0, ledger.hpp). They differ in what a square lattice makes
// of a shear: the wall shear of u = gamma y, summed over the pairs across the wall, is
// the lattice sum  (n + 2) mu gamma sum_j V_j x_j^2 y_j^2 |W'(r_j)| / r_j^3  for
// monaghan, whose angular factor cos^2 sin^2 = (1 - cos 4 theta) / 8 has a part the
// square lattice does not average out (for the Wendland C2 kernel 0.959 mu gamma at
// h/dx = 2, 0.983 at 2.5, 0.991 at 3), and  mu gamma sum_j V_j y_j^2 |W'(r_j)| / r_j  for
// morris, whose sin^2 = (1 - cos 2 theta) / 2 the lattice's quarter turns average out
// exactly (0.9992 at h/dx = 2, 0.99997 at 2.5): the friction on a face along the lattice
// 4 % low at h/dx = 2 with monaghan, 0.1 % with morris (docs/friction.md).
#pragma once

#include "base/named_value.hpp"

#include <vector>

namespace dsph {

enum class ViscousOperator { monaghan, morris };

using ViscousOperatorName = NamedValue<ViscousOperator>;

inline const std::vector<ViscousOperatorName>& viscous_operators() {
  static const std::vector<ViscousOperatorName> table = {
      {ViscousOperator::monaghan, "monaghan"},
      {ViscousOperator::morris, "morris"},
  };
  return table;
}

inline const char* viscous_operator_name(ViscousOperator v) {
  return name_of(viscous_operators(), v);
}

} // namespace dsph
