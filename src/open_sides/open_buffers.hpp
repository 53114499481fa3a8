// The buffer particles of a case's open sides (open_boundary.hpp), which the fluid sees
// as it sees ghosts: the inflow's lattice rows moving in with the imposed velocity, each
// particle becoming fluid once it has crossed the side, and the outflow's, the fluid
// particles that crossed it, carried on until they lie a kernel support beyond it.
//
// Every rank of a cut run holds every buffer particle and places and advances it the
// same way, from closed forms (the inflow) or from values every rank has (the outflow):
// what crosses is decided the same way, in the same order, for any rank count.
#pragma once

#include "base/case.hpp"
#include "bodies/ghost_particles.hpp"
#include "fluid/initial_conditions.hpp"
#include "open_boundary.hpp"

#include <cstdint>
#include <vector>

namespace dsph {

class OpenBuffers {
public:
  OpenBuffers() = default;
  // inflow_solid, outflow_solid: the indices of the open sides' solids (their ledger
  // columns), -1 for a side the case does not have.
  OpenBuffers(const Case& c, std::int32_t inflow_solid, std::int32_t outflow_solid);

  bool any() const { return inflow_ || outflow_; }
  std::size_t inflow_count() const { return inflow_ ? rows_.size() * columns_ : 0; }
  std::size_t outflow_count() const { return out_v_[0].size(); }
  std::size_t count() const { return inflow_count() + outflow_count(); }

  // The buffer particles at time t of the step that started at t_step, into ghosts
  // [first, first + count()) (GhostParticles::resize_open made the room): positions and
  // the nodes their fields are read at (the inflow's: their reflections through the side;
  // the outflow's: the foot of their perpendicular on it), the inward normal and sight,
  // u_B (the inflow's imposed velocity, the outflow's reference velocity U_ref e), a_B . n,
  // (r* - r_g) . n, the solid and the kind. The inflow's are those not yet fluid; the
  // outflow's move from where they were at t_step at their velocity.
  void place(double t, double t_step, GhostParticles& ghosts, std::size_t first) const;

  // The inflow's buffer particles that have come into the tank by t, as the fluid
  // particles they become, in row order: at their place at t, with the imposed velocity,
  // the density of their ghost at t (the ghosts placed at t, their fields extended) and
  // the ghost mass. They leave the buffer; the rows' next ones take their places.
  FluidParticles take_arrivals(double t, const GhostParticles& ghosts, std::size_t first);

  // Whether x lies beyond an open side: 0 the inflow's, 1 the outflow's, -1 neither.
  int beyond(const Vec& x) const;

  // At a step's end: the outflow's particles moved from t_step to t, then given the
  // velocity of their ghost's last extension (their motion out of the tank kept, none
  // back into it), and those a kernel support and a spacing beyond the side dropped.
  void advance_outflow(double t_step, double t, const GhostParticles& ghosts, std::size_t first);
  // Fluid particles that crossed the outflow join its buffer, moving with their velocity.
  void add_to_outflow(const FluidParticles& leaving);

  // U_ref of the characteristic outflow: the fluid's normal velocity (along e) within 2h
  // of the side, per lattice row along it, as a running mean over the relaxation time.
  // strip_slots(): the number of sums strip_sums needs; strip_row(x): the row whose sums
  // a fluid particle at x adds to (-1: not in the strip); update_reference: one step of
  // the mean from the sums (u . e, count per row) over dt.
  std::size_t strip_slots() const { return outflow_ ? 2 * reference_.size() : 0; }
  long strip_row(const Vec& x) const;
  Vec outward() const { return -outflow_side_.inward(); }
  void update_reference(const std::vector<double>& sums, double dt);

  // What a checkpoint holds: the outflow's particles (x then y positions, then their
  // velocities), the reference velocities, and how many of each inflow row's particles
  // have come in.
  std::vector<double> outflow_state() const;
  const std::vector<double>& reference() const { return reference_; }
  const std::vector<long long>& inflow_entered() const { return entered_; }
  // Throws std::invalid_argument for arrays that do not fit.
  void restore(const std::vector<double>& outflow_state, const std::vector<double>& reference,
               const std::vector<long long>& inflow_entered);

private:
  Domain domain_;
  bool inflow_ = false, outflow_ = false;
  std::int32_t inflow_solid_ = -1, outflow_solid_ = -1;
  Inflow in_;
  TankSide outflow_side_;
  double dx_ = 0.0, h_ = 0.0, mass_ = 0.0, relaxation_ = 0.0;
  // The inflow: its rows' coordinates along the side and profile values; columns_ buffer
  // particles a row, spaced dx.
  std::vector<double> rows_, profile_;
  std::vector<long long> entered_; // of each row's particles, how many are fluid now
  std::size_t columns_ = 0;
  // The outflow's particles at the step's start, and their velocities through the step.
  PerAxis<std::vector<double>> out_x_, out_v_;
  std::vector<double> reference_; // U_ref per lattice row along the outflow [m/s]

  double side_coordinate(const TankSide& s) const;
  // How far row j's particles have come in by t, and how many of them are in the tank.
  double travelled(std::size_t j, double t) const;
  long long entered(double travelled) const;
  std::size_t reference_row(double along) const;
};

} // namespace dsph
