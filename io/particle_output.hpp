// Particle fields and body outlines as VTK XML unstructured grids (.vtu) for ParaView.
// Plain data in, files out: no VTK type appears here, only in particle_output.cpp.
#pragma once

#include "base/vtu_compression.hpp"

#include <array>
#include <string>
#include <vector>

namespace dsph::io {

// One output time of the particle system: fluid particles first, then ghost particles.
// Every array holds one entry per particle (x.size() of them); a frame whose arrays
// differ in length is refused with std::invalid_argument naming the array.
struct ParticleFrame {
  double time = 0;                // [s]
  std::vector<double> x, y;       // [m]
  std::vector<int> type;          // 0 fluid, 1 ghost
  std::vector<int> solid;         // -1 for fluid, else the index of the solid the ghost belongs to
  std::vector<double> pressure;   // [Pa]
  std::vector<double> density;    // [kg/m³]
  std::vector<double> ux, uy;     // [m/s]
  std::vector<double> vorticity;  // [1/s], the SPH curl
  std::vector<double> mass;       // [kg/m] (per unit depth in 2D)
  std::vector<double> volume;     // [m²]
  std::vector<int> neighbours;    // neighbour count
  std::vector<double> kernel_sum; // sum_j W_ij V_j with i itself (1 = full support); 0 for ghosts
  // Ghosts only (zeros for fluid): the mirror node r* [m], the unit normal n at the
  // nearest surface point, and the rigid-body velocity u_B at the ghost [m/s].
  std::vector<double> mirror_x, mirror_y, normal_x, normal_y, uB_x, uB_y;
  VtuCompression compression = VtuCompression::zlib; // set from the case by the command
};

// Passive Lagrangian trackers at one output time, with the band each started in
// (alternating colours in the pictures) and the interpolated velocity.
struct TrackerFrame {
  double time = 0;            // [s]
  std::vector<double> x, y;   // [m], wrapped into the tank
  std::vector<double> ux, uy; // [m/s]
  std::vector<int> band;
  VtuCompression compression = VtuCompression::zlib; // set from the case by the command
};

// Body outlines at one output time: body b is the closed polyline through nodes[b]
// (not repeating the first node at the end), with the outward normal normals[b][k] at
// node k. names, nodes and normals have one entry per body; normals[b] has one normal
// per node of nodes[b].
struct OutlineFrame {
  double time = 0; // [s]
  std::vector<std::string> names;
  std::vector<std::vector<std::array<double, 2>>> nodes;   // [m]
  std::vector<std::vector<std::array<double, 2>>> normals; // unit vectors
  // The surface distributions at the nodes, per body in the order of nodes (each either
  // empty, then not written, or one value per node of every body): the pressure [Pa],
  // Cp = (p - p_b) / (rho0 U^2 / 2) and Cf = tau / (rho0 U^2 / 2), tau the traction along
  // the counter-clockwise tangent. NaN where no fluid is next to a node.
  std::vector<std::vector<double>> pressure, Cp, Cf;
  VtuCompression compression = VtuCompression::zlib; // set from the case by the command
};

// Each writes one .vtu file (binary, compressed as the frame says, appended raw data, 64-bit
// headers) through dsph::AtomicFile, so the file at `path` is either the old one or the
// whole new one. The folder must exist. Throws std::runtime_error naming the file if it
// cannot be written.
//
// Particles: one VTK_VERTEX cell per particle; point arrays `type`, `solid`, `pressure`,
// `density`, `velocity` (3 components, z = 0), `vorticity`, `mass`, `volume`,
// `neighbours`, `kernel_sum`, `mirror_node` (3 comp.), `normal` (3 comp.), `u_B` (3 comp.).
// Outlines: one closed VTK_POLY_LINE cell per body; point arrays `normal` (3 comp.) and
// `body` (the body's index), with `pressure`, `Cp` and `Cf` when the frame has them, cell
// array `body`, field array `body_names`.
// Both carry the time as the one-value field array `TimeValue`, which ParaView reads.
void write_vtu(const ParticleFrame& frame, const std::string& path);
void write_vtu(const OutlineFrame& frame, const std::string& path);
// One particle frame cut into pieces, each a particle .vtu of write_vtu (the fluid of one
// rank, say): the .pvtu (VTK's parallel unstructured grid) at `path` that ParaView opens as
// one data set, declaring the arrays the pieces carry and listing `pieces`, their paths
// relative to the .pvtu's folder. Through dsph::AtomicFile, like the pieces.
void write_particle_pvtu(const std::vector<std::string>& pieces, const std::string& path);
// Trackers: one VTK_VERTEX cell per tracker; point arrays `band` and `velocity` (3 comp.).
void write_vtu(const TrackerFrame& frame, const std::string& path);

} // namespace dsph::io
