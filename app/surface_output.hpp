// What a body's surface carries at an output time (issue 19): the pressure and wall shear
// stress at each node (src/readings/surface_stress.hpp) as Cp = (p - p_b) / (rho0 U^2 / 2) and
// Cf = tau / (rho0 U^2 / 2), with the arc length s and the angle theta from the front
// stagnation point, for body/*.vtu, surface/<body>_NNNNNN.csv and png/surface_NNNNNN.png.
#pragma once

#include "io/particle_output.hpp"
#include "stepper/simulation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dsph::app {

// The direction e of Cd (Cd = -F.e / (rho0 U^2 L / 2)): the body's motion.velocity; for a
// body without one in a case with an inflow, against the stream (so Cd is the force along
// the stream); +x otherwise.
Vec drag_direction(const Solid& s, const Case& c);
// The direction of Cl (Cl = F.e_perp / (rho0 U^2 L / 2)): e turned +90° for a moving body,
// the stream turned +90° for a body held in a stream (+y in a stream along +x, as the
// Schäfer-Turek benchmark reads its lift).
Vec lift_direction(const Solid& s, const Case& c);

// One body's nodes in the order of its outline (counter-clockwise). The front stagnation
// point is the node farthest along e from the body's reference point; s runs from it
// counter-clockwise [m], theta is the angle about the reference point from e,
// counter-clockwise, in [0, 360) [deg]. Cf is of the fluid's traction along the outline's
// counter-clockwise tangent; Cp and Cf are NaN where no fluid is next to a node.
struct SurfaceTable {
  std::string body;
  double time = 0.0;     // [s]
  std::size_t front = 0; // index of the front stagnation node
  std::vector<double> s, theta, x, y, pressure, Cp, Cf;
};

// Every body's table at the state of the last output_fields() call.
std::vector<SurfaceTable> surface_tables(const Simulation& sim);

// The tables' pressure, Cp and Cf into the frame of the same bodies (outline_frame).
void add_surface_distributions(const std::vector<SurfaceTable>& tables, io::OutlineFrame& frame);

// surface/<body>_NNNNNN.csv, NNNNNN = frame, with columns s, theta, x, y, Cp, Cf from
// the front stagnation node on; each file written whole or not at all.
void write_surface_csv(const std::vector<SurfaceTable>& tables,
                       const std::filesystem::path& run_dir, std::size_t frame);

} // namespace dsph::app
