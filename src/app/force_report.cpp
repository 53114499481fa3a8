// Printing the force statistics: one line for the window, one per body.
#include "force_report.hpp"

#include "ledger_plots.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dsph::app {

namespace {

void print_series(const char* name, const SeriesStatistics& s) {
  std::printf("%s %.6g (rms %.4g)", name, s.mean, s.rms);
}

} // namespace

std::optional<ForceStatistics> report_forces(const Case& c, const LedgerHistory& forces,
                                             double window_start, double window_end,
                                             const std::filesystem::path& out) {
  if (c.bodies.empty())
    return std::nullopt;
  draw_force_plot(c, forces, out / "png");
  ForceStatistics f;
  try {
    f = force_statistics(forces.columns, forces.rows, window_start, window_end, c.reference.U,
                         c.reference.L);
  } catch (const std::invalid_argument& e) {
    std::printf("forces: no statistics: %s (set [analysis] window)\n", e.what());
    return std::nullopt;
  }
  std::printf("forces over t in [%.6g, %.6g] s (%ld samples; frequency resolution %.4g Hz, "
              "Strouhal %.4g):\n",
              f.t0, f.t1, f.samples, f.frequency_resolution, f.strouhal_resolution);
  for (const BodyForceStatistics& b : f.bodies) {
    std::printf("  %s: ", b.body.c_str());
    print_series("Cd", b.Cd);
    print_series(", Cd_p", b.Cd_p);
    print_series(", Cd_v", b.Cd_v);
    print_series(", Cl", b.Cl);
    if (std::isfinite(b.frequency))
      std::printf("; Cl frequency %.4g Hz, Strouhal %.4g\n", b.frequency, b.strouhal);
    else
      std::printf("; Cl does not fluctuate\n");
  }
  return f;
}

} // namespace dsph::app
