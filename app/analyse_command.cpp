// `deltasph analyse RUN_DIR`: the force statistics and forces.png again from a run's
// case.toml and forces.csv, without running anything.
#include "base/input_error.hpp"
#include "commands.hpp"
#include "force_report.hpp"
#include "io/case_file.hpp"
#include "io/csv_table.hpp"
#include "io/summary.hpp"
#include "probe_report.hpp"

#include <stdexcept>

namespace dsph::app {

int analyse_command(const Options& options) {
  const std::filesystem::path dir = *options.case_path;
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir.string() + ": not a run folder (no such directory)");
  const io::LoadedCase loaded = io::load_case(dir / "case.toml");
  const Case& c = loaded.data;
  const bool readings = c.analysis.pressure_difference.size() == 2 || c.analysis.recirculation >= 0;
  if (c.bodies.empty() && !readings)
    throw InputError(dir.string() +
                     ": the case has no body and asks for no probe readings: nothing to analyse");
  const double t0 = options.window ? options.window->first : c.analysis.window_start;
  const double t1 = options.window ? options.window->second : c.analysis.window_end;
  std::optional<ForceStatistics> f;
  if (!c.bodies.empty()) {
    LedgerHistory forces;
    try {
      io::CsvRows table = io::read_csv(dir / "forces.csv");
      forces = LedgerHistory{std::move(table.columns), std::move(table.rows)};
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
    f = report_forces(c, forces, t0, t1, dir);
    if (!f)
      return 1;
  }
  io::ProbeReport probes;
  if (readings) {
    LedgerHistory rows;
    try {
      rows = read_probe_rows(dir / "probes.csv", c);
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
    probes = report_probes(c, rows, t0, t1, f ? &*f : nullptr);
  }
  io::write_analysis(dir / "analysis.json", f ? &*f : nullptr, probes);
  return 0;
}

} // namespace dsph::app
