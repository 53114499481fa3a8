// Placement, crossing and advance of the open sides' buffer particles.
#include "open_buffers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dsph {

OpenBuffers::OpenBuffers(const Case& c, std::int32_t inflow_solid, std::int32_t outflow_solid)
    : domain_(c.domain), inflow_(c.open.inflow.has_value()), outflow_(c.open.outflow.has_value()),
      inflow_solid_(inflow_solid), outflow_solid_(outflow_solid), dx_(c.resolution.dx), h_(c.h()),
      mass_(c.fluid.rho0 * c.resolution.dx * c.resolution.dx) {
  if (inflow_) {
    in_ = *c.open.inflow;
    const int b = in_.side.along();
    const double a0 = domain_.lo[b], a1 = domain_.hi[b];
    const long n = std::lround(std::floor(domain_.length(b) / dx_ + 1e-9));
    for (long j = 0; j < n; ++j) {
      const double y = a0 + (j + 0.5) * dx_; // the lattice's rows (geometry/lattice.hpp)
      rows_.push_back(y);
      profile_.push_back(inflow_profile(in_, y, a0, a1));
    }
    // A kernel support of them behind the side, and one more: a fluid particle on the
    // side sees a full support at any fraction of a spacing the rows have come in.
    columns_ = static_cast<std::size_t>(std::ceil(2.0 * h_ / dx_ - 1e-9)) + 1;
    entered_.assign(rows_.size(), 0);
  }
  if (outflow_) {
    outflow_side_ = c.open.outflow->side;
    relaxation_ = c.open.outflow->relaxation_time;
    const int b = outflow_side_.along();
    const long n = std::lround(std::floor(domain_.length(b) / dx_ + 1e-9));
    reference_.assign(static_cast<std::size_t>(std::max(1L, n)), c.initial.velocity.dot(outward()));
    // At the start the tank's lattice continued a buffer's depth beyond the side, moving
    // with the initial flow: the fluid next to the side sees a full support from the first
    // step, not a free surface.
    const int a = outflow_side_.axis;
    const double base = side_coordinate(outflow_side_), sign = outflow_side_.inward()[a];
    const std::size_t columns = static_cast<std::size_t>(std::ceil(2.0 * h_ / dx_ - 1e-9)) + 1;
    for (long j = 0; j < n; ++j)
      for (std::size_t m = 0; m < columns; ++m) {
        Vec x, v = c.initial.velocity;
        x[a] = base - sign * (m + 0.5) * dx_;
        x[b] = domain_.lo[b] + (j + 0.5) * dx_;
        v -= std::min(0.0, v.dot(outward())) * outward();
        for (int d = 0; d < dim; ++d) {
          out_x_[d].push_back(x[d]);
          out_v_[d].push_back(v[d]);
        }
      }
  }
}

double OpenBuffers::side_coordinate(const TankSide& s) const {
  return s.end == 0 ? domain_.lo[s.axis] : domain_.hi[s.axis];
}

double OpenBuffers::travelled(std::size_t j, double t) const {
  return in_.speed * profile_[j] * inflow_start_factor(in_, t).integral;
}

long long OpenBuffers::entered(double X) const {
  // Particle k of a row lies (k + 1/2) dx - X behind the side: in the tank once that is
  // not positive, written as place() writes it.
  auto inside = [&](long long k) { return !((k + 0.5) * dx_ - X > 0.0); };
  long long c = std::max(0LL, static_cast<long long>(std::floor(X / dx_ - 0.5)) + 1);
  while (c > 0 && !inside(c - 1))
    --c;
  while (inside(c))
    ++c;
  return c;
}

std::size_t OpenBuffers::reference_row(double along) const {
  const int b = outflow_side_.along();
  const double k = std::floor((along - domain_.lo[b]) / dx_);
  return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(reference_.size() - 1)));
}

void OpenBuffers::place(double t, double t_step, GhostParticles& g, std::size_t first) const {
  std::size_t k = first;
  if (inflow_) {
    const int a = in_.side.axis, b = in_.side.along();
    const Vec n = in_.side.inward();
    const double base = side_coordinate(in_.side);
    const StartFactor f = inflow_start_factor(in_, t);
    for (std::size_t j = 0; j < rows_.size(); ++j) {
      const double X = in_.speed * profile_[j] * f.integral;
      const long long c = entered_[j];
      const double u = in_.speed * profile_[j] * f.f;
      for (std::size_t m = 0; m < columns_; ++m, ++k) {
        const double behind = (c + static_cast<long long>(m) + 0.5) * dx_ - X; // > 0 outside
        g.position[a][k] = base - n[a] * behind;
        g.position[b][k] = rows_[j];
        g.mirror[a][k] = base + n[a] * behind;
        g.mirror[b][k] = rows_[j];
        g.mirror_distance[k] = 2.0 * behind;
        g.surface_acceleration[k] = in_.speed * profile_[j] * f.rate;
        for (int d = 0; d < dim; ++d) {
          g.normal[d][k] = g.sight[d][k] = n[d];
          g.u_B[d][k] = u * n[d];
        }
        g.solid[k] = inflow_solid_;
        g.open[k] = OpenGhost::inflow;
      }
    }
  }
  if (outflow_) {
    const int a = outflow_side_.axis, b = outflow_side_.along();
    const Vec n = outflow_side_.inward();
    const double base = side_coordinate(outflow_side_);
    const double tau = t - t_step;
    for (std::size_t q = 0; q < outflow_count(); ++q, ++k) {
      Vec x;
      for (int d = 0; d < dim; ++d)
        x[d] = domain_.wrap(d, out_x_[d][q] + tau * out_v_[d][q]);
      const double beyond = -n[a] * (x[a] - base); // >= 0 outside
      g.position[a][k] = x[a];
      g.position[b][k] = x[b];
      // Read at the side itself, not at the particle's reflection through it: a sound wave
      // mirrored into the buffer would come back (6.0 % of a pulse's amplitude, against
      // 2.9 % so; test_open_channel).
      g.mirror[a][k] = base;
      g.mirror[b][k] = x[b];
      g.mirror_distance[k] = beyond;
      g.surface_acceleration[k] = 0.0;
      const double U = reference_[reference_row(x[b])];
      for (int d = 0; d < dim; ++d) {
        g.normal[d][k] = g.sight[d][k] = n[d];
        g.u_B[d][k] = -U * n[d];
      }
      g.solid[k] = outflow_solid_;
      g.open[k] = OpenGhost::outflow;
    }
  }
}

FluidParticles OpenBuffers::take_arrivals(double t, const GhostParticles& g, std::size_t first) {
  FluidParticles in;
  if (!inflow_)
    return in;
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const long long before = entered_[j];
    const long long now = std::max(before, entered(travelled(j, t)));
    entered_[j] = now;
    for (long long k = before; k < now; ++k) {
      const std::size_t m = static_cast<std::size_t>(k - before);
      if (m >= columns_) // a row that came in faster than a kernel support a step
        throw std::logic_error("an inflow row came in by more than its buffer in one step");
      const std::size_t q = first + j * columns_ + m;
      in.push_back(Vec(g.position[0][q], g.position[1][q]), Vec(g.u_B[0][q], g.u_B[1][q]),
                   g.density[q], mass_);
    }
  }
  return in;
}

int OpenBuffers::beyond(const Vec& x) const {
  auto outside = [&](const TankSide& s) {
    return s.inward()[s.axis] * (x[s.axis] - side_coordinate(s)) < 0.0;
  };
  if (inflow_ && outside(in_.side))
    return 0;
  if (outflow_ && outside(outflow_side_))
    return 1;
  return -1;
}

void OpenBuffers::advance_outflow(double t_step, double t, const GhostParticles& g,
                                  std::size_t first) {
  if (!outflow_)
    return;
  const int a = outflow_side_.axis;
  const Vec e = outward();
  const double base = side_coordinate(outflow_side_);
  const double tau = t - t_step, end = 2.0 * h_ + dx_;
  std::size_t kept = 0;
  for (std::size_t q = 0; q < outflow_count(); ++q) {
    const std::size_t k = first + inflow_count() + q;
    Vec x, v(g.u_C[0][k], g.u_C[1][k]);
    for (int d = 0; d < dim; ++d)
      x[d] = out_x_[d][q] + tau * out_v_[d][q];
    if (e[a] * (x[a] - base) > end)
      continue;
    v -= std::min(0.0, v.dot(e)) * e; // never back into the tank
    for (int d = 0; d < dim; ++d) {
      out_x_[d][kept] = x[d];
      out_v_[d][kept] = v[d];
    }
    ++kept;
  }
  for (int d = 0; d < dim; ++d) {
    out_x_[d].resize(kept);
    out_v_[d].resize(kept);
  }
}

void OpenBuffers::add_to_outflow(const FluidParticles& leaving) {
  const Vec e = outward();
  for (std::size_t i = 0; i < leaving.size(); ++i) {
    Vec v(leaving.u[0][i], leaving.u[1][i]);
    v -= std::min(0.0, v.dot(e)) * e;
    for (int d = 0; d < dim; ++d) {
      out_x_[d].push_back(leaving.r[d][i]);
      out_v_[d].push_back(v[d]);
    }
  }
}

long OpenBuffers::strip_row(const Vec& x) const {
  if (!outflow_)
    return -1;
  const int a = outflow_side_.axis;
  const double inside = outflow_side_.inward()[a] * (x[a] - side_coordinate(outflow_side_));
  if (inside < 0.0 || inside >= 2.0 * h_)
    return -1;
  return static_cast<long>(
      reference_row(domain_.wrap(outflow_side_.along(), x[outflow_side_.along()])));
}

void OpenBuffers::update_reference(const std::vector<double>& sums, double dt) {
  if (!outflow_ || !(dt > 0.0))
    return;
  const double w = relaxation_ > 0.0 ? std::min(1.0, dt / relaxation_) : 1.0;
  for (std::size_t r = 0; r < reference_.size(); ++r)
    if (sums[2 * r + 1] > 0.0)
      reference_[r] += w * (sums[2 * r] / sums[2 * r + 1] - reference_[r]);
}

std::vector<double> OpenBuffers::outflow_state() const {
  std::vector<double> s;
  for (const auto* v : {&out_x_[0], &out_x_[1], &out_v_[0], &out_v_[1]})
    s.insert(s.end(), v->begin(), v->end());
  return s;
}

void OpenBuffers::restore(const std::vector<double>& state, const std::vector<double>& reference,
                          const std::vector<long long>& inflow_entered) {
  if (state.size() % (2 * dim) != 0 || (outflow_ && reference.size() != reference_.size()) ||
      (!outflow_ && (!state.empty() || !reference.empty())) ||
      inflow_entered.size() != entered_.size())
    throw std::invalid_argument("the snapshot's outflow buffer (" + std::to_string(state.size()) +
                                " values, " + std::to_string(reference.size()) +
                                " reference rows) does not fit this case's open sides");
  const std::size_t n = state.size() / (2 * dim);
  for (int d = 0; d < dim; ++d) {
    out_x_[d].assign(state.begin() + d * n, state.begin() + (d + 1) * n);
    out_v_[d].assign(state.begin() + (dim + d) * n, state.begin() + (dim + d + 1) * n);
  }
  if (outflow_)
    reference_ = reference;
  entered_ = inflow_entered;
}

} // namespace dsph
