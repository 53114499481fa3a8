// Printing the force statistics: one line for the window, one per body.
#include "force_report.hpp"

#include "geometry/scene.hpp"
#include "ledger_plots.hpp"
#include "surface_output.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dsph::app {

namespace {

void print_series(const char* name, const SeriesStatistics& s, bool extremes = false) {
  std::printf("%s %.6g (rms %.4g", name, s.mean, s.rms);
  if (extremes)
    std::printf(", min %.6g, max %.6g", s.min, s.max);
  std::printf(")");
}

// The modes across the first body's lift, up to the Nyquist frequency of the rows' mean
// spacing.
std::vector<AcousticMode> modes_of(const Case& c, const LedgerHistory& forces) {
  const std::vector<std::vector<double>>& rows = forces.rows;
  if (rows.size() < 2 || !(rows.back()[0] > rows.front()[0]))
    return {};
  const double nyquist =
      0.5 * static_cast<double>(rows.size() - 1) / (rows.back()[0] - rows.front()[0]);
  Solid body;
  body.motion = c.bodies.front().motion;
  const Vec lift = lift_direction(body, c);
  const int across = std::abs(lift[0]) > std::abs(lift[1]) ? 0 : 1;
  // A body oscillating in line sounds the tank along its motion too, and its lift picks
  // that up (the Dütsch cylinder at D/dx = 16: a lift tone at 0.346 Hz, the mode c0/2L
  // along the motion at 0.357 Hz): then the modes along either axis.
  for (const Case::Body& b : c.bodies)
    if (b.motion.law == MotionLawKind::harmonic)
      return tank_acoustic_modes(c, nyquist, -1);
  return tank_acoustic_modes(c, nyquist, across);
}

} // namespace

void fit_morison(const Case& c, const LedgerHistory& forces, ForceStatistics& f) {
  for (std::size_t k = 0; k < c.bodies.size() && k < f.bodies.size(); ++k) {
    const Case::Body& b = c.bodies[k];
    if (b.motion.law != MotionLawKind::harmonic)
      continue;
    Solid body;
    body.motion = b.motion;
    const Vec e = drag_direction(body, c);
    const auto column = [&](const std::string& name) {
      for (std::size_t j = 0; j < forces.columns.size(); ++j)
        if (forces.columns[j] == f.bodies[k].body + ":" + name)
          return j;
      throw std::invalid_argument("forces: no column '" + f.bodies[k].body + ":" + name + "'");
    };
    const std::size_t cd_p = column("Cd_p"), cd_v = column("Cd_v");
    std::vector<double> Cd, u, dudt;
    for (const std::vector<double>& row : forces.rows)
      if (row[0] >= f.t0 && row[0] <= f.t1) {
        const RigidState s = rigid_state(b.motion, row[0]);
        Cd.push_back(row[cd_p] + row[cd_v]);
        u.push_back(s.velocity.dot(e));
        dudt.push_back(s.acceleration.dot(e));
      }
    const double area = outline_area(geometry::load_outline(b.shape));
    try {
      f.bodies[k].morison = morison_fit(Cd, u, dudt, c.reference.U, c.reference.L, area);
    } catch (const std::invalid_argument& e) {
      std::printf("forces: no Morison fit for %s: %s\n", f.bodies[k].body.c_str(), e.what());
    }
  }
}

std::optional<ForceStatistics> report_forces(const Case& c, const LedgerHistory& forces,
                                             double window_start, double window_end,
                                             const std::filesystem::path& out) {
  if (c.bodies.empty())
    return std::nullopt;
  draw_force_plot(c, forces, out / "png");
  ForceStatistics f;
  try {
    f = force_statistics(forces.columns, forces.rows, window_start, window_end, c.reference.U,
                         c.reference.L, modes_of(c, forces));
  } catch (const std::invalid_argument& e) {
    std::printf("forces: no statistics: %s (set [analysis] window)\n", e.what());
    return std::nullopt;
  }
  fit_morison(c, forces, f);
  std::printf("forces over t in [%.6g, %.6g] s (%ld samples; frequency resolution %.4g Hz, "
              "Strouhal %.4g):\n",
              f.t0, f.t1, f.samples, f.frequency_resolution, f.strouhal_resolution);
  for (const BodyForceStatistics& b : f.bodies) {
    std::printf("  %s: ", b.body.c_str());
    print_series("Cd", b.Cd, true);
    print_series(", Cd_p", b.Cd_p);
    print_series(", Cd_v", b.Cd_v);
    print_series(", Cl", b.Cl, true);
    if (std::isfinite(b.frequency)) {
      std::printf("; Cl sheds at %.4g Hz (amplitude %.4g), Strouhal %.4g", b.frequency,
                  b.shedding_amplitude, b.strouhal);
      if (b.Cd_cycle && b.Cl_cycle)
        std::printf("; over the shedding's cycle (%d harmonics): Cd %.4g to %.4g, Cl %.4g to "
                    "%.4g (the rest, rms: Cd %.3g, Cl %.3g)",
                    b.Cl_cycle->harmonics, b.Cd_cycle->min, b.Cd_cycle->max, b.Cl_cycle->min,
                    b.Cl_cycle->max, b.Cd_cycle->residual_rms, b.Cl_cycle->residual_rms);
    } else if (!std::isfinite(b.peak.frequency))
      std::printf("; Cl does not fluctuate");
    else
      std::printf("; Cl does not shed");
    if (!b.peak_mode.empty())
      std::printf("; its strongest tone, %.4g Hz (amplitude %.4g), is the tank's acoustic mode "
                  "%s, not a Strouhal number",
                  b.peak.frequency, b.peak.amplitude, b.peak_mode.c_str());
    else if (std::isfinite(b.peak.frequency) && !std::isfinite(b.frequency))
      std::printf(" (strongest tone %.4g Hz, amplitude %.4g)", b.peak.frequency, b.peak.amplitude);
    if (b.morison)
      std::printf("; Morison (in line, fluid at rest): Cd %.4g, Ci %.4g (misfit %.3g)",
                  b.morison->Cd, b.morison->Ci, b.morison->misfit);
    std::printf("\n");
  }
  return f;
}

std::vector<BodySwing> report_free_bodies(const Case& c, const Simulation& sim,
                                          const LedgerHistory& bodies, double window_start,
                                          double window_end) {
  std::vector<std::string> names;
  std::vector<FreeMotion> free;
  for (const std::size_t k : sim.free_bodies()) {
    names.push_back(sim.solids()[k].name);
    free.push_back(sim.solids()[k].free);
  }
  if (names.empty())
    return {};
  std::vector<BodySwing> swings;
  try {
    swings = body_swings(bodies.columns, bodies.rows, window_start, window_end, names, free);
  } catch (const std::invalid_argument& e) {
    std::printf("free bodies: no statistics: %s (set [analysis] window)\n", e.what());
    return {};
  }
  for (const BodySwing& b : swings) {
    std::printf("free body %s:", b.body.c_str());
    for (const DofSwing& d : b.dofs) {
      if (d.dof == "rotation")
        std::printf(" rotation mean %.4g rad, amplitude %.4g rad, rms %.4g, strongest tone %.4g "
                    "Hz, mean rate %.4g rad/s;",
                    d.value.mean, d.amplitude, d.value.rms, d.tone.frequency, d.mean_velocity);
      else
        std::printf(" %s mean %.4g m, amplitude %.4g m (%.4g L), rms %.4g, strongest tone %.4g "
                    "Hz, mean velocity %.4g m/s;",
                    d.dof.c_str(), d.value.mean, d.amplitude, d.amplitude / c.reference.L,
                    d.value.rms, d.tone.frequency, d.mean_velocity);
    }
    std::printf("\n");
  }
  return swings;
}

} // namespace dsph::app
