// A body the fluid moves (a case's [body.motion] with `free`): the degrees of freedom the
// flow drives, the body's mass and moment of inertia, linear springs and dampers to an
// anchor, and gravity. The degrees of freedom not left free follow the body's prescribed
// law (body_motion.hpp), and so does the anchor of each free one: a body towed along x by
// a ramp and free in y on a spring has its anchor moving with the tow.
//
// For each free degree of freedom d (x, y, rotation), q_d its displacement from t = 0 (the
// reference point's, or the angle), a_d(t) the prescribed law's value of it (the anchor):
//   m_d q_d'' = F_d + m_d g_d - k_d (q_d - a_d) - c_d (q_d' - a_d')          (1)
// with m_x = m_y = m, m_rotation = I (about the reference point), F the fluid's force on
// the body (minus eq. (12)'s force of the body on the fluid), F_rotation its moment, g
// the gravity the body feels (the fluid's unless the case gives the body its own; none
// along the rotation). The reference point must be the body's
// centroid where the body turns (a free rotation, or a prescribed one), so that (1) holds
// for each degree of freedom alone.
//
// The body's ledger (per body): its kinetic energy E_K = m |v|^2 / 2 + I omega^2 / 2, its
// potential in gravity E_P = -m g . (c - c(0)), the springs' E_S = sum k_d (q_d - a_d)^2 / 2;
// the time integrals of the power it gives the fluid (W_fluid = int Pbf, the nominal power
// of eq. (13) of this body, = F_on_fluid . v + M_on_fluid omega to round-off), of the
// dampers' dissipation Q_D = int sum c_d (q_d' - a_d')^2, of the anchor's power into the
// springs and dampers W_A = int sum f_d a_d' (f_d = -k_d (q_d - a_d) - c_d (q_d' - a_d')),
// and of the drive that holds the prescribed degrees of freedom to their law,
// W_drive = int sum_prescribed (m_d a_d'' - F_d - m_d g_d) a_d'. Then, by (1),
//   dE_K/dt + dE_P/dt + dE_S/dt + Pbf + dQ_D/dt - dW_A/dt - dW_drive/dt = 0           (2)
// at every stage to round-off, and
//   E_K + E_P + E_S + W_fluid + Q_D - W_A - W_drive = E_K(0) + E_P(0) + E_S(0)        (3)
// to the Runge-Kutta error. Added to the fluid's eq. (21), W_fluid cancels the body's part
// of W_bf: the balance of the whole fluid-body system.
#pragma once

#include "body_motion.hpp"

#include <array>
#include <string>
#include <vector>

namespace dsph {

enum class FreeDof : int { x = 0, y = 1, rotation = 2 };
inline constexpr int free_dof_count = 3;

// What a case's [body.motion] says of a free body.
struct FreeMotion {
  std::array<bool, free_dof_count> free{}; // x, y, rotation
  double mass = 0.0;                       // m [kg/m]: per unit span
  double inertia = 0.0;                    // I about the reference point [kg m^2/m]
  // Springs k [N/m^2] along x, y and [N m/(m rad)] about the rotation; dampers c
  // [N s/m^2] and [N m s/(m rad)]; each between the degree of freedom and its anchor.
  std::array<double, free_dof_count> stiffness{}, damping{};
  // g of (1) [m/s^2]. A body settling in a closed tank of fluid at rest may be given
  // g (1 - rho0 / rho_s) with the fluid's gravity zero: the same motion for an
  // incompressible fluid, its buoyancy exact instead of from the hydrostatic pressure.
  Vec gravity = Vec::Zero();
  bool any() const { return free[0] || free[1] || free[2]; }
};

// The names of the degrees of freedom, in FreeDof order: {"x", "y", "rotation"}.
std::vector<std::string> free_dof_names();

// Throws std::invalid_argument naming the key (mass, inertia, stiffness, damping, gravity)
// when a free body's mass or moment of inertia is not positive and finite (the inertia only
// with the rotation free), a spring or damper is negative or not finite, or its gravity is
// not finite.
void check_free_motion(const FreeMotion& f);

// What the Runge-Kutta stages advance for one free body: q and q' of each degree of
// freedom (those not free are left at zero and read from the law), then the integrals
// W_fluid, Q_D, W_A and W_drive of (3).
enum FreeValue : int {
  kQx,
  kQy,
  kQr,
  kVx,
  kVy,
  kVr,
  kWfluid,
  kQdamp,
  kWanchor,
  kWdrive,
  kFreeValues
};
using FreeBodyValues = std::array<double, kFreeValues>;

// The body's rigid state at time t from its law (the prescribed degrees of freedom) and its
// values (the free ones); `acceleration` [m/s^2, m/s^2, rad/s^2] for the free ones.
RigidState free_rigid_state(const MotionLaw& law, const FreeMotion& f, double t,
                            const FreeBodyValues& y,
                            const std::array<double, free_dof_count>& acceleration);

// The fluid's force [N/m] and moment about the reference point [N m/m] on the body, and the
// power the body gives the fluid, Pbf of eq. (13) [W/m].
struct FluidLoad {
  Vec force = Vec::Zero();
  double moment = 0.0;
  double Pbf = 0.0;
};

// The right-hand side of (1) and of the integrals of (3), and the stage identity (2).
struct FreeBodyRates {
  FreeBodyValues derivative{};
  std::array<double, free_dof_count> acceleration{}; // of the free degrees of freedom
  double identity_residual = 0.0;                    // (2) [W/m]
  double scale = 0.0; // the largest term of (2), for a relative residual
};
FreeBodyRates free_body_rates(const MotionLaw& law, const FreeMotion& f, double t,
                              const FreeBodyValues& y, const FluidLoad& load);

// E_K, E_P and E_S of the body at time t [J/m].
struct FreeBodyEnergies {
  double E_K = 0.0, E_P = 0.0, E_S = 0.0;
  double total() const { return E_K + E_P + E_S; }
};
FreeBodyEnergies free_body_energies(const MotionLaw& law, const FreeMotion& f, double t,
                                    const FreeBodyValues& y);

// The mass and moment of inertia about the body frame's origin of a uniform body of density
// rho_s [kg/m^3] filling the counter-clockwise outline [kg/m], [kg m^2/m], and its centroid.
struct OutlineInertia {
  double mass = 0.0, inertia = 0.0;
  Vec centroid = Vec::Zero();
};
OutlineInertia outline_inertia(const std::vector<Vec>& outline, double rho_s);

} // namespace dsph
