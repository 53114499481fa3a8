// One step: particles reordered by cell, then four RK4 stages, each of which places
// the neighbour grid and evaluates the fluid right-hand side and the ledger powers.
#include "simulation.hpp"

#include "base/input_error.hpp"
#include "bodies/body_clearance.hpp"
#include "fluid/density_gradient.hpp"
#include "fluid/fluid_rhs.hpp"
#include "neighbours/instruction_set.hpp"
#include "neighbours/parallel.hpp"
#include "phase_clock.hpp"
#include "serial_exchange.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dsph {

SchemeParameters make_scheme(const Case& c) {
  return SchemeParameters(c);
}

double grid_pad(const Case& c) {
  return 2.0 * c.h() + 2.0 * c.resolution.dx;
}

Simulation::Simulation(const Case& c, FluidParticles particles, std::vector<Solid> solids,
                       std::shared_ptr<StageExchange> exchange)
    : case_(c), scheme_(make_scheme(c)), viscous_(c.scheme.viscous_extension),
      solids_(std::move(solids)), ghost_grid_(c.domain, scheme_.kernel.support(), grid_pad(c)),
      time_step_(choose_time_step(c)),
      tracker_interpolation_(c.domain, scheme_.kernel.support(), grid_pad(c)),
      grid_(c.domain, scheme_.kernel.support(), grid_pad(c)),
      exchange_(exchange ? std::move(exchange) : std::make_shared<SerialExchange>()) {
  // Chosen here, before any pass: a bad DELTASPH_ISA stops the run before it starts.
  pair_loop_instruction_set();
  // The open sides as solids of their own after the case's, for their ledger columns; their
  // buffer particles follow the fixed ghosts.
  std::int32_t open_solid[2] = {-1, -1};
  for (int side = 0; side < 2; ++side)
    if (side == 0 ? c.open.inflow.has_value() : c.open.outflow.has_value()) {
      Solid open;
      open.name = side == 0 ? "inflow" : "outflow";
      open_solid[side] = static_cast<std::int32_t>(solids_.size());
      open_solids_.push_back(open_solid[side]);
      open_tally_.emplace_back();
      solids_.push_back(std::move(open));
    }
  open_ = OpenBuffers(c, open_solid[0], open_solid[1]);
  ghosts_.layout(solids_, c.fluid.rho0 * c.resolution.dx * c.resolution.dx);
  if (c.open.outflow) {
    ghosts_.outflow_treatment = c.open.outflow->treatment;
    ghosts_.outflow_pressure = c.open.outflow->pressure_or(c.fluid.p_background);
  }
  ghost_sight_planes_ = ghosts_.sight_planes(c.h());
  fixed_sight_planes_ = ghost_sight_planes_.size();
  resize_open_ghosts();
  TrackerSeeds seeds = seed_trackers(c, solids_);
  layout_ = StateLayout(particles.size(), seeds.size());
  tracker_bands_ = std::move(seeds.band);
  const std::size_t n = particles.size();
  y_.assign(layout_.size(), 0.0);
  StateView<double> y(layout_, y_.data());
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < dim; ++a) {
      y.r[a][i] = particles.r[a][i];
      y.u[a][i] = particles.u[a][i];
    }
    y.rho[i] = particles.rho[i];
  }
  for (int a = 0; a < dim; ++a)
    std::copy(seeds.r[a].begin(), seeds.r[a].end(), y.tracker[a]);
  mass_ = std::move(particles.mass);
  free_index_.assign(solids_.size(), -1);
  for (std::size_t k = 0; k < solids_.size(); ++k)
    if (solids_[k].free.any()) {
      free_index_[k] = static_cast<int>(free_solids_.size());
      free_solids_.push_back(k);
    }
  free_y_.assign(free_solids_.size(), FreeBodyValues{});
  free_acceleration_.assign(free_solids_.size(), {});
  free_rates_.assign(free_solids_.size(), FreeBodyRates{});
  for (const std::size_t k : free_solids_)
    free_initial_.push_back(
        free_body_energies(solids_[k].motion, solids_[k].free, 0.0, FreeBodyValues{}).total());
  residual_floor_ = 1e-3 * c.fluid.rho0 * std::pow(c.reference.U, 3) * c.reference.L;
  fields_.resize(n); // the density-gradient pass sizes the shift velocity
  initial_ = exchange_->initial_energies(state(), mass_.data(), n, scheme_);
  home_tiles_now();
}

std::vector<std::int32_t> Simulation::tiles_of_cells_now() const {
  const std::size_t n = layout_.fluid();
  const StateView<const double> y = state();
  std::vector<std::int32_t> tiles(n);
  for (std::size_t i = 0; i < n; ++i)
    tiles[i] = grid_.tile_of(
        grid_.cell_of(Vec(case_.domain.wrap(0, y.r[0][i]), case_.domain.wrap(1, y.r[1][i]))));
  return tiles;
}

void Simulation::home_tiles_now() {
  home_tile_ = tiles_of_cells_now();
  home_tiles_fresh_ = true;
}

void Simulation::evaluate(double t, const std::vector<double>& y_flat,
                          std::vector<double>& dydt_flat, int stage) {
  const StateView<const double> own(layout_, y_flat.data());
  const StateView<double> own_dydt(layout_, dydt_flat.data());
  if (!in_step_ && !home_tiles_fresh_)
    throw std::logic_error("Simulation::evaluate: outside a step the particles must first go "
                           "to the owners of their cells now (settle_outside_step)");
  PhaseClock clock;
  // The points the passes see: this process's particles, or a rank's own particles and
  // its halo's, computing only its own (their home tiles; the halo's are -1).
  points_ = exchange_->gather(layout_, own, own_dydt, mass_.data(), home_tile_);
  const std::size_t n = points_.layout.fluid();
  const StateView<const double> y = points_.state;
  const StateView<double> dydt = points_.derivative;
  const double* mass = points_.mass;
  fields_.resize(n);
  fields_.update_position(case_.domain, y.r, n);
  grid_.build({fields_.position[0].data(), fields_.position[1].data()}, n);
  fields_.update_pressure_and_volume(scheme_, y.rho, mass, n);
  phases_.grid += clock.lap();
  OtherPoints& ghost_points = ghost_points_;
  ghost_points = OtherPoints{};
  if (ghosts_.size() > 0) {
    states_.resize(solids_.size());
    for (std::size_t s = 0; s < solids_.size(); ++s)
      states_[s] = solid_state(s, t, free_values_at(stage));
    ghosts_.place(solids_, states_, case_.domain);
    open_.place(t, in_step_ ? step_start_ : t_, ghosts_, ghosts_.fixed_count());
    if (in_step_ && stage == 3)
      last_stage_time_ = t;
    ghost_points.r = {ghosts_.position[0].data(), ghosts_.position[1].data()};
    ghost_points.normal = {ghosts_.sight[0].data(), ghosts_.sight[1].data()};
    ghost_points.plane = ghost_sight_planes_.data();
    ghost_grid_.build(ghost_points.r, ghosts_.size());
    ghost_points.grid = &ghost_grid_;
    const std::vector<char>* extend = exchange_->ghosts_to_extend(ghosts_);
    const ExtensionCounts counts = exchange_->share_ghosts(
        ghosts_, extend_to_ghosts(scheme_, viscous_, grid_, y, fields_, ghosts_, extend));
    extension_counts_.shepard += counts.shepard;
    extension_counts_.empty += counts.empty;
  }
  phases_.ghosts += clock.lap();
  compute_density_gradient(scheme_, grid_, y.rho, fields_, ghost_points, ghosts_,
                           &neighbour_lists_);
  // The halo's, from their owners, for the right-hand side.
  halo_fields_.assign({fields_.density_gradient[0].data(), fields_.density_gradient[1].data()});
  if (scheme_.shifting != Shifting::none)
    halo_fields_.insert(halo_fields_.end(),
                        {fields_.shift_velocity[0].data(), fields_.shift_velocity[1].data()});
  exchange_->share_halo(halo_fields_);
  phases_.density_gradient += clock.lap();
  const HomeTiles home{points_.home_tile, exchange_->tiles()};
  const std::size_t slots = fluid_rhs_slots(solids_.size());
  const std::vector<double> partials =
      fluid_rhs_partials(scheme_, grid_, y, mass, fields_, ghost_points, ghosts_, solids_.size(),
                         dydt, &neighbour_lists_, home);
  exchange_->own_derivatives(own_dydt);
  StagePowers powers = stage_powers(sum_tiles(partials, slots), solids_.size(), own_dydt);
  phases_.rhs += clock.lap();
  // Every rank of a cut run carries every tracker; each one's velocity is read from the
  // fluid by the rank that owns its cell.
  if (layout_.trackers() > 0) {
    tracker_interpolation_.velocity(
        scheme_.kernel, grid_, {fields_.position[0].data(), fields_.position[1].data()},
        {y.u[0], y.u[1]}, fields_.volume.data(), {own.tracker[0], own.tracker[1]},
        layout_.trackers(), {own_dydt.tracker[0], own_dydt.tracker[1]}, exchange_->own_cells());
    exchange_->share_tracker_velocities({own.tracker[0], own.tracker[1]}, layout_.trackers(),
                                        {own_dydt.tracker[0], own_dydt.tracker[1]});
  }
  phases_.trackers += clock.lap();

  last_powers_ = std::move(powers);
  const StagePowers& p = last_powers_;
  ++stages_evaluated_;
  if (in_step_) {
    transport_held_.particle_stages += p.transport_held;
    transport_held_.most_at_a_stage =
        std::max<long long>(transport_held_.most_at_a_stage, p.transport_held);
  }
  // A start from rest has every term near zero at first (4e-11 W/m at the cylinder's
  // first step), where round-off of sums of far larger pair terms would read as a large
  // relative residual: the scale is at least a thousandth of rho0 U^3 L.
  const double scale = std::max(p.scale(), residual_floor_);
  if (scale > 0.0) {
    max_identity_residual_ =
        std::max(max_identity_residual_, std::abs(p.identity_residual()) / scale);
    max_eq17_residual_ = std::max(max_eq17_residual_, std::abs(p.boundary.eq17_residual()) / scale);
  }
  // The free bodies' equations (1) from the fluid's force on them, minus eq. (12)'s.
  const std::vector<FreeBodyValues>& free = free_values_at(stage);
  for (std::size_t b = 0; b < free_solids_.size(); ++b) {
    const std::size_t k = free_solids_[b];
    FluidLoad load;
    load.force = -(p.force[k].pressure + p.force[k].viscous);
    load.moment = -p.force[k].moment;
    load.Pbf = p.solid[k].Pbf();
    free_rates_[b] = free_body_rates(solids_[k].motion, solids_[k].free, t, free[b], load);
    // The ghosts' Neumann condition reads the acceleration of the previous step's last stage
    // through a whole step, so that the four stages of a step see one right-hand side.
    if (in_step_ && stage == 3)
      free_acceleration_[b] = free_rates_[b].acceleration;
    max_free_identity_residual_ =
        std::max(max_free_identity_residual_, std::abs(free_rates_[b].identity_residual) /
                                                  std::max(free_rates_[b].scale, residual_floor_));
  }
  if (stage == 0 && sample_this_step_)
    sampled_row_ = make_row(t, y_flat, p);
  if (stage_observer_)
    stage_observer_(t, p);
  phases_.ledger += clock.lap();
  phases_.evaluate += clock.total();
}

LedgerRow Simulation::make_row(double t, const std::vector<double>& y_flat,
                               const StagePowers& p) const {
  const StateView<const double> y(layout_, y_flat.data());
  LedgerRow row;
  row.t = t;
  // Per home tile as a decomposition adds them (the ranks' sum when cut); outside a step
  // each particle's home tile is that of its cell now (home_tiles_now).
  row.energies = energies_from(
      sum_tiles(energy_partials(y, mass_.data(), layout_.fluid(), scheme_.eos, scheme_.gravity,
                                home_tile_.data(), exchange_->tiles(), grid_.tile_count()),
                3));
  row.powers = p;
  row.Q_V = y[Integral::Q_V];
  row.Q_delta = y[Integral::Q_delta];
  row.W_bf = y[Integral::W_bf];
  row.W_s = y[Integral::W_s];
  row.dW = y[Integral::dW];
  row.W_shift = y[Integral::W_shift];
  row.identity_residual = p.identity_residual();
  // eq. (21): E_M + E_C + Q_V - W_bf + (Q_delta - dW) - W_shift = E_M0 + E_C0, less what
  // the particles carried in through the open sides.
  double carried = 0.0;
  for (const OpenSideTally& side : open_tally_) {
    row.carried.push_back(side.energy);
    carried += side.energy;
  }
  row.balance_residual = row.energies.E_M() + row.energies.E_C + row.Q_V - row.W_bf +
                         (row.Q_delta - row.dW) - row.W_shift - carried -
                         (initial_.E_M() + initial_.E_C);
  row.states = states_;
  // The free bodies' balances (3): with the fluid's, the whole system's.
  row.system_balance_residual = row.balance_residual;
  const std::vector<FreeBodyValues>& free = free_values_at(0);
  for (std::size_t b = 0; b < free_solids_.size(); ++b) {
    const Solid& s = solids_[free_solids_[b]];
    const FreeBodyValues& v = free[b];
    const FreeBodyEnergies e = free_body_energies(s.motion, s.free, t, v);
    FreeBodyLedger L;
    L.E_K = e.E_K, L.E_P = e.E_P, L.E_S = e.E_S;
    L.W_fluid = v[kWfluid], L.Q_D = v[kQdamp], L.W_A = v[kWanchor], L.W_drive = v[kWdrive];
    L.identity_residual = free_rates_[b].identity_residual;
    L.balance_residual =
        e.total() + L.W_fluid + L.Q_D - L.W_A - L.W_drive - free_initial_[b]; // (3)
    row.system_balance_residual += L.balance_residual;
    row.free.push_back(L);
    if (free_solids_[b] < row.states.size()) {
      RigidState& st = row.states[free_solids_[b]];
      const std::array<double, free_dof_count>& a = free_rates_[b].acceleration;
      for (int d = 0; d < dim; ++d)
        if (s.free.free[d])
          st.acceleration[d] = a[d];
      if (s.free.free[dim])
        st.alpha = a[dim];
    }
  }
  return row;
}

void Simulation::settle_outside_step() {
  if (in_step_ || home_tiles_fresh_)
    return;
  exchange_->migrate(layout_, y_, mass_); // the particles keep one process's order (keys)
  fields_.resize(layout_.fluid());
  home_tiles_now();
}

LedgerRow Simulation::current_row() {
  settle_outside_step();
  sample_this_step_ = true;
  evaluate(t_, y_, rk_.spare(y_.size()), 0);
  sample_this_step_ = false;
  return sampled_row_;
}

const OutputFields& Simulation::output_fields() {
  settle_outside_step();
  const bool sampled = sample_this_step_;
  sample_this_step_ = false;
  std::vector<double>& dydt_flat = rk_.spare(y_.size());
  evaluate(t_, y_, dydt_flat, 0);
  sample_this_step_ = sampled;
  compute_output_fields(scheme_.kernel, grid_, points_.state, fields_, ghost_points_, ghosts_,
                        output_);
  // The halo's vorticity, which its owners computed from all its neighbours.
  exchange_->share_halo({output_.vorticity.data()});
  const StateView<const double> dydt(layout_, dydt_flat.data());
  for (int a = 0; a < dim; ++a)
    tracker_velocity_[a].assign(dydt.tracker[a], dydt.tracker[a] + layout_.trackers());
  return output_;
}

Simulation::VelocityNoise Simulation::velocity_noise(double vorticity) {
  const OutputFields& out = output_fields();
  // Per tile of each particle's cell now, as current_row sums the energies.
  const std::vector<double> sums =
      sum_tiles(particle_partials(layout_.fluid(), home_tile_.data(), exchange_->tiles(),
                                  grid_.tile_count(), 2,
                                  [&](std::size_t i, double* partial) {
                                    const std::size_t k = point_of(i);
                                    if (std::abs(out.vorticity[k]) < vorticity)
                                      return;
                                    partial[0] += out.velocity_noise[k] * out.velocity_noise[k];
                                    partial[1] += 1.0;
                                  }),
                2);
  VelocityNoise noise;
  noise.particles = static_cast<std::size_t>(sums[1]);
  if (noise.particles > 0)
    noise.rms = std::sqrt(sums[0] / sums[1]);
  return noise;
}

StagePowers Simulation::derivative(std::vector<double>& dydt) {
  settle_outside_step();
  dydt.resize(y_.size());
  evaluate(t_, y_, dydt, 0);
  return last_powers_;
}

std::vector<std::string> Simulation::solid_names() const {
  std::vector<std::string> names;
  for (const Solid& s : solids_)
    names.push_back(s.name);
  return names;
}

RigidState Simulation::solid_state(std::size_t s, double t,
                                   const std::vector<FreeBodyValues>& free) const {
  const int b = free_index_[s];
  if (b < 0)
    return rigid_state(solids_[s].motion, t);
  return free_rigid_state(solids_[s].motion, solids_[s].free, t, free[static_cast<std::size_t>(b)],
                          free_acceleration_[static_cast<std::size_t>(b)]);
}

std::vector<RigidState> Simulation::solid_states() const {
  std::vector<RigidState> states;
  for (std::size_t s = 0; s < solids_.size(); ++s)
    states.push_back(solid_state(s, t_, free_y_));
  return states;
}

std::vector<std::string> Simulation::free_body_names() const {
  std::vector<std::string> names;
  for (const std::size_t k : free_solids_)
    names.push_back(solids_[k].name);
  return names;
}

Simulation::Penetration Simulation::particles_inside_bodies(double grazing_depth) const {
  const StateView<const double> y = state();
  const std::vector<RigidState> states = solid_states();
  Penetration inside;
  for (std::size_t s = 0; s < solids_.size(); ++s) {
    const Solid& solid = solids_[s];
    if (solid.is_walls())
      continue;
    const BodyInterior interior(solid, states[s], case_.domain);
    for (std::size_t i = 0; i < layout_.fluid(); ++i)
      if (const std::optional<Vec> x = interior.contains(Vec(y.r[0][i], y.r[1][i]))) {
        ++inside.count;
        const double depth = distance_to_outline(solid, states[s], *x);
        ++(depth > grazing_depth ? inside.entered : inside.grazing);
        if (depth > inside.max_depth) {
          inside.max_depth = depth;
          inside.deepest = *x;
          inside.solid = s;
        }
      }
  }
  return inside;
}

std::size_t Simulation::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t total = bytes(y_) + bytes(mass_) + bytes(home_tile_) + rk_.memory_bytes();
  total += bytes(fields_.pressure) + bytes(fields_.volume);
  for (int a = 0; a < dim; ++a)
    total += bytes(fields_.position[a]) + bytes(fields_.density_gradient[a]) +
             bytes(fields_.shift_velocity[a]);
  return total + grid_.memory_bytes() + tracker_interpolation_.memory_bytes() +
         neighbour_lists_.memory_bytes();
}

std::size_t Simulation::pair_count() {
  refuse_cut("pair_count");
  const std::size_t n = layout_.fluid();
  const StateView<const double> y(layout_, y_.data());
  fields_.update_position(case_.domain, y.r, n);
  const PerAxis<const double*> r{fields_.position[0].data(), fields_.position[1].data()};
  grid_.build(r, n);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i)
    grid_.for_each_neighbour(Vec(r[0][i], r[1][i]), r,
                             [&](std::int32_t, const Vec&, double) { ++pairs; });
  return pairs;
}

void Simulation::sort_by_cell() {
  exchange_->migrate(layout_, y_, mass_);
  fields_.resize(layout_.fluid());
  const std::size_t n = layout_.fluid();
  const StateView<const double> y(layout_, y_.data());
  fields_.update_position(case_.domain, y.r, n);
  grid_.build({fields_.position[0].data(), fields_.position[1].data()}, n);
  const std::vector<std::int32_t>& order = grid_.sorted();
  std::vector<double>& sorted = rk_.spare(y_.size());
  const double* src = y_.data();
  double* dst = sorted.data();
  for (int b = 0; b < StateLayout::particle_blocks; ++b) {
    const std::size_t off = b * n;
    parallel_for(static_cast<std::ptrdiff_t>(n),
                 [=, &order](std::ptrdiff_t k) { dst[off + k] = src[off + order[k]]; });
  }
  for (std::size_t k = StateLayout::particle_blocks * n; k < y_.size(); ++k)
    sorted[k] = y_[k];
  y_.swap(sorted);
  // The masses reordered through the unsorted state, which `sorted` now holds and
  // nothing reads again, rather than through an array of their own (8 bytes a particle).
  double* mass_sorted = sorted.data();
  home_tile_.resize(n);
  const PerAxis<const double*> x{fields_.position[0].data(), fields_.position[1].data()};
  for (std::size_t k = 0; k < n; ++k) {
    mass_sorted[k] = mass_[order[k]];
    home_tile_[k] = grid_.tile_of(grid_.cell_of(Vec(x[0][order[k]], x[1][order[k]])));
  }
  std::copy_n(mass_sorted, n, mass_.data());
  exchange_->sorted(grid_);
}

void Simulation::step(bool sample_ledger) {
  PhaseClock clock;
  const double evaluated = phases_.evaluate;
  sort_by_cell();
  phases_.sort += clock.lap();
  sample_this_step_ = sample_ledger;
  in_step_ = true;
  step_start_ = t_;
  const double dt = time_step_.dt;
  // The free bodies' values advance through the same stages as the fluid's, with the
  // arithmetic of RungeKutta4::step.
  free_accumulated_ = free_y_;
  free_stage_values_ = free_y_;
  rk_.step(t_, dt, y_,
           [this, dt](double t, const std::vector<double>& y, std::vector<double>& dydt, int s) {
             evaluate(t, y, dydt, s);
             const double w = RungeKutta4::stage_weight[s] * dt;
             const double next = s < 3 ? RungeKutta4::stage_offset[s + 1] * dt : 0.0;
             for (std::size_t b = 0; b < free_y_.size(); ++b)
               for (int v = 0; v < kFreeValues; ++v) {
                 const double k = free_rates_[b].derivative[v];
                 free_accumulated_[b][v] += w * k;
                 if (s < 3)
                   free_stage_values_[b][v] = free_y_[b][v] + next * k;
               }
           });
  free_y_.swap(free_accumulated_);
  in_step_ = false;
  home_tiles_fresh_ = false;
  sample_this_step_ = false;
  ++step_;
  t_ = step_ * dt; // no drift of the stage times over long runs
  // The Runge-Kutta combinations of the stages: what rk_.step did besides evaluating.
  phases_.update += clock.lap() - (phases_.evaluate - evaluated);
  check_finite();
  if (!free_solids_.empty()) {
    // A free body that the flow carries within the kernel support of a wall or another body
    // stops the run as a divergence does (its last checkpoint kept).
    try {
      check_clearance_at(solids_, solid_states(), case_.domain, kernel_clearance(case_), t_,
                         case_.time.end);
    } catch (const InputError& e) {
      throw Divergence(std::string("a free body left the fluid's room: ") + e.what());
    }
  }
  if (open_.any())
    cross_open_sides();
  if (layout_.trackers() > 0) {
    StateView<double> y(layout_, y_.data());
    tracker_projections_ += static_cast<long>(keep_trackers_in_fluid(
        case_.domain, solids_, solid_states(), {y.tracker[0], y.tracker[1]}, layout_.trackers()));
  }
  phases_.checks += clock.lap();
}

bool Simulation::reads_at(const Vec& x) const {
  const std::vector<char>* own = exchange_->own_cells();
  return !own || (*own)[static_cast<std::size_t>(
                     grid_.cell_of(Vec(case_.domain.wrap(0, x[0]), case_.domain.wrap(1, x[1]))))];
}

std::vector<double> Simulation::sum_tiles(const std::vector<double>& partials,
                                          std::size_t slots) const {
  return exchange_->sum(partials, slots);
}

void Simulation::refuse_cut(const char* what) const {
  if (exchange_->cut())
    throw std::logic_error(std::string("Simulation::") + what +
                           " reads the fluid of one process; a run cut among ranks has none yet");
}

void Simulation::check_finite() const {
  const std::size_t n = layout_.fluid();
  const StateView<const double> y(layout_, y_.data());
  std::string diverged;
  for (std::size_t i = 0; i < n && diverged.empty(); ++i) {
    bool ok = y.rho[i] > 0.0 && std::isfinite(y.rho[i]);
    for (int a = 0; a < dim; ++a)
      ok = ok && std::isfinite(y.r[a][i]) && std::isfinite(y.u[a][i]);
    if (!ok) {
      std::ostringstream msg;
      msg << "the run diverged at t = " << t_ << " (step " << step_ << "): fluid particle " << i
          << (exchange_->cut() ? " of its rank" : "") << " at (" << y.r[0][i] << ", " << y.r[1][i]
          << ") has rho = " << y.rho[i] << ", u = (" << y.u[0][i] << ", " << y.u[1][i] << ")";
      diverged = msg.str();
    }
  }
  // Every rank of a cut run stops at the same step, with the first rank's message.
  diverged = exchange_->first_divergence(diverged);
  if (!diverged.empty())
    throw Divergence(diverged);
}

} // namespace dsph
