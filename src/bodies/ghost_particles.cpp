// Layout and rigid placement of the ghost particles.
#include "ghost_particles.hpp"

#include "neighbours/parallel.hpp"

#include <cmath>
#include <limits>

namespace dsph {

void GhostParticles::layout(const std::vector<Solid>& solids, double ghost_mass) {
  mass = ghost_mass;
  std::size_t n = 0;
  for (const Solid& s : solids)
    n += s.ghost_position.size();
  solid.clear();
  solid.reserve(n);
  for (int a = 0; a < dim; ++a) {
    for (auto* v :
         {&body_position[a], &body_normal[a], &body_mirror[a], &body_surface[a], &body_sight[a]}) {
      v->clear();
      v->reserve(n);
    }
  }
  mirror_distance.clear();
  given_plane.clear();
  two_faces.clear();
  share.clear();
  for (std::size_t k = 0; k < solids.size(); ++k) {
    const Solid& s = solids[k];
    const bool sighted = !s.sight_plane.empty();
    for (std::size_t g = 0; g < s.ghost_position.size(); ++g) {
      solid.push_back(static_cast<std::int32_t>(k));
      const Vec sight = sighted ? s.sight_normal[g] : s.normal[g];
      given_plane.push_back(sighted ? s.sight_plane[g] : std::nan(""));
      two_faces.push_back(s.two_faces.empty() ? 0 : s.two_faces[g]);
      share.push_back(s.ghost_share.empty() ? 1.0 : s.ghost_share[g]);
      for (int a = 0; a < dim; ++a) {
        body_position[a].push_back(s.ghost_position[g][a]);
        body_normal[a].push_back(s.normal[g][a]);
        body_mirror[a].push_back(s.mirror_node[g][a]);
        body_surface[a].push_back(s.surface_point[g][a]);
        body_sight[a].push_back(sight[a]);
      }
      mirror_distance.push_back((s.mirror_node[g] - s.ghost_position[g]).dot(s.normal[g]));
    }
  }
  open.assign(n, OpenGhost::none);
  fixed_ = n;
  for (int a = 0; a < dim; ++a)
    for (auto* v :
         {&position[a], &mirror[a], &normal[a], &sight[a], &u_B[a], &offset[a], &u_C[a], &u_V[a]})
      v->assign(n, 0.0);
  for (auto* v : {&surface_acceleration, &pressure, &density, &volume})
    v->assign(n, 0.0);
}

void GhostParticles::resize_open(std::size_t count) {
  const std::size_t n = fixed_ + count;
  solid.resize(n, 0);
  given_plane.resize(n, std::nan(""));
  two_faces.resize(n, 0);
  share.resize(n, 1.0);
  mirror_distance.resize(n, 0.0);
  open.resize(n, OpenGhost::none);
  for (int a = 0; a < dim; ++a)
    for (auto* v :
         {&position[a], &mirror[a], &normal[a], &sight[a], &u_B[a], &offset[a], &u_C[a], &u_V[a]})
      v->resize(n, 0.0);
  for (auto* v : {&surface_acceleration, &pressure, &density, &volume})
    v->resize(n, 0.0);
}

std::vector<double> GhostParticles::sight_planes(double h) const {
  std::vector<double> plane(size());
  for (std::size_t g = 0; g < size(); ++g)
    plane[g] = g >= fixed_                  ? std::numeric_limits<double>::lowest()
               : std::isnan(given_plane[g]) ? 0.5 * mirror_distance[g] - h
                                            : given_plane[g];
  return plane;
}

void GhostParticles::place(const std::vector<Solid>& solids, const std::vector<RigidState>& states,
                           const Domain& domain) {
  parallel_for(static_cast<std::ptrdiff_t>(fixed_), [&](std::ptrdiff_t g) {
    const RigidState& st = states[solid[g]];
    const Vec origin = solids[solid[g]].reference_point + st.position;
    const Vec arm = rotate(st.angle, Vec(body_position[0][g], body_position[1][g]));
    const Vec m = origin + rotate(st.angle, Vec(body_mirror[0][g], body_mirror[1][g]));
    const Vec n = rotate(st.angle, Vec(body_normal[0][g], body_normal[1][g]));
    const Vec sight_normal = rotate(st.angle, Vec(body_sight[0][g], body_sight[1][g]));
    const Vec surface = rotate(st.angle, Vec(body_surface[0][g], body_surface[1][g]));
    const Vec u = point_velocity(st, arm);
    surface_acceleration[g] = point_acceleration(st, surface).dot(n);
    for (int a = 0; a < dim; ++a) {
      position[a][g] = domain.wrap(a, origin[a] + arm[a]);
      mirror[a][g] = domain.wrap(a, m[a]);
      normal[a][g] = n[a];
      sight[a][g] = sight_normal[a];
      u_B[a][g] = u[a];
      offset[a][g] = arm[a];
    }
  });
}

} // namespace dsph
