// A validated, fully resolved case as plain data: what the core needs to set up
// and advance a run. Reading and checking case files is io/'s business.
#pragma once

#include "bodies/body_motion.hpp"
#include "bodies/body_shape.hpp"
#include "bodies/free_motion.hpp"
#include "bodies/surface_cells.hpp"
#include "bodies/viscous_extension.hpp"
#include "bodies/wall_transport.hpp"
#include "dimension.hpp"
#include "domain.hpp"
#include "fluid/shifting.hpp"
#include "fluid/viscous_operator.hpp"
#include "open_sides/open_boundary.hpp"
#include "vtu_compression.hpp"

#include <string>
#include <vector>

namespace dsph {

// Initial flow fields on the fluid lattice.
// hydrostatic: p = rho0 |g| (H - h) below the top of the tank, plus p_background.
enum class InitialFlow { rest, taylor_green, hydrostatic };

struct Case {
  std::string name = "case";
  std::string description;

  struct Fluid {
    double rho0 = 1.0;         // reference density [kg/m^3]
    double nu = 0.0;           // kinematic viscosity [m^2/s]
    double c0 = 10.0;          // numerical speed of sound [m/s]
    double p_background = 0.0; // [Pa]
    Vec gravity = Vec::Zero(); // body force per unit mass [m/s^2]
  } fluid;

  struct Reference {
    double U = 1.0; // [m/s]
    double L = 1.0; // [m]
  } reference;

  Domain domain; // domain.open marks the sides of `open`

  // [inflow] and [outflow]: open sides of the tank (open_boundary.hpp).
  OpenSides open;

  struct Resolution {
    double dx = 0.02;       // lattice spacing [m]
    double h_over_dx = 2.0; // smoothing length over spacing
  } resolution;

  struct Scheme {
    double delta = 0.1;
    double cfl = 1.0; // acoustic Courant number on h / c0
    bool delta_renormalised = true;
    ViscousOperator viscous_operator = ViscousOperator::monaghan;         // the paper's
    ViscousExtension viscous_extension = ViscousExtension::noslip_mirror; // u0m: the paper's
    Shifting shifting = Shifting::delta_plus;                     // none: the paper's scheme
    CornerContinuity corner_continuity = CornerContinuity::body;  // mirror: the paper's
    WallTransport wall_transport = WallTransport::no_penetration; // fluid: the paper's
    SurfaceCells surface_cells = SurfaceCells::split;             // whole: the paper's
  } scheme;

  struct Time {
    double end = 1.0;              // [s]
    int ledger_every_steps = 10;   // ledger sample interval [steps]
    double vtu_every = 0.0;        // particle and body frames [s]; 0: none
    double png_every = 0.0;        // pictures [s]; 0: none
    double checkpoint_every = 0.0; // checkpoints [s]; 0: only at the end
  } time;

  // Passive Lagrangian trackers on a lattice in [lo, hi] at `spacing`, coloured in
  // `bands` horizontal bands by their initial height. spacing 0: no trackers.
  struct Trackers {
    Vec lo = Vec::Zero(), hi = Vec::Zero(); // [m]
    double spacing = 0.0;                   // [m]
    int bands = 10;
    bool enabled() const { return spacing > 0.0; }
  } trackers;

  struct Render {
    bool enabled = true;
    int width = 1600, height = 400;                              // [pixels]
    std::vector<std::string> fields = {"trackers", "vorticity"}; // trackers, vorticity, pressure
  } render;

  // output.vtu_compression: the .vtu frames' compression (vtu_compression.hpp).
  struct Output {
    VtuCompression vtu_compression = VtuCompression::zlib;
  } output;

  // The window of the force statistics (force_statistics.hpp) [s]; the loader's
  // default is the last half of the run, [end / 2, end].
  struct Analysis {
    double window_start = 0.0, window_end = 0.0;
    // Probe readings (probe_readings.hpp), by index into `probes`: the two point probes
    // of a pressure difference p_a - p_b, and the line probe of a recirculation length;
    // empty / -1 when not asked for.
    std::vector<std::size_t> pressure_difference;
    long recirculation = -1;
  } analysis;

  struct Initial {
    InitialFlow flow = InitialFlow::rest;
    Vec velocity = Vec::Zero(); // uniform velocity added to the flow [m/s]
  } initial;

  struct Body {
    BodyShape shape;
    MotionLaw motion;
    // The degrees of freedom the flow moves (free_motion.hpp), none by default. Given the
    // body's density rho_s [kg/m^3] instead of its mass, or no inertia, geometry/ sets both
    // from the outline.
    FreeMotion free;
    double density = 0.0;
    bool inertia_given = false;
    bool gravity_given = false; // free.gravity read from body.motion.gravity, else the fluid's
  };
  std::vector<Body> bodies;

  // [[probe]]: fixed points where the flow is read (probes.hpp), every `every` seconds
  // (0: at every ledger sample).
  struct Probe {
    std::string name;
    std::vector<Vec> points; // one, or a line's points from its first end [m]
    bool line = false;
    double every = 0.0; // [s]
  };
  std::vector<Probe> probes;

  double h() const { return resolution.h_over_dx * resolution.dx; }
};

} // namespace dsph
