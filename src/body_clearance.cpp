// The bodies' outlines carried along their motion laws, sample by sample.
#include "body_clearance.hpp"

#include "input_error.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace dsph {

namespace {

struct Placed {
  std::vector<Vec> outline; // world coordinates
  Vec lo, hi;
};

void place(const Solid& s, const RigidState& st, Placed& p) {
  const double inf = std::numeric_limits<double>::infinity();
  p.outline.resize(s.outline.size());
  p.lo = Vec(inf, inf);
  p.hi = Vec(-inf, -inf);
  const Vec origin = s.reference_point + st.position;
  for (std::size_t k = 0; k < s.outline.size(); ++k) {
    const Vec w = origin + rotate(st.angle, s.outline[k]);
    p.outline[k] = w;
    p.lo = p.lo.cwiseMin(w);
    p.hi = p.hi.cwiseMax(w);
  }
}

bool boxes_overlap(const Placed& a, const Placed& b) {
  for (int d = 0; d < dim; ++d)
    if (a.hi[d] < b.lo[d] || b.hi[d] < a.lo[d])
      return false;
  return true;
}

// Whether a vertex of `a` (within b's box) lies inside b's outline.
bool vertex_inside(const Placed& a, const Solid& b, const RigidState& b_state, const Placed& pb) {
  for (const Vec& w : a.outline)
    if ((w.array() >= pb.lo.array()).all() && (w.array() <= pb.hi.array()).all() &&
        inside_outline(b, b_state, w))
      return true;
  return false;
}

bool moves(const MotionLaw& law) {
  return law.law != MotionLawKind::fixed || law.omega != 0.0;
}

} // namespace

void check_motion_clearance(const std::vector<Solid>& solids, const Domain& domain, double dt,
                            long steps) {
  std::vector<std::size_t> bodies;
  bool any_moves = false;
  for (std::size_t s = 0; s < solids.size(); ++s)
    if (!solids[s].is_walls()) {
      bodies.push_back(s);
      any_moves = any_moves || moves(solids[s].motion);
    }
  if (!any_moves)
    return; // the scene's own checks hold for all time
  std::vector<Placed> placed(bodies.size());
  std::vector<RigidState> states(bodies.size());
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Solid& s = solids[bodies[b]];
      states[b] = rigid_state(s.motion, t);
      place(s, states[b], placed[b]);
      for (int a = 0; a < dim; ++a) {
        if (domain.periodic[a] ||
            (placed[b].lo[a] > domain.lo[a] && placed[b].hi[a] < domain.hi[a]))
          continue;
        const bool low = placed[b].lo[a] <= domain.lo[a];
        std::ostringstream m;
        m << "body '" << s.name << "': its motion carries it to the tank's wall "
          << (a == 0 ? "x" : "y") << " = " << (low ? domain.lo[a] : domain.hi[a]) << " at t = " << t
          << " s, before time.end = " << static_cast<double>(steps) * dt << " s (it then spans "
          << (a == 0 ? "x" : "y") << " in [" << placed[b].lo[a] << ", " << placed[b].hi[a]
          << "]); end the run earlier, or make the tank larger";
        throw InputError(m.str());
      }
    }
    for (std::size_t a = 0; a < bodies.size(); ++a)
      for (std::size_t b = a + 1; b < bodies.size(); ++b) {
        if (!boxes_overlap(placed[a], placed[b]))
          continue;
        const Solid& sa = solids[bodies[a]];
        const Solid& sb = solids[bodies[b]];
        if (vertex_inside(placed[a], sb, states[b], placed[b]) ||
            vertex_inside(placed[b], sa, states[a], placed[a])) {
          std::ostringstream m;
          m << "bodies '" << sa.name << "' and '" << sb.name
            << "': their motions carry them into each other at t = " << t
            << " s, before time.end = " << static_cast<double>(steps) * dt
            << " s; end the run earlier, or change their motion";
          throw InputError(m.str());
        }
      }
  }
}

} // namespace dsph
