// Node stresses to coefficients, the front stagnation node, and the CSV files.
#include "surface_output.hpp"

#include "base/atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace dsph::app {

namespace {

bool held_in_stream(const Solid& s, const Case& c) {
  return s.motion.velocity.norm() == 0.0 && c.open.inflow.has_value();
}

} // namespace

Vec drag_direction(const Solid& s, const Case& c) {
  const Vec& U = s.motion.velocity;
  if (held_in_stream(s, c))
    return -c.open.inflow->side.inward();
  return U.norm() > 0 ? Vec(U / U.norm()) : Vec(1.0, 0.0);
}

Vec lift_direction(const Solid& s, const Case& c) {
  const Vec e = held_in_stream(s, c) ? c.open.inflow->side.inward() : drag_direction(s, c);
  return Vec(-e[1], e[0]);
}

std::vector<SurfaceTable> surface_tables(const Simulation& sim) {
  const Case& c = sim.case_data();
  const double q = 0.5 * c.fluid.rho0 * c.reference.U * c.reference.U; // [Pa]
  const std::vector<RigidState> states = sim.solid_states();
  std::vector<SurfaceTable> tables;
  for (std::size_t k = 0; k < sim.solids().size(); ++k) {
    const Solid& solid = sim.solids()[k];
    if (solid.is_walls() || solid.node_position.size() < 2)
      continue;
    const Simulation::BodySurface surface = sim.body_surface(k);
    const std::size_t n = surface.node.size();
    const Vec centre = solid.reference_point + states[k].position;
    const Vec e = drag_direction(solid, c);
    const Vec shift = c.domain.image_shift(centre); // where the fluid is (outline_frame)
    SurfaceTable t;
    t.body = solid.name;
    t.time = sim.time();
    double farthest = -INFINITY;
    for (std::size_t i = 0; i < n; ++i)
      if (const double along = (surface.node[i] - centre).dot(e); along > farthest) {
        farthest = along;
        t.front = i;
      }
    t.s.assign(n, 0.0);
    for (std::size_t step = 1; step < n; ++step) {
      const std::size_t i = (t.front + step) % n, before = (t.front + step - 1) % n;
      t.s[i] = t.s[before] + (surface.node[i] - surface.node[before]).norm();
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Vec r = surface.node[i] - centre;
      double theta = std::atan2(e[0] * r[1] - e[1] * r[0], e.dot(r)) * 180.0 / M_PI;
      if (theta < 0.0)
        theta += 360.0;
      t.theta.push_back(theta);
      t.x.push_back(surface.node[i][0] + shift[0]);
      t.y.push_back(surface.node[i][1] + shift[1]);
      t.pressure.push_back(surface.stress[i].pressure);
      t.Cp.push_back((surface.stress[i].pressure - c.fluid.p_background) / q);
      t.Cf.push_back(surface.stress[i].shear / q);
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

void add_surface_distributions(const std::vector<SurfaceTable>& tables, io::OutlineFrame& frame) {
  if (tables.size() != frame.names.size())
    throw std::logic_error("surface tables and outline frame of different bodies");
  frame.pressure.clear();
  frame.Cp.clear();
  frame.Cf.clear();
  for (const SurfaceTable& t : tables) {
    frame.pressure.push_back(t.pressure);
    frame.Cp.push_back(t.Cp);
    frame.Cf.push_back(t.Cf);
  }
}

void write_surface_csv(const std::vector<SurfaceTable>& tables,
                       const std::filesystem::path& run_dir, std::size_t frame) {
  if (tables.empty())
    return;
  const std::filesystem::path folder = run_dir / "surface";
  std::filesystem::create_directories(folder);
  for (const SurfaceTable& t : tables) {
    std::ostringstream csv;
    csv.precision(17);
    csv << "s,theta,x,y,Cp,Cf\n";
    const std::size_t n = t.s.size();
    for (std::size_t step = 0; step < n; ++step) {
      const std::size_t i = (t.front + step) % n;
      csv << t.s[i] << ',' << t.theta[i] << ',' << t.x[i] << ',' << t.y[i] << ',' << t.Cp[i] << ','
          << t.Cf[i] << '\n';
    }
    char name[32];
    std::snprintf(name, sizeof name, "_%06zu.csv", frame);
    write_file_atomically((folder / (t.body + name)).string(), csv.str());
  }
}

} // namespace dsph::app
