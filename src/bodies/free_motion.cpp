// The equations of a free body, (1) of free_motion.hpp, its ledger (2)-(3), and the
// mass and inertia of a uniform outline.
#include "free_motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dsph {

namespace {

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// The prescribed law's displacement, velocity and acceleration of each degree of freedom.
struct Anchor {
  std::array<double, free_dof_count> q{}, v{}, a{};
};

Anchor anchor_at(const MotionLaw& law, double t) {
  const RigidState s = rigid_state(law, t);
  Anchor A;
  A.q = {s.position[0], s.position[1], s.angle};
  A.v = {s.velocity[0], s.velocity[1], s.omega};
  A.a = {s.acceleration[0], s.acceleration[1], s.alpha};
  return A;
}

double dof_mass(const FreeMotion& f, int d) {
  return d == static_cast<int>(FreeDof::rotation) ? f.inertia : f.mass;
}

} // namespace

std::vector<std::string> free_dof_names() {
  return {"x", "y", "rotation"};
}

void check_free_motion(const FreeMotion& f) {
  if (!f.any())
    return;
  if (!(std::isfinite(f.mass) && f.mass > 0))
    throw std::invalid_argument("mass: a free body needs a positive, finite mass per unit span, "
                                "but mass = " +
                                number(f.mass) + " kg/m");
  if (f.free[static_cast<int>(FreeDof::rotation)] && !(std::isfinite(f.inertia) && f.inertia > 0))
    throw std::invalid_argument("inertia: a body free to turn needs a positive, finite moment of "
                                "inertia, but inertia = " +
                                number(f.inertia) + " kg m");
  const std::vector<std::string> names = free_dof_names();
  for (int d = 0; d < free_dof_count; ++d)
    for (const auto& [key, value] :
         {std::pair<const char*, double>{"stiffness", f.stiffness[d]}, {"damping", f.damping[d]}})
      if (!(std::isfinite(value) && value >= 0))
        throw std::invalid_argument(std::string(key) + ": the " + names[d] +
                                    " spring or damper must be finite and not negative, but it "
                                    "is " +
                                    number(value));
  if (!(std::isfinite(f.gravity[0]) && std::isfinite(f.gravity[1])))
    throw std::invalid_argument("gravity: a free body's gravity must be finite");
}

RigidState free_rigid_state(const MotionLaw& law, const FreeMotion& f, double t,
                            const FreeBodyValues& y,
                            const std::array<double, free_dof_count>& acceleration) {
  RigidState s = rigid_state(law, t);
  for (int a = 0; a < dim; ++a)
    if (f.free[a]) {
      s.position[a] = y[kQx + a];
      s.velocity[a] = y[kVx + a];
      s.acceleration[a] = acceleration[a];
    }
  if (f.free[static_cast<int>(FreeDof::rotation)]) {
    s.angle = y[kQr];
    s.omega = y[kVr];
    s.alpha = acceleration[static_cast<int>(FreeDof::rotation)];
  }
  return s;
}

FreeBodyRates free_body_rates(const MotionLaw& law, const FreeMotion& f, double t,
                              const FreeBodyValues& y, const FluidLoad& load) {
  const Anchor A = anchor_at(law, t);
  const std::array<double, free_dof_count> F = {load.force[0], load.force[1], load.moment};
  const std::array<double, free_dof_count> g = {f.gravity[0], f.gravity[1], 0.0};
  FreeBodyRates r;
  double dEK = 0, dEP = 0, dES = 0, dQ = 0, dWA = 0, dWdrive = 0;
  for (int d = 0; d < free_dof_count; ++d) {
    const double m = dof_mass(f, d);
    if (f.free[d]) {
      const double q = y[kQx + d], v = y[kVx + d];
      const double stretch = q - A.q[d], slip = v - A.v[d];
      const double spring = -f.stiffness[d] * stretch - f.damping[d] * slip;
      const double a = (F[d] + m * g[d] + spring) / m; // (1)
      r.derivative[kQx + d] = v;
      r.derivative[kVx + d] = a;
      r.acceleration[d] = a;
      dEK += m * v * a;
      dEP -= m * g[d] * v;
      dES += f.stiffness[d] * stretch * slip;
      dQ += f.damping[d] * slip * slip;
      dWA += spring * A.v[d];
    } else {
      // The drive holds the degree of freedom to its law (a rotation without inertia given
      // has none to drive).
      dEK += m * A.v[d] * A.a[d];
      dEP -= m * g[d] * A.v[d];
      dWdrive += (m * A.a[d] - F[d] - m * g[d]) * A.v[d];
    }
  }
  r.derivative[kWfluid] = load.Pbf;
  r.derivative[kQdamp] = dQ;
  r.derivative[kWanchor] = dWA;
  r.derivative[kWdrive] = dWdrive;
  r.identity_residual = dEK + dEP + dES + load.Pbf + dQ - dWA - dWdrive; // (2)
  r.scale = std::max({std::abs(dEK), std::abs(dEP), std::abs(dES), std::abs(load.Pbf), std::abs(dQ),
                      std::abs(dWA), std::abs(dWdrive)});
  return r;
}

FreeBodyEnergies free_body_energies(const MotionLaw& law, const FreeMotion& f, double t,
                                    const FreeBodyValues& y) {
  const Anchor A = anchor_at(law, t);
  const std::array<double, free_dof_count> g = {f.gravity[0], f.gravity[1], 0.0};
  FreeBodyEnergies e;
  for (int d = 0; d < free_dof_count; ++d) {
    const double m = dof_mass(f, d);
    const double q = f.free[d] ? y[kQx + d] : A.q[d];
    const double v = f.free[d] ? y[kVx + d] : A.v[d];
    e.E_K += 0.5 * m * v * v;
    e.E_P -= m * g[d] * q;
    if (f.free[d])
      e.E_S += 0.5 * f.stiffness[d] * (q - A.q[d]) * (q - A.q[d]);
  }
  return e;
}

OutlineInertia outline_inertia(const std::vector<Vec>& outline, double rho_s) {
  // Green's theorem over the polygon's triangles with the origin: area, first and second
  // moments (the polar moment x^2 + y^2).
  double area2 = 0, cx6 = 0, cy6 = 0, polar12 = 0;
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Vec& a = outline[k];
    const Vec& b = outline[(k + 1) % outline.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area2 += cross;
    cx6 += (a.x() + b.x()) * cross;
    cy6 += (a.y() + b.y()) * cross;
    polar12 += (a.x() * a.x() + a.x() * b.x() + b.x() * b.x() + a.y() * a.y() + a.y() * b.y() +
                b.y() * b.y()) *
               cross;
  }
  OutlineInertia in;
  const double area = 0.5 * area2;
  in.mass = rho_s * area;
  in.inertia = rho_s * polar12 / 12.0;
  if (area != 0.0)
    in.centroid = Vec(cx6 / (6.0 * area), cy6 / (6.0 * area));
  return in;
}

} // namespace dsph
