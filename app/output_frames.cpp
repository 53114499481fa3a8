// Fluid particles then ghosts, with the fields the README lists (particles.pvd); body
// nodes moved rigidly.
#include "output_frames.hpp"

namespace dsph::app {

io::ParticleFrame particle_frame(Simulation& sim, bool with_ghosts) {
  const OutputFields& out = sim.output_fields(); // refreshes fields and ghosts too
  sim.collect_ghosts();
  const FluidFields& f = sim.fluid_fields();
  const GhostParticles& g = sim.ghosts();
  const StateView<const double> y = sim.state();
  io::ParticleFrame frame;
  frame.time = sim.time();
  frame.compression = sim.case_data().output.vtu_compression;
  auto add = [&frame](double x, double yy, int type, int solid, double p, double rho, double ux,
                      double uy, double w, double m, double V, int nb, double ks, double mx,
                      double my, double nx, double ny, double bx, double by) {
    frame.x.push_back(x);
    frame.y.push_back(yy);
    frame.type.push_back(type);
    frame.solid.push_back(solid);
    frame.pressure.push_back(p);
    frame.density.push_back(rho);
    frame.ux.push_back(ux);
    frame.uy.push_back(uy);
    frame.vorticity.push_back(w);
    frame.mass.push_back(m);
    frame.volume.push_back(V);
    frame.neighbours.push_back(nb);
    frame.kernel_sum.push_back(ks);
    frame.mirror_x.push_back(mx);
    frame.mirror_y.push_back(my);
    frame.normal_x.push_back(nx);
    frame.normal_y.push_back(ny);
    frame.uB_x.push_back(bx);
    frame.uB_y.push_back(by);
  };
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    const std::size_t k = sim.point_of(i);
    add(f.position[0][k], f.position[1][k], 0, -1, f.pressure[k], y.rho[i], y.u[0][i], y.u[1][i],
        out.vorticity[k], sim.mass()[i], f.volume[k], out.neighbours[k], out.kernel_sum[k], 0, 0, 0,
        0, 0, 0);
  }
  // Ghosts show their viscous-term velocity u_g^V; u_B is written beside it.
  for (std::size_t j = 0; j < g.size() && with_ghosts; ++j)
    add(g.position[0][j], g.position[1][j], 1, g.solid[j], g.pressure[j], g.density[j], g.u_V[0][j],
        g.u_V[1][j], 0.0, g.mass, g.volume[j], 0, 0.0, g.mirror[0][j], g.mirror[1][j],
        g.normal[0][j], g.normal[1][j], g.u_B[0][j], g.u_B[1][j]);
  return frame;
}

io::TrackerFrame tracker_frame(const Simulation& sim) {
  io::TrackerFrame frame;
  frame.time = sim.time();
  frame.compression = sim.case_data().output.vtu_compression;
  const Domain& domain = sim.case_data().domain;
  const StateView<const double> y = sim.state();
  const std::size_t m = sim.tracker_count();
  for (std::size_t k = 0; k < m; ++k) {
    frame.x.push_back(domain.wrap(0, y.tracker[0][k]));
    frame.y.push_back(domain.wrap(1, y.tracker[1][k]));
  }
  frame.ux = sim.tracker_velocity()[0];
  frame.uy = sim.tracker_velocity()[1];
  frame.band = sim.tracker_bands();
  return frame;
}

io::OutlineFrame outline_frame(const Simulation& sim) {
  io::OutlineFrame frame;
  frame.time = sim.time();
  frame.compression = sim.case_data().output.vtu_compression;
  const std::vector<RigidState> states = sim.solid_states();
  for (std::size_t k = 0; k < sim.solids().size(); ++k) {
    const Solid& s = sim.solids()[k];
    if (s.is_walls() || s.node_position.size() < 2)
      continue;
    frame.names.push_back(s.name);
    // Along a periodic axis the body is drawn where its fluid is, in the tank.
    const Vec centre = s.reference_point + states[k].position;
    const Vec shift = sim.case_data().domain.image_shift(centre);
    std::vector<std::array<double, 2>> nodes, normals;
    for (std::size_t n = 0; n < s.node_position.size(); ++n) {
      const Vec x = centre + shift + rotate(states[k].angle, s.node_position[n]);
      const Vec v = rotate(states[k].angle, s.node_normal[n]);
      nodes.push_back({x[0], x[1]});
      normals.push_back({v[0], v[1]});
    }
    frame.nodes.push_back(std::move(nodes));
    frame.normals.push_back(std::move(normals));
  }
  return frame;
}

} // namespace dsph::app
