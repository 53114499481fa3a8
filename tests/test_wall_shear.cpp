// The friction at a wall against Stokes' first problem (u = U erfc(y / 2 sqrt(nu t))): walls
// set moving along themselves in fluid at rest, whose shear at the wall is known in closed
// form, read from the walls' viscous force of eq. (12) per unit length.
#include "boundary_scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;

namespace {

// The walls of a channel periodic in x, [0, 0.5] x [0, H], set moving along x by a ramp
// to U over t_ramp; fluid at rest. Each wall's boundary layer grows as sqrt(nu t): the
// other wall changes the shear by 2 exp(-H^2 / (4 nu t)), 0.4 % at t = 4 s.
struct StokesPlate {
  double U = 1.0, nu = 0.01, H = 1.0, t_ramp = 0.1;
};

Case plate_case(const StokesPlate& s, double dx, double h_over_dx, ViscousExtension e,
                ViscousOperator op) {
  Case c;
  c.domain = Domain{{0.0, 0.0}, {0.5, s.H}, {true, false}};
  c.resolution.dx = dx;
  c.resolution.h_over_dx = h_over_dx;
  c.fluid.rho0 = 1.0;
  c.fluid.nu = s.nu;
  c.fluid.c0 = 10.0 * s.U;
  c.fluid.p_background = 1.0;
  c.reference.U = s.U;
  c.reference.L = 1.0;
  c.scheme.viscous_extension = e;
  c.scheme.viscous_operator = op;
  return c;
}

// The ramp's U(t) = U S(t / t_ramp), S(x) = x - sin(2 pi x) / (2 pi) (body_motion.hpp).
double ramp_rate(const StokesPlate& s, double t) {
  if (t <= 0.0 || t >= s.t_ramp)
    return 0.0;
  return s.U * (1.0 - std::cos(2.0 * M_PI * t / s.t_ramp)) / s.t_ramp;
}

// Stokes' first problem by Duhamel: tau(t) = mu int_0^t U'(s) / sqrt(pi nu (t - s)) ds
// (the impulsive start's mu U / sqrt(pi nu t) for each step dU), the fluid's shear on the
// wall along -U when positive. The integrable singularity at s = t is taken by
// substitution s = t - w^2: ds = 2 w dw.
double stokes_shear(const StokesPlate& s, double t) {
  const double mu = s.nu; // rho0 = 1
  const int n = 20000;
  const double wmax = std::sqrt(t);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double w = (k + 0.5) * wmax / n;
    sum += ramp_rate(s, t - w * w) * 2.0 / std::sqrt(M_PI * s.nu) * (wmax / n);
  }
  return mu * sum;
}

struct ShearReading {
  double t = 0.0, sph = 0.0, exact = 0.0;
};

// The walls' viscous force on the fluid per unit length of wall (both walls, 2 x 0.5),
// against Stokes' at the times asked: each the mean over the stages within half an
// acoustic period across the channel, H / c0 = 0.1 s, of the time (the ramp's start sends
// sound across the channel, which the force sum reads as +-1.5 % at an instant).
std::vector<ShearReading> plate_shear(const StokesPlate& s, double dx, double h_over_dx,
                                      ViscousExtension e, const std::vector<double>& times,
                                      ViscousOperator op = Case::Scheme{}.viscous_operator) {
  const Case c = plate_case(s, dx, h_over_dx, e, op);
  const geometry::Scene scene = geometry::build_scene(c);
  std::vector<Solid> solids = geometry::make_solids(c, scene);
  REQUIRE(solids.size() == 1);
  solids[0].motion.law = MotionLawKind::ramp;
  solids[0].motion.velocity = Vec(s.U, 0.0);
  solids[0].motion.t_ramp = s.t_ramp;
  Simulation sim(c, initial_particles(c, scene.fluid, scene.fluid_volume), solids);
  const double half = s.H / c.fluid.c0;
  std::vector<ShearReading> out(times.size());
  std::vector<double> stages(times.size(), 0.0);
  sim.set_stage_observer([&](double t, const StagePowers& p) {
    for (std::size_t k = 0; k < times.size(); ++k)
      if (std::abs(t - times[k]) <= half) {
        // The ghosts' viscous force on the fluid drags it along +x: the fluid's on the
        // wall is its opposite, the wall shear.
        out[k].sph += p.force[0].viscous[0] / (2.0 * 0.5);
        out[k].exact += stokes_shear(s, t);
        stages[k] += 1.0;
      }
  });
  boundary_test::run_to(sim, times.back() + half);
  for (std::size_t k = 0; k < times.size(); ++k) {
    out[k].t = times[k];
    out[k].sph /= stages[k];
    out[k].exact /= stages[k];
  }
  return out;
}

} // namespace

// Measured (SPH over exact at t = 1, 2, 4 s, each a mean over t +- 0.1 s): the defaults
// (h/dx = 2, eq. (2)'s operator, noslip_mirror) at dx = 0.01 0.988, 0.983, 0.983; at
// dx = 0.02 noslip_mirror 0.988, 0.987, 0.986, u0m and normal_kept 0.980, 0.984, 0.988.
// The layer is 18-36 dx thick, so u0m's slip of 0.6 dx (the Couette test below) costs only
// 1-2 %; what is left with noslip_mirror is the lattice's (the operator's stress at
// h/dx = 2 is 0.974 of mu gamma after shifting, so the layer's friction sqrt(0.974) = 0.987
// of Stokes'). With Morris's operator (viscous_operator.hpp) at dx = 0.01: 1.0014, 1.0002,
// 0.9969.
TEST_CASE("Stokes' first problem: the walls' friction within 2 % of mu int U'(s) / sqrt(pi nu "
          "(t - s)) ds with the defaults, 1 % with Morris's operator") {
  const StokesPlate s;
  const std::vector<double> times = {1.0, 2.0, 4.0};
  const ViscousExtension e = Case{}.scheme.viscous_extension;
  for (const ShearReading& q : plate_shear(s, 0.01, 2.0, e, times)) {
    INFO("t = " << q.t << ": SPH " << q.sph << ", Stokes " << q.exact);
    CHECK(std::abs(q.sph / q.exact - 1.0) < 0.02);
  }
  for (const ShearReading& q : plate_shear(s, 0.01, 2.0, e, times, ViscousOperator::morris)) {
    INFO("Morris's operator, t = " << q.t << ": SPH " << q.sph << ", Stokes " << q.exact);
    CHECK(std::abs(q.sph / q.exact - 1.0) < 0.01);
  }
  for (const auto& named : viscous_extensions()) {
    const std::vector<ShearReading> coarse = plate_shear(s, 0.02, 2.0, named.value, times);
    std::string line;
    for (const ShearReading& q : coarse)
      line += " " + std::to_string(q.sph / q.exact);
    WARN("Stokes plate at dx = 0.02, h/dx = 2, " << named.name
                                                 << ": SPH / exact at t = 1, 2, 4:" << line);
  }
}

namespace {

// Plane Couette flow: a channel periodic in x, [0, 1] x [0, H],
// the floor fixed and the roof set moving along x by a ramp to U; once steady
// (t >> H^2 / (pi^2 nu) = 1 s) the profile is u = U y / H and the shear mu U / H across
// the whole gap. The walls' ghosts are split by height into the floor's and the roof's
// solids, so that each has its own motion and its own force sum.
struct Couette {
  double U = 1.0, nu = 0.1, H = 1.0, t_ramp = 0.1, t_end = 12.0;
};

struct CouetteReading {
  double floor = 0.0, roof = 0.0;     // each wall's friction from eq. (12) over mu U / H
  double slope = 0.0;                 // the fitted du/dy of the fluid in [H/4, 3H/4] over U / H
  double u_floor = 0.0, u_roof = 0.0; // the fit's u at y = 0 and y = H over U
};

CouetteReading couette(const Couette& s, double dx, double h_over_dx, ViscousExtension e,
                       ViscousOperator op = Case::Scheme{}.viscous_operator) {
  StokesPlate plate;
  plate.U = s.U;
  plate.nu = s.nu;
  plate.H = s.H;
  Case c = plate_case(plate, dx, h_over_dx, e, op);
  c.domain.hi[0] = 1.0; // three kernel supports at dx = H/20
  const geometry::Scene scene = geometry::build_scene(c);
  std::vector<Solid> walls = geometry::make_solids(c, scene);
  REQUIRE(walls.size() == 1);
  const Solid& all = walls[0];
  Solid floor = all, roof = all;
  for (Solid* w : {&floor, &roof}) {
    w->ghost_position.clear();
    w->surface_point.clear();
    w->normal.clear();
    w->mirror_node.clear();
    w->sight_normal.clear();
    w->sight_plane.clear();
    w->two_faces.clear();
  }
  roof.name = "roof";
  for (std::size_t g = 0; g < all.ghost_position.size(); ++g) {
    Solid& w = all.ghost_position[g][1] + all.reference_point[1] < 0.5 * s.H ? floor : roof;
    w.ghost_position.push_back(all.ghost_position[g]);
    w.surface_point.push_back(all.surface_point[g]);
    w.normal.push_back(all.normal[g]);
    w.mirror_node.push_back(all.mirror_node[g]);
    if (!all.sight_normal.empty()) {
      w.sight_normal.push_back(all.sight_normal[g]);
      w.sight_plane.push_back(all.sight_plane[g]);
    }
    if (!all.two_faces.empty())
      w.two_faces.push_back(all.two_faces[g]);
  }
  roof.motion.law = MotionLawKind::ramp;
  roof.motion.velocity = Vec(s.U, 0.0);
  roof.motion.t_ramp = s.t_ramp;
  Simulation sim(c, initial_particles(c, scene.fluid, scene.fluid_volume), {roof, floor});
  boundary_test::run_to(sim, s.t_end);
  std::vector<double> dydt;
  const StagePowers p = sim.derivative(dydt);
  REQUIRE(p.force.size() == 2);
  CouetteReading r;
  const double length = c.domain.length(0), tau = s.nu * s.U / s.H; // rho0 = 1
  // The ghosts' force on the fluid: the roof's drags it along +U, the floor's holds it back.
  r.roof = p.force[0].viscous[0] / (length * tau);
  r.floor = -p.force[1].viscous[0] / (length * tau);
  const StateView<const double> y = sim.state();
  double sy = 0, su = 0, syy = 0, syu = 0, n = 0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    const double yi = y.r[1][i], ui = y.u[0][i];
    if (yi < 0.25 * s.H || yi > 0.75 * s.H)
      continue;
    sy += yi, su += ui, syy += yi * yi, syu += yi * ui, n += 1;
  }
  const double slope = (n * syu - sy * su) / (n * syy - sy * sy);
  const double u0 = (su - slope * sy) / n;
  r.slope = slope * s.H / s.U;
  r.u_floor = u0 / s.U;
  r.u_roof = (u0 + slope * s.H) / s.U;
  return r;
}

} // namespace

// Measured (t = 12 s), noslip_mirror: with the default, eq. (2)'s operator (monaghan), at
// h/dx = 2 no slip (u(0) = -8e-5 U, u(H) = 1.0002 U, slope 1.0003) and the walls' friction
// 0.977 and 0.971 of mu U / H (0.976, 0.971 at H/dx = 40: not a resolution error), at
// h/dx = 3 0.9953 and 0.9936: its shear on a square lattice, (d + 2) mu gamma
// sum_j V_j x^2 y^2 |W'(r)| / r^3, is 0.959 of mu gamma at h/dx = 2 and 0.991 at 3 for the
// Wendland C2 kernel. With Morris's operator, whose lattice sum mu gamma sum_j V_j y^2
// |W'(r)| / r is 0.9992 and 0.99991 (viscous_operator.hpp): 0.9987 and 0.9994 at h/dx = 2
// (u(0) = -5e-5 U, slope 1.0001), 0.9997 and 1.0001 at 3. u0m (u_g^V = u_B) slips: u(0) =
// 0.028 U at H/dx = 20, 0.015 U at 40 (a slip length of 0.6 dx), the friction 0.92 and
// 0.94 (monaghan); normal_kept reads as u0m here.
TEST_CASE("Couette flow: no slip at the walls, and each wall's friction from the force sums "
          "within 1 % of mu U / H at h/dx = 2 with Morris's operator, 3 % with the default, "
          "1 % at h/dx = 3") {
  const Couette s;
  const ViscousExtension e = Case{}.scheme.viscous_extension;
  const CouetteReading d = couette(s, s.H / 20, 2.0, e);
  INFO("h/dx = 2: floor " << d.floor << ", roof " << d.roof << ", slope " << d.slope << ", u(0) "
                          << d.u_floor << ", u(H) " << d.u_roof);
  CHECK(std::abs(d.u_floor) < 0.002);
  CHECK(std::abs(d.u_roof - 1.0) < 0.002);
  CHECK(std::abs(d.slope - 1.0) < 0.002);
  CHECK(std::abs(d.floor - 1.0) < 0.03);
  CHECK(std::abs(d.roof - 1.0) < 0.03);
  const CouetteReading wide = couette(s, s.H / 20, 3.0, e);
  INFO("h/dx = 3: floor " << wide.floor << ", roof " << wide.roof);
  CHECK(std::abs(wide.floor - 1.0) < 0.01);
  CHECK(std::abs(wide.roof - 1.0) < 0.01);
  const CouetteReading morris = couette(s, s.H / 20, 2.0, e, ViscousOperator::morris);
  INFO("h/dx = 2, Morris's operator: floor " << morris.floor << ", roof " << morris.roof
                                             << ", slope " << morris.slope << ", u(0) "
                                             << morris.u_floor);
  CHECK(std::abs(morris.u_floor) < 0.002);
  CHECK(std::abs(morris.slope - 1.0) < 0.002);
  CHECK(std::abs(morris.floor - 1.0) < 0.01);
  CHECK(std::abs(morris.roof - 1.0) < 0.01);
}
